# Procedural development suite scene closed_lshaped_2: closed state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 552547096
object:
  name: Microwave:100001:handle_type=lshaped
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9816, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.94152, -0.89776, 0.90609]
      rotation: !Rpy { deg: [-106.706, 0, 44.914] }
