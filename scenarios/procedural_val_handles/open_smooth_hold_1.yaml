# Procedural development suite scene open_smooth_hold_1: open state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1157352827
object:
  name: Dishwasher:100000:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.30893
robot:
  base_pose:
    translation: [1.2634, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.44028, -1.59576, 1.03758]
      rotation: !Rpy { deg: [-107.32, 0, 34.8613] }
