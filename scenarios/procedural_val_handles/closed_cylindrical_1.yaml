# Procedural development suite scene closed_cylindrical_1: closed state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 35492827
object:
  name: Dishwasher:100000:handle_type=bar
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.41764, 1.04408, 1.02468]
      rotation: !Rpy { deg: [-109.128, 0, 127.592] }
