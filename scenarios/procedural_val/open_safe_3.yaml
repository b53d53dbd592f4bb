# Procedural development suite scene open_safe_3: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1096733869
object:
  name: Safe:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.71183
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.47611, -0.51403, 0.88095]
      rotation: !Rpy { deg: [-101.827, 0, 67.9132] }
