# Procedural development suite scene closed_down_4: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 704750837
object:
  name: Microwave:100000
  pose:
    translation: [0, 0.1418, 0.5805]
    rotation: !Rpy { deg: [90, 0, 0] }
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.18674, 0.22827, 0.8572]
      rotation: !Rpy { deg: [-103.379, 0, 101.316] }
