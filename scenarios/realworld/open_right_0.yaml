# Real-world-style suite scene open_right_0: open state, cell hinge=right.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 944888643
object:
  name: cabinet_cylindrical_hinge_right
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.8326
robot:
  base_pose:
    translation: [0.964, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.32045, 0.89467, 0.93965]
      rotation: !Rpy { deg: [-104.813, 0, 126.11] }
