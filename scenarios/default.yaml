# The default episode: the reconfigurable cabinet with the cylindrical bar handle, hinge on the
# left, closed, seen by one RGB-D camera; the Franka + Robotiq 2F-85 in front of it.
random_seed: 0
simulation_duration: 12.0
object:
  name: cabinet_cylindrical_hinge_left
policy:
  name: aograsp
