# Procedural development suite scene open_textured_hold_3: open state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 2059603554
object:
  name: Dishwasher:100001:handle_type=hold_textured
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.885529
robot:
  base_pose:
    translation: [1.2569, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.34245, 0.40212, 1.11367]
      rotation: !Rpy { deg: [-108.483, 0, 101.271] }
