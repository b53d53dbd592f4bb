# Procedural development suite scene closed_box_0: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 161576974
object:
  name: Box:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9223, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.95485, 0.28167, 0.76651]
      rotation: !Rpy { deg: [-102.698, 0, 106.435] }
