# Procedural development suite scene closed_box_4: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1734444721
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
      translation: [1.44297, 0.01375, 0.94334]
      rotation: !Rpy { deg: [-105.535, 0, 90.5458] }
