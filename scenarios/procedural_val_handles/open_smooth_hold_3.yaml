# Procedural development suite scene open_smooth_hold_3: open state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1995236121
object:
  name: Dishwasher:100001:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.22063
robot:
  base_pose:
    translation: [1.3496, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.60244, -1.57593, 0.904]
      rotation: !Rpy { deg: [-103.443, 0, 38.0028] }
