# Procedural development suite scene open_trashcan_2: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1679665483
object:
  name: TrashCan:100000
  pose:
    translation: [0, 0, 0.253]
  joint_positions:
    lid_0_hinge: 1.27791
robot:
  base_pose:
    translation: [0.9197, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.48982, 0.19629, 1.17367]
      rotation: !Rpy { deg: [-105.783, 0, 97.3681] }
