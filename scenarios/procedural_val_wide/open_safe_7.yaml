# Procedural development suite scene open_safe_7: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 69918474
object:
  name: Safe:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.779915
robot:
  base_pose:
    translation: [0.9897, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.15092, 0.51623, 0.88372]
      rotation: !Rpy { deg: [-104.55, 0, 116.37] }
