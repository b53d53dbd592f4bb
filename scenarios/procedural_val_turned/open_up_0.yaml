# Procedural development suite scene open_up_0: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 2140277470
object:
  name: Microwave:100000
  pose:
    translation: [0, -0.1418, 0.5805]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.49448
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.19426, -0.64659, 0.85044]
      rotation: !Rpy { deg: [-100.52, 0, 57.6771] }
