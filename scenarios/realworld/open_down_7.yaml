# Real-world-style suite scene open_down_7: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 1245476479
object:
  name: cabinet_textured_hold_hinge_down
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.309
robot:
  base_pose:
    translation: [0.9638, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.131, -0.9686, 0.88851]
      rotation: !Rpy { deg: [-104.521, 0, 42.8973] }
