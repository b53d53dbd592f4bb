# Procedural development suite scene closed_safe_4: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 233012132
object:
  name: Safe:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.82342, -1.21145, 0.7908]
      rotation: !Rpy { deg: [-101.229, 0, 33.642] }
