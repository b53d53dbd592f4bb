# Procedural development suite scene open_microwave_1: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 281489983
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.412208
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.79529, -0.84329, 0.89619]
      rotation: !Rpy { deg: [-109.064, 0, 39.7515] }
