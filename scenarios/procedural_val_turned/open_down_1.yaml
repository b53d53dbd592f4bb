# Procedural development suite scene open_down_1: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1157352827
object:
  name: Safe:100000
  pose:
    translation: [0, -0.1519, 0.50895]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.66122
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.83204, -1.02396, 0.89436]
      rotation: !Rpy { deg: [-107.32, 0, 34.8613] }
