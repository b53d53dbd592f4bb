# Procedural development suite scene open_trashcan_5: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 2103667960
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 0.480697
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.69052, 1.02061, 0.87227]
      rotation: !Rpy { deg: [-102.078, 0, 146.389] }
