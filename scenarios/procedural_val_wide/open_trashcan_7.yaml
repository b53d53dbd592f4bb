# Procedural development suite scene open_trashcan_7: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 142589088
object:
  name: TrashCan:100003
  pose:
    translation: [0, 0, 0.284]
  joint_positions:
    lid_0_hinge: 0.941067
robot:
  base_pose:
    translation: [0.9236, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.04023, 1.09501, 1.2187]
      rotation: !Rpy { deg: [-107.61, 0, 135.703] }
