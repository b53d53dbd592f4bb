# Procedural development suite scene closed_lshaped_0: closed state, cell handle=lshaped.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 47463575
object:
  name: Microwave:100000:handle_type=lshaped
  pose:
    translation: [0, 0, 0.35]
robot:
  base_pose:
    translation: [0.9691, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.28608, 0.64844, 0.78349]
      rotation: !Rpy { deg: [-101.757, 0, 117.559] }
