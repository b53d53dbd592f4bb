# Procedural development suite scene closed_box_2: closed state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 595598246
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
      translation: [1.25431, 0.65406, 0.93281]
      rotation: !Rpy { deg: [-105.436, 0, 117.54] }
