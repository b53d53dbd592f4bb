# Procedural development suite scene open_dishwasher_2: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 585528511
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.765367
robot:
  base_pose:
    translation: [1.1063, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.29445, 1.54409, 0.95235]
      rotation: !Rpy { deg: [-105.622, 0, 145.927] }
