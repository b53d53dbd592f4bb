# Procedural development suite scene open_microwave_0: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1941302809
object:
  name: Microwave:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.13665
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.41239, -0.59411, 0.7501]
      rotation: !Rpy { deg: [-100.775, 0, 65.9633] }
