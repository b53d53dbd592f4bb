# Procedural development suite scene closed_textured_hold_1: closed state, cell handle=textured_hold.
# Written by `python -m aograsp_drake.scenes make-suite procedural --handles`; edit the generator, not this file.
random_seed: 1911849613
object:
  name: Dishwasher:100000:handle_type=hold_textured
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1286, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.50818, -0.93037, 0.93191]
      rotation: !Rpy { deg: [-106.232, 0, 57.2589] }
