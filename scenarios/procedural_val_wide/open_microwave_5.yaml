# Procedural development suite scene open_microwave_5: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1626632762
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.643297
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.51435, 0.07624, 0.96071]
      rotation: !Rpy { deg: [-107.483, 0, 94.3344] }
