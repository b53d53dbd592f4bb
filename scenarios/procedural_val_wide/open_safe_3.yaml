# Procedural development suite scene open_safe_3: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 832004523
object:
  name: Safe:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.60552
robot:
  base_pose:
    translation: [0.9897, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.81812, 1.14531, 0.85199]
      rotation: !Rpy { deg: [-101.48, 0, 149.154] }
