# Procedural development suite scene open_dishwasher_3: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 518994644
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.4679
robot:
  base_pose:
    translation: [1.1113, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.54875, -1.33489, 0.85734]
      rotation: !Rpy { deg: [-102.883, 0, 44.9466] }
