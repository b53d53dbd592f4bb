# Procedural development suite scene closed_dishwasher_1: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 531534247
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1113, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.9236, -1.42722, 0.77911]
      rotation: !Rpy { deg: [-101.924, 0, 31.4153] }
