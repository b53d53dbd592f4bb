# Real-world-style suite scene open_drawer_5: open state, cell object=drawer.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 852018189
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
      translation: [0.9047, -0.85821, 0.65266]
      rotation: !Rpy { deg: [-100.049, 0, 41.3732] }
