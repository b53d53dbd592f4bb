# Procedural development suite scene open_cylindrical_1: open state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 426303516
object:
  name: Dishwasher:100000:handle_type=bar
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.953336
robot:
  base_pose:
    translation: [1.2062, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.17818, -0.84236, 1.04943]
      rotation: !Rpy { deg: [-106.72, 0, 65.8435] }
