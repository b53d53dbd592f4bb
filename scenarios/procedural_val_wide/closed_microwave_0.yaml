# Procedural development suite scene closed_microwave_0: closed state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 842335582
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
      translation: [1.1864, 0.88972, 0.84693]
      rotation: !Rpy { deg: [-103.794, 0, 127.961] }
