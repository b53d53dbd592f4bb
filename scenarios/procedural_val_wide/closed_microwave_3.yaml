# Procedural development suite scene closed_microwave_3: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 864358513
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
      translation: [0.73702, -0.77977, 0.89444]
      rotation: !Rpy { deg: [-109.678, 0, 41.6045] }
