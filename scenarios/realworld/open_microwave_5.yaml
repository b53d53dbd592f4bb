# Real-world-style suite scene open_microwave_5: open state, cell object=microwave.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 1441285326
object:
  name: microwave_b
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.56489
robot:
  base_pose:
    translation: [0.977, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.29218, -0.05482, 0.80781]
      rotation: !Rpy { deg: [-104.759, 0, 88.3825] }
