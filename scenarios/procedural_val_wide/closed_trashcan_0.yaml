# Procedural development suite scene closed_trashcan_0: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1237113404
object:
  name: TrashCan:100000
  pose:
    translation: [0, 0, 0.253]
robot:
  base_pose:
    translation: [0.9197, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.86088, -0.77168, 0.95724]
      rotation: !Rpy { deg: [-109.334, 0, 48.1275] }
