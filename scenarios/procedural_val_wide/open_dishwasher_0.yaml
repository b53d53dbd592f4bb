# Procedural development suite scene open_dishwasher_0: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 654955057
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.2844
robot:
  base_pose:
    translation: [1.2487, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.25652, -0.79579, 1.13643]
      rotation: !Rpy { deg: [-108.628, 0, 67.6466] }
