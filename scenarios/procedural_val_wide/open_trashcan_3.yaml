# Procedural development suite scene open_trashcan_3: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1131589020
object:
  name: TrashCan:100003
  pose:
    translation: [0, 0, 0.284]
  joint_positions:
    lid_0_hinge: 1.02452
robot:
  base_pose:
    translation: [0.9236, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.42942, 0.40261, 1.15691]
      rotation: !Rpy { deg: [-105.362, 0, 105.424] }
