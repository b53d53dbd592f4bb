# Procedural development suite scene open_box_1: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 362878942
object:
  name: Box:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0
    flap_1_hinge: 0
    flap_2_hinge: 1.86019
    flap_3_hinge: 0
robot:
  base_pose:
    translation: [0.8944, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.97434, -0.36693, 0.79154]
      rotation: !Rpy { deg: [-103.983, 0, 69.9218] }
