# Procedural development suite scene open_trashcan_4: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1168339459
object:
  name: TrashCan:100000
  pose:
    translation: [0, 0, 0.253]
  joint_positions:
    lid_0_hinge: 1.27791
robot:
  base_pose:
    translation: [0.9197, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.26617, -1.02864, 1.07329]
      rotation: !Rpy { deg: [-101.363, 0, 51.5246] }
