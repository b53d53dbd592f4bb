# Procedural development suite scene open_box_0: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 945702738
object:
  name: Box:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 2.51443
    flap_1_hinge: 0
robot:
  base_pose:
    translation: [0.9223, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.42047, -0.29, 1.00412]
      rotation: !Rpy { deg: [-106.202, 0, 81.0274] }
