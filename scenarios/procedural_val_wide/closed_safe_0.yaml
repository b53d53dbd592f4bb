# Procedural development suite scene closed_safe_0: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 130168481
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
      translation: [0.87205, 0.88786, 0.865]
      rotation: !Rpy { deg: [-106.416, 0, 136.087] }
