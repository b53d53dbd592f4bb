# Procedural development suite scene open_dishwasher_0: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 196017830
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.02558
robot:
  base_pose:
    translation: [1.1974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.34125, -1.58548, 1.01872]
      rotation: !Rpy { deg: [-107.192, 0, 33.4038] }
