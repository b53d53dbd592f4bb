# Procedural development suite scene open_trashcan_1: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 487864263
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 0.20272
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.08113, 0.00746, 0.76566]
      rotation: !Rpy { deg: [-101.231, 0, 90.4004] }
