# Procedural development suite scene open_safe_5: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 250732642
object:
  name: Safe:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.21863
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.25417, -0.12329, 0.93209]
      rotation: !Rpy { deg: [-107.504, 0, 83.5528] }
