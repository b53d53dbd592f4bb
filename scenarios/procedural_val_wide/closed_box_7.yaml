# Procedural development suite scene closed_box_7: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 76622815
object:
  name: Box:100003
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.8379, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.4104, 0.04399, 0.88459]
      rotation: !Rpy { deg: [-104.662, 0, 91.7867] }
