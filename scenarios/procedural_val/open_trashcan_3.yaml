# Procedural development suite scene open_trashcan_3: open state, cell category=TrashCan.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1129624177
object:
  name: TrashCan:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    lid_0_hinge: 0.281357
robot:
  base_pose:
    translation: [0.9332, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.52748, 0.81747, 0.84194]
      rotation: !Rpy { deg: [-105.714, 0, 147.833] }
