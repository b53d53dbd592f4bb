# Procedural development suite scene open_safe_2: open state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 353044762
object:
  name: Safe:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.726845
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.29916, -0.63288, 0.96215]
      rotation: !Rpy { deg: [-108.631, 0, 62.3804] }
