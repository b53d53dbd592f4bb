"""The planner alone with fixed inputs: infeasible proposals are skipped, empty inputs end cleanly."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator

from aograsp_drake.plant_assembly import MakeArmControllerPlant
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_planner import GraspPlanner, Phase, min_jerk
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal


@pytest.fixture(scope="module")
def planner():
    scenario = Scenario()
    return GraspPlanner(
        MakeArmControllerPlant(scenario.robot.base_pose), np.asarray(scenario.robot.initial_positions)
    ), scenario


def _proposal(p_WG, R_WG: RotationMatrix) -> WorldGraspProposal:
    return WorldGraspProposal(
        X_WG=RigidTransform(R_WG, p_WG),
        direction_of_motion_G=np.array([0.0, 0.0, -1.0]),
        score=0.9,
        quality=1.0,
        point_index=0,
        p_WPoint=np.asarray(p_WG, float),
    )


def _run_perception(planner_and_scenario, proposals, scores):
    planner, scenario = planner_and_scenario
    context = planner.CreateDefaultContext()
    planner.GetInputPort("grasp_proposals").FixValue(context, AbstractValue.Make(proposals))
    planner.GetInputPort("scores").FixValue(context, AbstractValue.Make(np.asarray(scores, float)))
    q0 = np.asarray(scenario.robot.initial_positions)
    planner.GetInputPort("panda.state").FixValue(context, np.concatenate([q0, np.zeros(7)]))
    planner.GetInputPort("gripper.state").FixValue(context, np.zeros(4))
    simulator = Simulator(planner, context)
    simulator.AdvanceTo(0.1)
    return planner.GetOutputPort("plan").Eval(context)


def test_unreachable_proposal_is_skipped_and_next_feasible_taken(planner):
    R = RotationMatrix.MakeYRotation(-np.pi / 2)  # z_G along -x
    assert np.allclose(R.matrix()[:, 2], [-1.0, 0.0, 0.0])
    unreachable = _proposal([3.0, 0.0, 0.5], R)  # 2 m behind the robot
    reachable = _proposal([0.3, 0.1, 0.55], R)
    plan = _run_perception(planner, [unreachable, reachable], scores=np.ones(100))
    assert plan.phase == Phase.PREGRASP
    assert plan.proposal_index == 1
    assert plan.skipped == [(0, "unreachable")]
    # The planned grasp configuration really puts the TCP on the proposal.
    X_WG = planner[0]._fk(plan.q_grasp)
    assert np.linalg.norm(X_WG.translation() - reachable.X_WG.translation()) < 0.002


def test_empty_proposal_list_ends_in_no_feasible_grasp(planner):
    plan = _run_perception(planner, [], scores=np.ones(100))
    assert plan.phase == Phase.DONE
    assert plan.reason == "no_feasible_grasp"


def test_empty_cloud_ends_in_no_points(planner):
    plan = _run_perception(planner, [], scores=np.zeros(0))
    assert plan.phase == Phase.DONE
    assert plan.reason == "no_points"


def test_min_jerk_profile():
    assert min_jerk(0.0) == (0.0, 0.0)
    assert min_jerk(1.0)[0] == pytest.approx(1.0)
    assert min_jerk(0.5)[0] == pytest.approx(0.5)
    assert min_jerk(2.0)[0] == pytest.approx(1.0)
