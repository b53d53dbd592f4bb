# Procedural development suite scene open_dishwasher_6: open state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1423561448
object:
  name: Dishwasher:100002
  pose:
    translation: [0, 0, 0.023]
  joint_positions:
    door_0_hinge: 1.03586
robot:
  base_pose:
    translation: [1.2631, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.87742, 1.28327, 0.92913]
      rotation: !Rpy { deg: [-103.769, 0, 129.666] }
