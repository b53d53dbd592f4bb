# Procedural development suite scene closed_dishwasher_4: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 90439482
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.0768, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.53845, 0.03083, 0.9333]
      rotation: !Rpy { deg: [-108.472, 0, 91.1749] }
