# Procedural development suite scene open_up_7: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 2107100304
object:
  name: Safe:100001
  pose:
    translation: [0, 0.2358, 0.5616]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 0.461606
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.82266, 1.11609, 1.01869]
      rotation: !Rpy { deg: [-108.899, 0, 146.715] }
