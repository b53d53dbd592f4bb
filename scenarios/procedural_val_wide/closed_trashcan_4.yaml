# Procedural development suite scene closed_trashcan_4: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 847805931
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
      translation: [0.94176, -0.68869, 0.83453]
      rotation: !Rpy { deg: [-103.631, 0, 53.8225] }
