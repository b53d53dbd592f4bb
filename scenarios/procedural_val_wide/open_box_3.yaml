# Procedural development suite scene open_box_3: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 6895276
object:
  name: Box:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 2.59583
    flap_1_hinge: 0
    flap_2_hinge: 0
    flap_3_hinge: 1.91948
robot:
  base_pose:
    translation: [0.8379, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.9606, -0.77922, 0.798]
      rotation: !Rpy { deg: [-100.619, 0, 52.0667] }
