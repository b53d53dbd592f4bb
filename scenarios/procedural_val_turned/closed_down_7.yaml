# Procedural development suite scene closed_down_7: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1882235553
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
      translation: [0.64768, -0.83509, 0.81005]
      rotation: !Rpy { deg: [-103.361, 0, 37.0282] }
