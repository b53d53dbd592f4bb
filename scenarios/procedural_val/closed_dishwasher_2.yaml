# Procedural development suite scene closed_dishwasher_2: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 552547096
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.0768, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.22724, -1.19547, 0.93776]
      rotation: !Rpy { deg: [-106.706, 0, 44.914] }
