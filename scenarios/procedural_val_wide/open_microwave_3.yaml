# Procedural development suite scene open_microwave_3: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural --seed 7 --scenes-per-cell 8 --instances 4`; edit the generator, not this file.
random_seed: 1898209039
object:
  name: Microwave:100003
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.50293
robot:
  base_pose:
    translation: [0.9928, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.08516, -1.03504, 0.93371]
      rotation: !Rpy { deg: [-107.273, 0, 41.6169] }
