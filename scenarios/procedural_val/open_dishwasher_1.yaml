# Procedural development suite scene open_dishwasher_1: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1627687383
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.28099
robot:
  base_pose:
    translation: [1.3607, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.61906, -1.59432, 1.09853]
      rotation: !Rpy { deg: [-108.413, 0, 37.9299] }
