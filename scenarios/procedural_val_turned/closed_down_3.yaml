# Procedural development suite scene closed_down_3: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 2005843177
object:
  name: Safe:100001
  pose:
    translation: [0, -0.2358, 0.5616]
    rotation: !Rpy { deg: [-90, 0, 0] }
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.08609, -0.32794, 0.87605]
      rotation: !Rpy { deg: [-105.715, 0, 72.9354] }
