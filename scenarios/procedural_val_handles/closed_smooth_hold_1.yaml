# Procedural development suite scene closed_smooth_hold_1: closed state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 835202398
object:
  name: Dishwasher:100000:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1232, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.29655, -1.18672, 0.96245]
      rotation: !Rpy { deg: [-107.215, 0, 46.2116] }
