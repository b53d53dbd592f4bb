# Procedural development suite scene open_up_1: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 426303516
object:
  name: Safe:100000
  pose:
    translation: [0, 0.1519, 0.50895]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.19669
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.07523, -0.43103, 0.82534]
      rotation: !Rpy { deg: [-106.72, 0, 65.8435] }
