# Procedural development suite scene open_dishwasher_7: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1158613940
object:
  name: Dishwasher:100003
  pose:
    translation: [0, 0, 0.007]
  joint_positions:
    door_0_hinge: 0.481151
robot:
  base_pose:
    translation: [1.0653, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.96303, -0.65634, 0.91776]
      rotation: !Rpy { deg: [-104.574, 0, 69.5823] }
