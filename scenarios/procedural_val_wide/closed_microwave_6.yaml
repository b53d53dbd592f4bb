# Procedural development suite scene closed_microwave_6: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1208707450
object:
  name: Microwave:100002
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9281, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.70871, 0.77311, 0.79418]
      rotation: !Rpy { deg: [-105.697, 0, 138.47] }
