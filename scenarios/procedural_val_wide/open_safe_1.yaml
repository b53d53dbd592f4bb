# Procedural development suite scene open_safe_1: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 812136072
object:
  name: Safe:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.256582
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.9236, 0.75979, 0.90329]
      rotation: !Rpy { deg: [-105.424, 0, 131.318] }
