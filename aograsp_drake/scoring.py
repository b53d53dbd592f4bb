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


# Reasons the planner decides on its own: the episode ended before any pull.
_PLANNER_DECIDED = (Outcome.NO_POINTS, Outcome.NO_FEASIBLE_GRASP, Outcome.MISSED)


def score_attempts(attempts: list, records: list, joint_types: dict, task) -> dict:
    """The outcome fields of an episode of one or more attempts.

    `attempts`: (proposal index, planner reason) per attempt, in order; `records`: the monitor's
    record of each attempt; `joint_types`: part link -> joint type. A pull the planner gave up
    on (it guesses `not_actuated` or `slipped` from the arm's own sensing) is scored from the
    monitor's record, like a pull run to the end. The episode succeeds if an attempt did; its
    fields are that attempt's, else those of the last attempt that took a proposal; `attempts`
    lists every attempt's outcome."""
    scored = []
    for (proposal_index, reason), record in zip(attempts, records):
        decided = reason if reason in _PLANNER_DECIDED else ""
        fields = score_episode(decided, record, joint_types.get(record.target_part), task)
        scored.append((proposal_index, fields))
    successes = [i for i, (_, fields) in enumerate(scored) if fields["success"]]
    executed = [i for i, (index, _) in enumerate(scored) if index >= 0]
    chosen = successes[0] if successes else (executed[-1] if executed else len(scored) - 1)
    fields = dict(scored[chosen][1])
    fields["attempt"] = chosen + 1
    fields["attempts"] = [
        {"attempt": i + 1, "proposal_index": int(index), "outcome": f["outcome"]}
        for i, (index, f) in enumerate(scored)
    ]
    return fields
