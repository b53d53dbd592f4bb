# Procedural development suite scene closed_smooth_hold_3: closed state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 2005843177
object:
  name: Dishwasher:100001:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1038, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.61942, -0.48232, 0.88843]
      rotation: !Rpy { deg: [-105.715, 0, 72.9354] }
