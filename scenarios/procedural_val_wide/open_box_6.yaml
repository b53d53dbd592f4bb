# Procedural development suite scene open_box_6: open state, cell category=Box.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 939287245
object:
  name: Box:100002
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 0.746736
robot:
  base_pose:
    translation: [0.9542, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.83776, 1.07678, 1.06596]
      rotation: !Rpy { deg: [-105.384, 0, 142.601] }
