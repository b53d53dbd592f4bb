# Procedural development suite scene open_trashcan_2: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 560075289
object:
  name: TrashCan:100002
  pose:
    translation: [0, 0, 0.173]
  joint_positions:
    lid_0_hinge: 0.920037
robot:
  base_pose:
    translation: [0.9646, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.2729, -0.97329, 1.14176]
      rotation: !Rpy { deg: [-106.699, 0, 52.0444] }
