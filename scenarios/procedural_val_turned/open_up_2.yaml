# Procedural development suite scene open_up_2: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 880091738
object:
  name: Microwave:100001
  pose:
    translation: [0, -0.1756, 0.5646]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 0.811853
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.10433, -1.03309, 1.00922]
      rotation: !Rpy { deg: [-106.291, 0, 42.6594] }
