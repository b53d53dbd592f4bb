# Procedural development suite scene closed_dishwasher_6: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 232416244
object:
  name: Dishwasher:100002
  pose:
    translation: [0, 0, 0.023]
robot:
  base_pose:
    translation: [1.1062, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.24343, 1.17389, 0.84163]
      rotation: !Rpy { deg: [-103.613, 0, 134.561] }
