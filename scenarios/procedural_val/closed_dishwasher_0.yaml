# Procedural development suite scene closed_dishwasher_0: closed state, cell category=Dishwasher.
# Written by `python -m aograsp_drake.scenes make-suite procedural`; edit the generator, not this file.
random_seed: 47463575
object:
  name: Dishwasher:100000
  pose:
    translation: [0, 0, 0]
robot:
  base_pose:
    translation: [1.0768, 0, 0]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
cameras:
  camera0:
    X_PB:
      translation: [1.52372, 0.77673, 0.7805]
      rotation: !Rpy { deg: [-101.757, 0, 117.559] }
