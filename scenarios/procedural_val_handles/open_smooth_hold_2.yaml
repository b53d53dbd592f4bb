# Procedural development suite scene open_smooth_hold_2: open state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1929953605
object:
  name: Microwave:100001:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.41553
robot:
  base_pose:
    translation: [0.9748, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.80314, -1.05865, 0.90506]
      rotation: !Rpy { deg: [-107.579, 0, 31.919] }
