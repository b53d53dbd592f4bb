# Procedural development suite scene closed_microwave_7: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 413312208
object:
  name: Microwave:100003
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9928, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.70072, 0.8204, 0.81329]
      rotation: !Rpy { deg: [-105.523, 0, 141.349] }
