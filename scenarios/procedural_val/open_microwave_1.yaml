# Procedural development suite scene open_microwave_1: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1756901407
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.6324
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.36816, -0.39456, 0.87277]
      rotation: !Rpy { deg: [-105.526, 0, 74.3285] }
