# Procedural development suite scene closed_cylindrical_2: closed state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 595598246
object:
  name: Microwave:100001:handle_type=bar
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.30176, 0.65406, 0.91621]
      rotation: !Rpy { deg: [-105.436, 0, 117.54] }
