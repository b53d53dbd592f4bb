# Procedural development suite scene open_up_5: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1687461943
object:
  name: Safe:100000
  pose:
    translation: [0, 0.1519, 0.50895]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.46348
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.01937, 0.42705, 0.85882]
      rotation: !Rpy { deg: [-109.321, 0, 115.337] }
