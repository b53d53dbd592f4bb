# Procedural development suite scene closed_cylindrical_0: closed state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 161576974
object:
  name: Microwave:100000:handle_type=bar
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.00085, 0.28167, 0.71611]
      rotation: !Rpy { deg: [-102.698, 0, 106.435] }
