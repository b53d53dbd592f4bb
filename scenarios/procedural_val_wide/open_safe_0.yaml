# Procedural development suite scene open_safe_0: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 315903468
object:
  name: Safe:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.50677
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.11889, 0.60004, 0.86364]
      rotation: !Rpy { deg: [-107.213, 0, 120.923] }
