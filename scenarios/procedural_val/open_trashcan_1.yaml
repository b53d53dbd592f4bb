# Procedural development suite scene open_trashcan_1: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1848342202
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 0.35493
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.98328, 0.36103, 0.90476]
      rotation: !Rpy { deg: [-107.146, 0, 110.407] }
