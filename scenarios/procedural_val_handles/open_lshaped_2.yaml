# Procedural development suite scene open_lshaped_2: open state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 176863876
object:
  name: Microwave:100001:handle_type=lshaped
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.6324
robot:
  base_pose:
    translation: [0.9816, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.95004, 1.11453, 0.77785]
      rotation: !Rpy { deg: [-100.147, 0, 146.151] }
