# Procedural development suite scene closed_microwave_3: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 2005843177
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
      translation: [1.11579, -0.32794, 0.84005]
      rotation: !Rpy { deg: [-105.715, 0, 72.9354] }
