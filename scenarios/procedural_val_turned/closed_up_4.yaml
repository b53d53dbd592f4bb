# Procedural development suite scene closed_up_4: closed state, cell hinge=up.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 47463575
object:
  name: Microwave:100000
  pose:
    translation: [0, -0.1418, 0.5805]
    rotation: !Rpy { deg: [-90, 0, 0] }
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.28853, 0.64844, 0.87219]
      rotation: !Rpy { deg: [-101.757, 0, 117.559] }
