# Procedural development suite scene open_dishwasher_2: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1471988717
object:
  name: Dishwasher:100002
  pose:
    translation: [0, 0, 0.023]
  joint_positions:
    door_0_hinge: 0.277669
robot:
  base_pose:
    translation: [1.1062, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.81603, 0.58622, 0.9547]
      rotation: !Rpy { deg: [-106.32, 0, 109.343] }
