# Procedural development suite scene open_box_1: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 284241473
object:
  name: Box:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0
    flap_1_hinge: 2.25236
    flap_2_hinge: 0
    flap_3_hinge: 2.12353
robot:
  base_pose:
    translation: [0.8944, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.95413, 0.48284, 0.86499]
      rotation: !Rpy { deg: [-109.321, 0, 115.337] }
