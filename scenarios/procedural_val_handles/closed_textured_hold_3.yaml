# Procedural development suite scene closed_textured_hold_3: closed state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1882235553
object:
  name: Dishwasher:100001:handle_type=hold_textured
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1106, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.07043, -1.35069, 0.8278]
      rotation: !Rpy { deg: [-103.361, 0, 37.0282] }
