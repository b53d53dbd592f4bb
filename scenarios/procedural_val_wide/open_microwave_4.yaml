# Procedural development suite scene open_microwave_4: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 2024604469
object:
  name: Microwave:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.29335
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.36803, -0.37478, 0.72438]
      rotation: !Rpy { deg: [-100.642, 0, 74.4879] }
