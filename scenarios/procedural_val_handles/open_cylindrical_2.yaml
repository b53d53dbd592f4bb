# Procedural development suite scene open_cylindrical_2: open state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 880091738
object:
  name: Microwave:100001:handle_type=bar
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.811853
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.10433, -1.06716, 0.93616]
      rotation: !Rpy { deg: [-106.291, 0, 42.6594] }
