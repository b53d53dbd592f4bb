# Procedural development suite scene closed_up_6: closed state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 552547096
object:
  name: Microwave:100001
  pose:
    translation: [0, -0.1756, 0.5646]
    rotation: !Rpy { deg: [-90, 0, 0] }
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.94252, -0.89776, 0.94509]
      rotation: !Rpy { deg: [-106.706, 0, 44.914] }
