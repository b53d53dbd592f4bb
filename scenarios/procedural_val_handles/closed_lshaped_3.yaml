# Procedural development suite scene closed_lshaped_3: closed state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1321529464
object:
  name: Dishwasher:100001:handle_type=lshaped
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1079, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.60712, -0.38699, 1.00898]
      rotation: !Rpy { deg: [-109.972, 0, 76.0413] }
