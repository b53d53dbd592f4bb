"""Turns a pad-opening command into the finger actuator's PD target, like the 2F-85's firmware.

The real gripper is commanded by position with a force limit: closing on a part, it stops at
the part and squeezes with the set force. In simulation the finger actuator is a SAP PD
controller whose effort limit is twice the grip force (one actuator drives both coupled pads).
A command at either end of the stroke aims far past the joint limit, so the PD saturates at
that limit and the pads squeeze (or open) with full force at a damping-limited speed;
commands in between give that opening.
"""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from aograsp_drake.gripper_geometry import MAX_OPENING

# How far past the stroke's ends a "close"/"open" command aims (m of finger travel).
OVERTRAVEL = 0.2
# Commands within this distance of 0 or MAX_OPENING mean "close" / "open fully".
END_TOLERANCE = 1e-3


def desired_finger_travel(opening: float) -> float:
    """Each finger's target inward travel for a commanded pad opening (m)."""
    if opening <= END_TOLERANCE:
        return MAX_OPENING / 2 + OVERTRAVEL
    if opening >= MAX_OPENING - END_TOLERANCE:
        return -OVERTRAVEL
    return (MAX_OPENING - opening) / 2


class GripperDriver(LeafSystem):
    """Input `opening` (m, 1); output `desired_state` (q, v of the actuated finger, 2)."""

    def __init__(self):
        LeafSystem.__init__(self)
        self.DeclareVectorInputPort("opening", 1)
        # Depends only on the input, so Drake's cache recomputes it only when the command changes.
        self.DeclareVectorOutputPort(
            "desired_state",
            2,
            self._calc_desired_state,
            prerequisites_of_calc={self.all_input_ports_ticket()},
        )

    def _calc_desired_state(self, context, output: BasicVector) -> None:
        (opening,) = self.get_input_port(0).Eval(context)
        output.SetFromVector(np.array([desired_finger_travel(float(opening)), 0.0]))
