"""Whole episodes with the arm: a hand-placed handle grasp opens the part; a grasp on the fixed
body is `not_actuated`. Perception is bypassed (fixed proposals) so the test isolates the planner,
the controller, the gripper and the scoring."""

import math

import numpy as np
import pytest
from conftest import library_object_scenario
from pydrake.math import RigidTransform, RotationMatrix

from aograsp_drake.episode import run_episode
from aograsp_drake.grasping.handles import handle_grasp, joint_motion
from aograsp_drake.objects import resolve_object
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal
from aograsp_drake.vocabulary import Outcome

PULL_BACK_G = np.array([0.0, 0.0, -1.0])  # the surface normal away from the object, in G
# N: the hand force at the end of the close, from the arm's external joint torques, that told
# wedges from pinches on the development and wide validation suites (README).
WEDGE_HAND_FORCE = 17.0


def _proposal(scenario: Scenario, X_OG: RigidTransform) -> WorldGraspProposal:
    X_WG = scenario.object.pose.GetDeterministicValue() @ X_OG
    return WorldGraspProposal(X_WG, PULL_BACK_G, 1.0, 1.0, 0, X_WG.translation())


def _handle_grasp(object_name: str) -> RigidTransform:
    (part,) = [p for p in resolve_object(object_name).metadata["parts"] if p["handles"]][:1]
    return RigidTransform(handle_grasp(part["handles"][0]))


@pytest.mark.parametrize("object_name", ["cabinet_cylindrical_hinge_left", "drawer"])
def test_handle_grasp_opens_the_part(object_name):
    scenario = library_object_scenario(object_name)
    summary = run_episode(scenario, fixed_proposals=[_proposal(scenario, _handle_grasp(object_name))])
    assert summary["outcome"] == "success", summary
    joint = resolve_object(object_name).metadata["joints"][0]
    if joint["type"] == "revolute":
        assert math.degrees(summary["joint_displacement"]) >= 20.0
    else:
        assert summary["joint_displacement"] >= 0.05
    assert summary["contact_kept"]
    # The arm's own record of the pull: the hand went the planned way, no faster than commanded.
    (attempt,) = summary["attempts"]
    commanded = scenario.planner.pull_speed * scenario.planner.actuation_duration
    assert 0.05 < attempt["pull_along_plan_m"] <= attempt["pull_travel_m"] <= 1.02 * commanded
    # The pads pressed on the handle from opposite sides, and the arm felt little of it.
    assert attempt["pad_wedge_angle_deg"] < 20.0
    assert np.linalg.norm(attempt["close_hand_force_G_N"]) < WEDGE_HAND_FORCE


def test_grasp_on_the_fixed_cabinet_body_is_not_actuated():
    """Door open 90°: pinch the carcass's top panel at its front edge (approach -x, fingers
    closing across the panel's thickness); held, but nothing it holds can move."""
    name = "cabinet_cylindrical_hinge_left"
    metadata = resolve_object(name).metadata
    (joint,) = metadata["joints"]
    scenario = library_object_scenario(name, {joint["name"]: math.radians(90.0)})
    wall, depth, height = (metadata["params"][k] for k in ("wall", "depth", "height"))
    R_OG = RotationMatrix(np.column_stack([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]]))
    X_OG = RigidTransform(R_OG, [depth / 2 - 0.015, 0.1, height - wall / 2])
    summary = run_episode(scenario, fixed_proposals=[_proposal(scenario, X_OG)])
    assert summary["outcome"] == "not_actuated", summary
    assert summary["target_part"] == ""
    # Across the panel's thickness the pads press on its two parallel faces.
    assert summary["attempts"][0]["pad_wedge_angle_deg"] < 10.0


def test_a_pinch_across_a_door_corner_is_a_wedge_that_slips():
    """A closed dishwasher door pinched across its bottom corner (approach -x into the front,
    the closing axis 25° from vertical: the grasp a development scene's top proposal took). The
    pads end on the door's bottom and side faces, perpendicular to each other, and the part
    is squeezed out as the pull starts."""
    scenario = library_object_scenario("Dishwasher:100003")
    y_G = np.array([0.0, -0.422, -0.907])
    y_G /= np.linalg.norm(y_G)
    z_G = np.array([-1.0, 0.0, 0.0])
    R_OG = RotationMatrix(np.column_stack([np.cross(y_G, z_G), y_G, z_G]))
    summary = run_episode(
        scenario, fixed_proposals=[_proposal(scenario, RigidTransform(R_OG, [0.364, 0.289, 0.101]))]
    )
    assert summary["outcome"] == Outcome.SLIPPED, summary
    assert summary["attempts"][0]["pad_wedge_angle_deg"] > 60.0
    # The squeeze pushes the part out, and the hand back: the arm's joint torques feel it.
    assert np.linalg.norm(summary["attempts"][0]["close_hand_force_G_N"]) > WEDGE_HAND_FORCE


