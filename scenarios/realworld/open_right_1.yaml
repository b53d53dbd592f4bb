# Real-world-style suite scene open_right_1: open state, cell hinge=right.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 1294608166
object:
  name: cabinet_lshaped_hinge_right
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.8326
robot:
  base_pose:
    translation: [0.955, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.04709, -0.97401, 1.02634]
      rotation: !Rpy { deg: [-108.35, 0, 37.8324] }
