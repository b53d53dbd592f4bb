# Procedural development suite scene closed_trashcan_1: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 111714893
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.01737, -0.20306, 0.72703]
      rotation: !Rpy { deg: [-101.985, 0, 78.5462] }
