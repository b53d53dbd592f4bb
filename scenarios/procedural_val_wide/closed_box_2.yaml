# Procedural development suite scene closed_box_2: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1753345572
object:
  name: Box:100002
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9542, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.93745, 0.73145, 0.91622]
      rotation: !Rpy { deg: [-107.971, 0, 128.547] }
