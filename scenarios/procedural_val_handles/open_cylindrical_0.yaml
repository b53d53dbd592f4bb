# Procedural development suite scene open_cylindrical_0: open state, cell handle=cylindrical.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 2140277470
object:
  name: Microwave:100000:handle_type=bar
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.49448
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.17127, -0.67741, 0.71131]
      rotation: !Rpy { deg: [-100.52, 0, 57.6771] }
