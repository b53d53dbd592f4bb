# Procedural development suite scene closed_dishwasher_1: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1162779116
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1113, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.58905, -0.68549, 0.85267]
      rotation: !Rpy { deg: [-104.227, 0, 65.9654] }
