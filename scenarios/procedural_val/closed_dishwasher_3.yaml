# Procedural development suite scene closed_dishwasher_3: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 1321529464
object:
  name: Dishwasher:100001
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.1113, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.61162, -0.38769, 1.01003]
      rotation: !Rpy { deg: [-109.972, 0, 76.0413] }
