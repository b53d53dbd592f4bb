# Procedural development suite scene closed_dishwasher_3: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1782513926
object:
  name: Dishwasher:100003
  pose:
    translation: [0, 0, 0.007]
robot:
  base_pose:
    translation: [1.0653, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.28136, -1.10781, 0.8049]
      rotation: !Rpy { deg: [-102.676, 0, 48.5353] }
