# Procedural development suite scene closed_trashcan_3: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1703005338
object:
  name: TrashCan:100003
  pose:
    translation: [0, 0, 0.284]
robot:
  base_pose:
    translation: [0.9236, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.0627, 0.02895, 0.89702]
      rotation: !Rpy { deg: [-107.258, 0, 91.5604] }
