# Procedural development suite scene open_dishwasher_5: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 814582690
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
  joint_positions:
    door_0_hinge: 0.788147
robot:
  base_pose:
    translation: [1.2156, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [2.20774, 0.65065, 0.81741]
      rotation: !Rpy { deg: [-101.011, 0, 108.869] }
