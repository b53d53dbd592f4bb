# Procedural development suite scene closed_box_5: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1702228509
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
      translation: [1.00767, 0.26363, 0.81278]
      rotation: !Rpy { deg: [-109.89, 0, 104.662] }
