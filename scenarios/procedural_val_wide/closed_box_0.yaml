# Procedural development suite scene closed_box_0: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1790251937
object:
  name: Box:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9223, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.26766, 0.33994, 0.9934]
      rotation: !Rpy { deg: [-108.972, 0, 105.011] }
