# Procedural development suite scene open_down_4: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 469485975
object:
  name: Microwave:100000
  pose:
    translation: [0, 0.1418, 0.5805]
    rotation: !Rpy { deg: [90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.10895
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.40619, -0.68235, 0.85027]
      rotation: !Rpy { deg: [-102.417, 0, 61.0638] }
