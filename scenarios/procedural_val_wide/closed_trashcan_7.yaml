# Procedural development suite scene closed_trashcan_7: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 2105381696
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
      translation: [1.39679, 0.04543, 0.94676]
      rotation: !Rpy { deg: [-105.212, 0, 91.8627] }
