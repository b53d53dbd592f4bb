# Real-world-style suite scene open_microwave_0: open state, cell object=microwave.
# Written by `python -m aograsp_drake.scenes make-suite realworld`; edit the generator, not this file.
random_seed: 2119161087
object:
  name: microwave_a
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.87428
robot:
  base_pose:
    translation: [0.972, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.35819, 0.24068, 0.79557]
      rotation: !Rpy { deg: [-103.564, 0, 105.779] }
