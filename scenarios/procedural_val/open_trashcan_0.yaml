# Procedural development suite scene open_trashcan_0: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1349431588
object:
  name: TrashCan:100000
  pose:
    translation: [0, 0, 0.253]
  joint_positions:
    lid_0_hinge: 1.07949
robot:
  base_pose:
    translation: [0.9197, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.86021, 1.26598, 1.26964]
      rotation: !Rpy { deg: [-109.257, 0, 145.01] }
