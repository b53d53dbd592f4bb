# Procedural development suite scene closed_safe_7: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 763245274
object:
  name: Safe:100003
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9897, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.40523, 0.05543, 1.02314]
      rotation: !Rpy { deg: [-107.653, 0, 92.2918] }
