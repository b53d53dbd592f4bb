# Procedural development suite scene closed_lshaped_1: closed state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1162779116
object:
  name: Dishwasher:100000:handle_type=lshaped
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1249, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.61288, -0.69278, 0.86236]
      rotation: !Rpy { deg: [-104.227, 0, 65.9654] }
