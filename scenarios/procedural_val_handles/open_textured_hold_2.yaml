# Procedural development suite scene open_textured_hold_2: open state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1525331521
object:
  name: Microwave:100001:handle_type=hold_textured
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.681115
robot:
  base_pose:
    translation: [0.9803, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.36643, -0.25487, 0.93537]
      rotation: !Rpy { deg: [-108.181, 0, 79.5476] }
