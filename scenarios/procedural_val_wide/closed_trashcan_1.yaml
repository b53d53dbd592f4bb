# Procedural development suite scene closed_trashcan_1: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1617006876
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.95882, 0.71793, 0.74834]
      rotation: !Rpy { deg: [-101.368, 0, 127.263] }
