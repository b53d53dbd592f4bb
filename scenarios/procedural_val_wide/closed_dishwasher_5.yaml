# Procedural development suite scene closed_dishwasher_5: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1592940980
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
      translation: [1.16657, -1.28321, 0.8945]
      rotation: !Rpy { deg: [-105.411, 0, 40.9795] }
