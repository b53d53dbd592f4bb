# Real-world-style suite scene open_cardboard_box_0: open state, cell object=cardboard_box.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 916810176
object:
  name: cardboard_box
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 2.61465
    flap_1_hinge: 2.61799
    flap_2_hinge: 1.8531
    flap_3_hinge: 0
robot:
  base_pose:
    translation: [0.86, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.80731, 0.6957, 0.89997]
      rotation: !Rpy { deg: [-106.523, 0, 129.926] }
