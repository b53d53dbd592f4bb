# Procedural development suite scene closed_trashcan_2: closed state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1912112503
object:
  name: TrashCan:100000
  pose:
    translation: [0, 0, 0.253]
robot:
  base_pose:
    translation: [0.9197, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.28344, 0.218, 0.85184]
      rotation: !Rpy { deg: [-102.987, 0, 99.6399] }
