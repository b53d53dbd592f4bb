# Procedural development suite scene closed_safe_1: closed state, cell category=Safe.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1911849613
object:
  name: Safe:100001
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9023, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.85927, -0.5411, 0.87707]
      rotation: !Rpy { deg: [-106.232, 0, 57.2589] }