def test_no_feasible_grasp_ends_cleanly():
    scenario = library_object_scenario("drawer")
    far_away = RigidTransform(RotationMatrix(), [5.0, 5.0, 5.0])
    summary = run_episode(scenario, fixed_proposals=[_proposal(scenario, far_away)])
    assert summary["outcome"] == "no_feasible_grasp"
    assert summary["proposals_skipped"] == 1
    assert summary["skip_reasons"] == {"unreachable": 1}


def test_an_open_door_pushed_shut_is_closed_instead_not_success():
    """The door 40° open, its handle grasped, the pull aimed into the door (+z_G, the approach)
    instead of out of it: the door swings shut. Moving a joint is not opening it."""
    name = "cabinet_cylindrical_hinge_left"
    (joint,) = resolve_object(name).metadata["joints"]
    (part,) = [p for p in resolve_object(name).metadata["parts"] if p["handles"]][:1]
    scenario = library_object_scenario(name, {joint["name"]: math.radians(40.0)})
    X_OP = joint_motion(joint, math.radians(40.0))
    X_OG = RigidTransform(handle_grasp(part["handles"][0], X_OP))
    X_WG = scenario.object.pose.GetDeterministicValue() @ X_OG
    push_in_G = np.array([0.0, 0.0, 1.0])
    summary = run_episode(
        scenario, fixed_proposals=[WorldGraspProposal(X_WG, push_in_G, 1.0, 1.0, 0, X_WG.translation())]
    )
    assert summary["outcome"] == Outcome.CLOSED_INSTEAD, summary
    assert not summary["success"]
    assert math.degrees(summary["joint_closing"]) >= 10.0 and summary["joint_displacement"] < math.radians(
        10.0
    )
    assert summary["object_joint_displacement"][0] < 0.0
    # Seen from the arm, the hand moved the planned way: only the part's state tells shut from open.
    assert summary["attempts"][0]["pull_along_plan_m"] > 0.03


def test_a_missed_first_attempt_is_retried_with_the_next_proposal():
    """planner.max_attempts = 2: the first scripted grasp closes on air 8 cm in front of the
    handle (missed), the arm backs out, goes home, perceives again and takes the handle grasp,
    which opens the door. Both attempts are in the summary, and the second had its time: the
    episode may last max_attempts x simulation_duration (here 2 x 12 s)."""
    name = "cabinet_cylindrical_hinge_left"
    scenario = library_object_scenario(name)
    scenario.planner.max_attempts = 2
    X_OG = _handle_grasp(name)
    in_front = RigidTransform(X_OG.rotation(), X_OG.translation() - 0.08 * X_OG.rotation().col(2))
    summary = run_episode(
        scenario, fixed_proposals=[_proposal(scenario, in_front), _proposal(scenario, X_OG)]
    )
    assert summary["outcome"] == Outcome.SUCCESS and summary["attempt"] == 2, summary
    assert [a["outcome"] for a in summary["attempts"]] == [Outcome.MISSED, Outcome.SUCCESS]
    assert [a["proposal_index"] for a in summary["attempts"]] == [0, 1]
    # Only the second attempt pulled, and its pull is recorded as its own.
    assert "pull_travel_m" not in summary["attempts"][0] and summary["attempts"][1]["pull_travel_m"] > 0.05
    assert scenario.simulation_duration < summary["sim_time"] <= 2 * scenario.simulation_duration


def test_one_attempt_is_the_papers_protocol():
    """The default (max_attempts = 1): the same missed first grasp ends the episode."""
    name = "cabinet_cylindrical_hinge_left"
    scenario = library_object_scenario(name)
    X_OG = _handle_grasp(name)
    in_front = RigidTransform(X_OG.rotation(), X_OG.translation() - 0.08 * X_OG.rotation().col(2))
    summary = run_episode(
        scenario, fixed_proposals=[_proposal(scenario, in_front), _proposal(scenario, X_OG)]
    )
    (attempt,) = summary["attempts"]
    assert summary["outcome"] == Outcome.MISSED
    assert {k: attempt[k] for k in ("attempt", "proposal_index", "outcome")} == {
        "attempt": 1,
        "proposal_index": 0,
        "outcome": Outcome.MISSED,
    }
    # The pads closed on air, 8 cm in front of the handle: the arm felt nothing.
    assert np.linalg.norm(attempt["close_hand_force_G_N"]) < 1.0
