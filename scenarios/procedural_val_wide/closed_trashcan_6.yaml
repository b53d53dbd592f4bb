# Procedural development suite scene closed_trashcan_6: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 434219340
object:
  name: TrashCan:100002
  pose:
    translation: [0, 0, 0.173]
robot:
  base_pose:
    translation: [0.9646, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.10343, -0.55558, 0.93945]
      rotation: !Rpy { deg: [-109.52, 0, 62.583] }
