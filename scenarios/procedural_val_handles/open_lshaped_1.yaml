# Procedural development suite scene open_lshaped_1: open state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1687461943
object:
  name: Dishwasher:100000:handle_type=lshaped
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.19538
robot:
  base_pose:
    translation: [1.2534, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.21937, 0.8976, 1.16647]
      rotation: !Rpy { deg: [-109.321, 0, 115.337] }
