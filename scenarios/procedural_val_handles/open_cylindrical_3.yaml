# Procedural development suite scene open_cylindrical_3: open state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 945702738
object:
  name: Dishwasher:100001:handle_type=bar
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.848388
robot:
  base_pose:
    translation: [1.2421, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.3214, -0.31643, 1.01549]
      rotation: !Rpy { deg: [-106.202, 0, 81.0274] }
