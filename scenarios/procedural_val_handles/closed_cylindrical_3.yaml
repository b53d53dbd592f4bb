# Procedural development suite scene closed_cylindrical_3: closed state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1752032166
object:
  name: Dishwasher:100001:handle_type=bar
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1113, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.88523, -1.42444, 0.9805]
      rotation: !Rpy { deg: [-108.574, 0, 30.3286] }
