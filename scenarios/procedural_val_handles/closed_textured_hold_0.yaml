# Procedural development suite scene closed_textured_hold_0: closed state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 704750837
object:
  name: Microwave:100000:handle_type=hold_textured
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9755, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.18749, 0.22827, 0.7685]
      rotation: !Rpy { deg: [-103.379, 0, 101.316] }
