# Procedural development suite scene open_down_2: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1929953605
object:
  name: Microwave:100001
  pose:
    translation: [0, 0.1756, 0.5646]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.41553
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.80382, -1.01661, 0.89768]
      rotation: !Rpy { deg: [-107.579, 0, 31.919] }
