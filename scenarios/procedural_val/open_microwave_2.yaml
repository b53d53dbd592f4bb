# Procedural development suite scene open_microwave_2: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1274239749
object:
  name: Microwave:100000
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 0.422576
robot:
  base_pose:
    translation: [0.974, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.05811, -0.20646, 0.82606]
      rotation: !Rpy { deg: [-109.1, 0, 78.7812] }
