# Procedural development suite scene open_textured_hold_1: open state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 485050904
object:
  name: Dishwasher:100000:handle_type=hold_textured
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.564673
robot:
  base_pose:
    translation: [1.1286, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.08957, 0.33999, 0.95813]
      rotation: !Rpy { deg: [-105.541, 0, 100.335] }
