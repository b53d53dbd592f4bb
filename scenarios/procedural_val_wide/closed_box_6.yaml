# Procedural development suite scene closed_box_6: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 955111941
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
      translation: [0.76292, -0.64117, 0.81934]
      rotation: !Rpy { deg: [-106.125, 0, 49.2254] }
