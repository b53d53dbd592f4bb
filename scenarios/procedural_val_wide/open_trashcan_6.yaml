# Procedural development suite scene open_trashcan_6: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 2113651458
object:
  name: TrashCan:100002
  pose:
    translation: [0, 0, 0.173]
  joint_positions:
    lid_0_hinge: 1.45527
robot:
  base_pose:
    translation: [0.9646, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.9822, -1.37634, 1.09406]
      rotation: !Rpy { deg: [-103.153, 0, 34.8635] }
