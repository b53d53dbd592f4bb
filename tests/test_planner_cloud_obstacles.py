"""The planner with the perceived scene as obstacles (planner.cloud_obstacles): candidates whose
postures meet the voxels are skipped, and the move to the pre-grasp goes around a block that
the straight joint path crosses. The planner alone, its inputs fixed."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from test_motion_planning import BLOCK, Q_GOAL, Q_START, VOXEL
from test_planning_world import _body_point_W

from aograsp_drake.planning_world import PlanningWorld
from aograsp_drake.plant_assembly import MakeArmControllerPlant
from aograsp_drake.scenario import Scenario
from aograsp_drake.station import resolve_scenario_object
from aograsp_drake.systems.grasp_planner import GraspPlanner, Phase
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal
from aograsp_drake.vocabulary import Outcome, SkipReason

# On the left pad's face, in the finger's frame.
PAD_POINT = (0.0, 0.004, 0.0)


@pytest.fixture(scope="module")
def planner_and_world():
    scenario = Scenario()
    params = dc.replace(scenario.planner, cloud_obstacles=True, voxel_size=VOXEL, planning_timeout=5.0)
    world = PlanningWorld(scenario, resolve_scenario_object(scenario))
    planner = GraspPlanner(
        MakeArmControllerPlant(scenario.robot.base_pose), Q_START, params, planning_world=world
    )
    return planner, world


def _proposal(X_WG: RigidTransform) -> WorldGraspProposal:
    return WorldGraspProposal(X_WG, np.array([0.0, 0.0, -1.0]), 0.9, 1.0, 0, X_WG.translation())


def _perceive(planner, proposals, q_now=Q_START, voxels_W=BLOCK):
    context = planner.CreateDefaultContext()
    planner.GetInputPort("grasp_proposals").FixValue(context, AbstractValue.Make(proposals))
    planner.GetInputPort("scores").FixValue(context, AbstractValue.Make(np.ones(100)))
    planner.GetInputPort("panda.state").FixValue(context, np.concatenate([q_now, np.zeros(7)]))
    planner.GetInputPort("gripper.state").FixValue(context, np.zeros(4))
    planner.GetInputPort("obstacle_voxels_W").FixValue(context, AbstractValue.Make(voxels_W))
    Simulator(planner, context).AdvanceTo(0.1)
    return planner.GetOutputPort("plan").Eval(context)


def test_the_move_to_the_pre_grasp_goes_around_the_block(planner_and_world):
    planner, world = planner_and_world
    standoff = planner.params().pregrasp_standoff
    # A grasp whose pre-grasp pose is the hand at Q_GOAL, across the block from Q_START.
    X_WG = planner._fk(Q_GOAL) @ RigidTransform([0.0, 0.0, standoff])
    plan = _perceive(planner, [_proposal(X_WG)])
    assert plan.phase == Phase.PREGRASP and plan.skipped == [], plan.skipped
    assert not world.edge_free(Q_START, plan.q_pregrasp), "the straight line must cross the block"
    path = plan.pregrasp_path
    assert path is not None and plan.move_time == path.end_time()
    # The executed trajectory stays clear of the block (sampled densely) and ends at the pre-grasp.
    samples = [path.value(t).ravel() for t in np.linspace(0.0, path.end_time(), 200)]
    assert all(world.configs_free(samples))
    np.testing.assert_allclose(samples[-1], plan.q_pregrasp, atol=1e-9)
    assert plan.planning_time_s > 0.0


def test_a_grasp_inside_the_seen_scene_is_skipped(planner_and_world):
    planner, _ = planner_and_world
    inside = RigidTransform(planner._fk(Q_START).rotation(), BLOCK.mean(axis=0))
    reachable = planner._fk(Q_START) @ RigidTransform([0.0, 0.0, 0.05])
    plan = _perceive(planner, [_proposal(inside), _proposal(reachable)])
    assert plan.skipped[0][0] == 0
    assert plan.skipped[0][1] in (SkipReason.GRASP_COLLISION, SkipReason.UNREACHABLE)
    assert plan.proposal_index == 1 and plan.pregrasp_path is None  # the straight line was free


def test_a_planning_timeout_is_its_own_skip_reason():
    """The same blocked move with no time to search: the candidate is skipped as
    `planning_timeout` and, with no other, the episode is `no_feasible_grasp` (no traceback)."""
    scenario = Scenario()
    params = dc.replace(scenario.planner, cloud_obstacles=True, voxel_size=VOXEL, planning_timeout=1e-4)
    world = PlanningWorld(scenario, resolve_scenario_object(scenario))
    planner = GraspPlanner(
        MakeArmControllerPlant(scenario.robot.base_pose), Q_START, params, planning_world=world
    )
    X_WG = planner._fk(Q_GOAL) @ RigidTransform([0.0, 0.0, params.pregrasp_standoff])
    plan = _perceive(planner, [_proposal(X_WG)])
    assert plan.skipped == [(0, SkipReason.PLANNING_TIMEOUT)]
    assert plan.phase == Phase.DONE and plan.reason == Outcome.NO_FEASIBLE_GRASP


def test_a_measured_posture_a_hair_past_a_joint_limit_still_plans(planner_and_world):
    """After a retry the arm can rest pressed on a limit, its measured angle 1e-9 rad beyond it
    (seen on the development suite: an eval run ended on the path search's ValueError)."""
    planner, world = planner_and_world
    q_now = Q_START.copy()
    q_now[3] = world.q_upper[3] + 1e-9
    X_WG = planner._fk(Q_START) @ RigidTransform([0.0, 0.0, 0.05])
    plan = _perceive(planner, [_proposal(X_WG)], q_now)
    assert plan.phase == Phase.PREGRASP, plan.skipped


def test_the_fingers_may_touch_the_seen_scene_at_the_grasp_not_on_the_way_to_the_pre_grasp(planner_and_world):
    """A seen cube where a pad is at the grasp is the part being grasped; one that a fingertip
    would sweep through on the way to the pre-grasp is something to go around."""
    planner, world = planner_and_world
    standoff = planner.params().pregrasp_standoff
    X_WG = planner._fk(Q_START) @ RigidTransform([0.0, 0.0, 0.05])
    q_pregrasp = planner.solve_ik(X_WG @ RigidTransform([0.0, 0.0, -standoff]), Q_START)
    q_grasp = planner.solve_ik(X_WG, q_pregrasp)
    at_grasp = _perceive(
        planner, [_proposal(X_WG)], voxels_W=_body_point_W(world, q_grasp, "left_finger", PAD_POINT)[None]
    )
    assert at_grasp.phase == Phase.PREGRASP and at_grasp.skipped == [], at_grasp.skipped
    # The hand swung 0.5 rad about the base: only a fingertip crosses the cube halfway back
    # (3 voxels wide: a fingertip moves about 2 cm per edge check step of joint 1).
    q_now = Q_START + np.array([0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    fingertip_W = _body_point_W(world, 0.5 * (q_now + q_pregrasp), "left_finger", (0.0, 0.004, 0.02))
    offsets = VOXEL * np.stack(np.meshgrid(*3 * [np.arange(-1, 2)], indexing="ij"), -1).reshape(-1, 3)
    swept = _perceive(planner, [_proposal(X_WG)], q_now, voxels_W=fingertip_W + offsets)
    assert swept.phase == Phase.PREGRASP and swept.skipped == [], swept.skipped
    assert world.edge_free(q_now, swept.q_pregrasp), "only the fingers meet the cube"
    path = swept.pregrasp_path
    assert path is not None, "the straight move would sweep a fingertip through the cube"
    # No finger touches the cube (unpadded: edge checks every 0.02 rad can cut a corner of the
    # 5 mm padding, a fingertip moving up to 2 cm between them).
    unpadded = PlanningWorld(Scenario(), resolve_scenario_object(Scenario()), env_padding=0.0)
    unpadded.set_obstacle_voxels(fingertip_W + offsets, VOXEL)
    samples = [path.value(t).ravel() for t in np.linspace(0.0, path.end_time(), 400)]
    with unpadded.fingers_kept_clear():
        assert all(unpadded.configs_free(samples))
