# Procedural development suite scene open_box_4: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1753155266
object:
  name: Box:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    flap_0_hinge: 0
    flap_1_hinge: 2.51443
robot:
  base_pose:
    translation: [0.9223, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.96337, 0.77194, 0.99237]
      rotation: !Rpy { deg: [-108.777, 0, 126.244] }
