# Procedural development suite scene closed_textured_hold_2: closed state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1700138882
object:
  name: Microwave:100001:handle_type=hold_textured
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9803, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.86312, 0.68381, 0.8692]
      rotation: !Rpy { deg: [-107.871, 0, 129.917] }
