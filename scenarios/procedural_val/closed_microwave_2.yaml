# Procedural development suite scene closed_microwave_2: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 156652361
object:
  name: Microwave:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.3336, -0.54049, 0.86228]
      rotation: !Rpy { deg: [-104.858, 0, 67.229] }
