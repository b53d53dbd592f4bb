# Procedural development suite scene open_down_6: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1525331521
object:
  name: Microwave:100001
  pose:
    translation: [0, 0.1756, 0.5646]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 0.681115
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.36772, -0.22635, 0.9448]
      rotation: !Rpy { deg: [-108.181, 0, 79.5476] }
