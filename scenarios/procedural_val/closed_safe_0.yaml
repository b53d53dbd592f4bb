# Procedural development suite scene closed_safe_0: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 704750837
object:
  name: Safe:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9291, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.15799, 0.22827, 0.7786]
      rotation: !Rpy { deg: [-103.379, 0, 101.316] }
