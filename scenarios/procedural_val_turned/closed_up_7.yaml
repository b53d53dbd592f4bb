# Procedural development suite scene closed_up_7: closed state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1321529464
object:
  name: Safe:100001
  pose:
    translation: [0, 0.2358, 0.5616]
    rotation: !Rpy { deg: [90, 0, 0] }
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.37717, -0.3379, 1.07067]
      rotation: !Rpy { deg: [-109.972, 0, 76.0413] }
