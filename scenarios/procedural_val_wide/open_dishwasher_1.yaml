# Procedural development suite scene open_dishwasher_1: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 277321617
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 1.28099
robot:
  base_pose:
    translation: [1.3607, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.0955, -1.26388, 1.0268]
      rotation: !Rpy { deg: [-105.736, 0, 53.6739] }
