# Procedural development suite scene open_lshaped_3: open state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 2107100304
object:
  name: Dishwasher:100001:handle_type=lshaped
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.346722
robot:
  base_pose:
    translation: [1.1079, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.15082, 1.48596, 1.03452]
      rotation: !Rpy { deg: [-108.899, 0, 146.715] }
