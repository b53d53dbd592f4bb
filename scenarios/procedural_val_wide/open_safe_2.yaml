# Procedural development suite scene open_safe_2: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 780324332
object:
  name: Safe:100002
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.20399
robot:
  base_pose:
    translation: [0.9463, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.48755, -0.34054, 0.9976]
      rotation: !Rpy { deg: [-108.306, 0, 75.7753] }
