# Procedural development suite scene open_box_2: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 108886129
object:
  name: Box:100002
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 1.70582
robot:
  base_pose:
    translation: [0.9542, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.08543, 0.95429, 1.04791]
      rotation: !Rpy { deg: [-101.124, 0, 130.82] }
