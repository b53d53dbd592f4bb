# Procedural development suite scene open_up_6: open state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 176863876
object:
  name: Microwave:100001
  pose:
    translation: [0, -0.1756, 0.5646]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.6324
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.95004, 1.17054, 0.87386]
      rotation: !Rpy { deg: [-100.147, 0, 146.151] }
