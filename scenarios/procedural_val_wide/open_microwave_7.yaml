# Procedural development suite scene open_microwave_7: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 2140549777
object:
  name: Microwave:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.74455
robot:
  base_pose:
    translation: [0.9928, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.27098, 0.62449, 0.83987]
      rotation: !Rpy { deg: [-103.95, 0, 123.254] }
