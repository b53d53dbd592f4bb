# Procedural development suite scene closed_smooth_hold_0: closed state, cell handle=smooth_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1511830743
object:
  name: Microwave:100000:handle_type=hold_smooth
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9674, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.23544, 0.48833, 0.87368]
      rotation: !Rpy { deg: [-106.505, 0, 112.265] }
