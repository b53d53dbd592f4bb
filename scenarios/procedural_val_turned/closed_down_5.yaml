# Procedural development suite scene closed_down_5: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1911849613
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
      translation: [0.85877, -0.5411, 0.80022]
      rotation: !Rpy { deg: [-106.232, 0, 57.2589] }
