# Procedural development suite scene open_box_5: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1966312124
object:
  name: Box:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0.903261
    flap_1_hinge: 0.749906
    flap_2_hinge: 1.70307
    flap_3_hinge: 0.376936
robot:
  base_pose:
    translation: [0.8944, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.27382, 0.24652, 0.79915]
      rotation: !Rpy { deg: [-101.66, 0, 100.847] }
