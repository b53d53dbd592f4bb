# Procedural development suite scene open_safe_4: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 230282113
object:
  name: Safe:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.66122
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.15247, -1.03701, 0.78486]
      rotation: !Rpy { deg: [-100.918, 0, 44.8058] }
