# Procedural development suite scene closed_microwave_1: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 835202398
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.91814, -0.83463, 0.8993]
      rotation: !Rpy { deg: [-107.215, 0, 46.2116] }
