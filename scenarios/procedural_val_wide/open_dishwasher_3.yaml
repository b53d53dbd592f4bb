# Procedural development suite scene open_dishwasher_3: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1725530382
object:
  name: Dishwasher:100003
  pose:
    translation: [0, 0, 0.007]
  joint_positions:
    door_0_hinge: 1.11814
robot:
  base_pose:
    translation: [1.3163, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.83074, 1.43051, 1.13391]
      rotation: !Rpy { deg: [-108.93, 0, 134.073] }
