# Procedural development suite scene closed_down_1: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 835202398
object:
  name: Safe:100000
  pose:
    translation: [0, -0.1519, 0.50895]
    rotation: !Rpy { deg: [-90, 0, 0] }
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.88794, -0.83463, 0.88265]
      rotation: !Rpy { deg: [-107.215, 0, 46.2116] }
