# Procedural development suite scene closed_box_1: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 483628757
object:
  name: Box:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.8944, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.86755, -0.3859, 0.758]
      rotation: !Rpy { deg: [-108.736, 0, 66.02] }
