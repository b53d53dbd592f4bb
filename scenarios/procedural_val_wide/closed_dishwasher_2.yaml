# Procedural development suite scene closed_dishwasher_2: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1326161204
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
      translation: [1.40647, -0.98189, 0.84429]
      rotation: !Rpy { deg: [-103.695, 0, 54.0728] }
