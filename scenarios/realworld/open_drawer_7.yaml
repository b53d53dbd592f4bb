# Real-world-style suite scene open_drawer_7: open state, cell object=drawer.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 2058168375
object:
  name: drawer
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    drawer_0_slide: 0.2306
robot:
  base_pose:
    translation: [0.977, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.46695, 0.20752, 0.93128]
      rotation: !Rpy { deg: [-109.833, 0, 98.9468] }
