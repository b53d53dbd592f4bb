# Procedural development suite scene open_lshaped_0: open state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 494452713
object:
  name: Microwave:100000:handle_type=lshaped
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.940653
robot:
  base_pose:
    translation: [0.9691, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.21032, 0.59312, 0.81857]
      rotation: !Rpy { deg: [-104.974, 0, 120.927] }
