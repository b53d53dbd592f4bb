# Procedural development suite scene closed_up_2: closed state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 595598246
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
      translation: [1.30176, 0.65406, 0.95521]
      rotation: !Rpy { deg: [-105.436, 0, 117.54] }
