# Real-world-style suite scene open_right_2: open state, cell hinge=right.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 30122970
object:
  name: cabinet_smooth_hold_hinge_right
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.8326
robot:
  base_pose:
    translation: [0.956, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.34466, 0.83943, 0.9382]
      rotation: !Rpy { deg: [-104.855, 0, 123.743] }
