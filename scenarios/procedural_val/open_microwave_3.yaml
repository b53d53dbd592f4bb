# Procedural development suite scene open_microwave_3: open state, cell category=Microwave.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1766748283
object:
  name: Microwave:100001
  pose:
    translation: [0, 0, 0.35]
  joint_positions:
    door_0_hinge: 1.60406
robot:
  base_pose:
    translation: [0.9836, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [0.70729, -0.94769, 0.77978]
      rotation: !Rpy { deg: [-103.65, 0, 31.1945] }
