# Procedural development suite scene open_microwave_6: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 870399045
object:
  name: Microwave:100002
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.527213
robot:
  base_pose:
    translation: [0.9281, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.16104, 0.75436, 0.8891]
      rotation: !Rpy { deg: [-106.445, 0, 125.944] }
