# Procedural development suite scene closed_smooth_hold_2: closed state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 156652361
object:
  name: Microwave:100001:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9748, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.33065, -0.54049, 0.89608]
      rotation: !Rpy { deg: [-104.858, 0, 67.229] }
