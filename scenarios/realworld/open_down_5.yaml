# Real-world-style suite scene open_down_5: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 671294040
object:
  name: cabinet_lshaped_hinge_down
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.309
robot:
  base_pose:
    translation: [0.955, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.5329, -0.44844, 0.85304]
      rotation: !Rpy { deg: [-102.389, 0, 71.0091] }
