# Procedural development suite scene open_dishwasher_4: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1923688437
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.07709
robot:
  base_pose:
    translation: [1.2109, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.99499, -1.15195, 1.00417]
      rotation: !Rpy { deg: [-105.637, 0, 55.7612] }
