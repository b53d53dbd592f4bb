# Procedural development suite scene closed_microwave_1: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1266997513
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.30041, 0.28022, 0.90299]
      rotation: !Rpy { deg: [-106.38, 0, 102.607] }
