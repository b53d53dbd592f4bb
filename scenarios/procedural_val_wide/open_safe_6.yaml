# Procedural development suite scene open_safe_6: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 329830697
object:
  name: Safe:100002
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.474662
robot:
  base_pose:
    translation: [0.9463, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.10997, 0.64928, 0.76821]
      rotation: !Rpy { deg: [-100.676, 0, 122.293] }
