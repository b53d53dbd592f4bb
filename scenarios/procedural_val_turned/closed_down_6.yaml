# Procedural development suite scene closed_down_6: closed state, cell hinge=down.
# Written by `python -m aograsp_drake.scenes make-suite procedural --scenes-per-cell 8 --turned`; edit the generator, not this file.
random_seed: 1700138882
object:
  name: Microwave:100001
  pose:
    translation: [0, 0.1756, 0.5646]
    rotation: !Rpy { deg: [90, 0, 0] }
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.86478, 0.68381, 0.9082]
      rotation: !Rpy { deg: [-107.871, 0, 129.917] }
