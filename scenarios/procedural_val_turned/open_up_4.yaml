# Procedural development suite scene open_up_4: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 494452713
object:
  name: Microwave:100000
  pose:
    translation: [0, -0.1418, 0.5805]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 0.940653
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.21177, 0.6279, 0.94403]
      rotation: !Rpy { deg: [-104.974, 0, 120.927] }
