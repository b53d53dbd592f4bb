# Procedural development suite scene closed_microwave_4: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 199408321
object:
  name: Microwave:100000
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.35655, 0.49291, 0.81517]
      rotation: !Rpy { deg: [-103.004, 0, 110.612] }
