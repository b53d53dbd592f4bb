# Procedural development suite scene open_box_3: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 2088704473
object:
  name: Box:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0
    flap_1_hinge: 0
    flap_2_hinge: 0.947361
    flap_3_hinge: 1.63245
robot:
  base_pose:
    translation: [0.8944, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.96227, -0.11517, 0.86657]
      rotation: !Rpy { deg: [-109.31, 0, 83.1303] }
