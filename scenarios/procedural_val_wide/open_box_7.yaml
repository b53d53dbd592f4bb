# Procedural development suite scene open_box_7: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1413100250
object:
  name: Box:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0
    flap_1_hinge: 2.59583
    flap_2_hinge: 0
    flap_3_hinge: 0.416182
robot:
  base_pose:
    translation: [0.8379, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.97158, -0.29029, 0.78328]
      rotation: !Rpy { deg: [-103.18, 0, 70.6392] }
