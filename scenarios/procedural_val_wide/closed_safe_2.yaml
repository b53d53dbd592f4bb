# Procedural development suite scene closed_safe_2: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1024744532
object:
  name: Safe:100002
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9463, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.88631, 0.87355, 0.86185]
      rotation: !Rpy { deg: [-104.677, 0, 135.146] }
