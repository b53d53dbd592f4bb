"""Episode outcomes, from the planner's plan and the monitor's record. No pydrake here.

success = the target part's joint moved at least the threshold toward open (+q, the object
metadata's convention; revolute ≥ 10°, prismatic ≥ 5 cm by default, `TaskConfig`) AND a
gripper pad kept touching that part through the whole actuation (gaps up to
`max_contact_gap` s are forgiven; point contact chatters).
Reasons: no_points (empty segmentation), no_feasible_grasp (no proposal reachable), missed
(the gripper closed on nothing), slipped (contact with the part lost during the actuation),
closed_instead (held, and the part moved the threshold toward closed: an open door pushed
shut), not_actuated (held, or only a fixed part held, but the joint did not move enough),
success.
"""

import math

from aograsp_drake.vocabulary import Outcome


def joint_moved_enough(
    joint_type: str, distance: float, revolute_success_deg: float, prismatic_success_m: float
) -> bool:
    """Whether a joint's travel in one direction (rad or m, ≥ 0) reaches the task's threshold."""
    if joint_type == "revolute":
        return math.degrees(distance) >= revolute_success_deg
    return distance >= prismatic_success_m


def score_episode(
    plan_reason: str, record, joint_type: str | None, task, max_contact_gap: float = 0.05
) -> dict:
    """The outcome fields of one episode (a JSON-ready dict). `joint_displacement` is how far
    the target joint opened (rad or m), `joint_closing` how far it closed."""
    fields = {
        "target_part": record.target_part,
        "parts_touched_at_actuation_start": list(record.parts_touched_at_start),
        "joint_displacement": round(float(record.max_target_opening), 6),
        "joint_closing": round(float(record.max_target_closing), 6),
        "contact_kept": bool(
            record.actuation_started
            and record.longest_contact_gap <= max_contact_gap
            and record.contact_at_end
        ),
        "longest_contact_gap_s": round(float(record.longest_contact_gap), 3),
        "touched_fixed_parts": bool(record.touched_fixed_parts),
        "max_penetration_mm": round(1000.0 * float(record.max_penetration), 3),
    }

    def moved_enough(distance: float) -> bool:
        return joint_moved_enough(joint_type, distance, task.revolute_success_deg, task.prismatic_success_m)

    if plan_reason:
        outcome = plan_reason
    elif not record.actuation_started:
        outcome = Outcome.INCOMPLETE
    elif not record.target_part or joint_type is None:
        outcome = Outcome.NOT_ACTUATED
    elif not fields["contact_kept"]:
        outcome = Outcome.SLIPPED
    elif moved_enough(record.max_target_opening):
        outcome = Outcome.SUCCESS
    elif moved_enough(record.max_target_closing):
        outcome = Outcome.CLOSED_INSTEAD
    else:
        outcome = Outcome.NOT_ACTUATED
    return {"outcome": str(outcome), "success": outcome == Outcome.SUCCESS, **fields}
