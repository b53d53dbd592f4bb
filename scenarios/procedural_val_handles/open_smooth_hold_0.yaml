# Procedural development suite scene open_smooth_hold_0: open state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 915743487
object:
  name: Microwave:100000:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.565693
robot:
  base_pose:
    translation: [0.9674, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.98966, 0.6096, 0.86509]
      rotation: !Rpy { deg: [-109.235, 0, 126.226] }
