# Procedural development suite scene open_dishwasher_1: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1627687383
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.44435
robot:
  base_pose:
    translation: [1.3698, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.62882, -1.60096, 1.09962]
      rotation: !Rpy { deg: [-108.413, 0, 37.9299] }
