# Procedural development suite scene open_textured_hold_0: open state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 469485975
object:
  name: Microwave:100000:handle_type=hold_textured
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.10895
robot:
  base_pose:
    translation: [0.9755, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.40652, -0.72375, 0.8023]
      rotation: !Rpy { deg: [-102.417, 0, 61.0638] }
