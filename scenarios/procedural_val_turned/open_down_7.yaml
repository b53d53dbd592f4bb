# Procedural development suite scene open_down_7: open state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 2059603554
object:
  name: Safe:100001
  pose:
    translation: [0, -0.2358, 0.5616]
    rotation: !Rpy { deg: [-90, 0, 0] }
  joint_positions:
    door_0_hinge: 1.17895
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.21512, 0.21002, 0.92079]
      rotation: !Rpy { deg: [-108.483, 0, 101.271] }
