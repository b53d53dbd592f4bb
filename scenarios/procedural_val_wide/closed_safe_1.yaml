# Procedural development suite scene closed_safe_1: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 808071975
object:
  name: Safe:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.99577, -0.18454, 0.80453]
      rotation: !Rpy { deg: [-102.395, 0, 79.3146] }
