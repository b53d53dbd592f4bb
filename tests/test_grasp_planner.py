"""The planner alone with fixed inputs: infeasible proposals are skipped, empty inputs end cleanly."""

import dataclasses

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.analysis import Simulator

from aograsp_drake.plant_assembly import MakeArmControllerPlant
from aograsp_drake.robot_models import PANDA_HOME_POSITIONS
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_planner import GraspPlanner, Phase, PlannerParams, PlanState, min_jerk
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal

# The planner alone knows no scene: these tests give it no perceived obstacles to plan around.
ALONE = PlannerParams(cloud_obstacles=False)


@pytest.fixture(scope="module")
def planner():
    scenario = Scenario()
    return GraspPlanner(
        MakeArmControllerPlant(scenario.robot.base_pose), np.asarray(scenario.robot.initial_positions), ALONE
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


def _fixed_inputs(planner: GraspPlanner, proposals, scores, q: np.ndarray, external_torque=None):
    """A context of the planner alone: these proposals and scores, the arm still at q (and
    pushed with `external_torque`), the gripper open."""
    context = planner.CreateDefaultContext()
    planner.GetInputPort("grasp_proposals").FixValue(context, AbstractValue.Make(proposals))
    planner.GetInputPort("scores").FixValue(context, AbstractValue.Make(np.asarray(scores, float)))
    planner.GetInputPort("panda.state").FixValue(context, np.concatenate([q, np.zeros(7)]))
    planner.GetInputPort("gripper.state").FixValue(context, np.zeros(4))
    if external_torque is not None:
        planner.GetInputPort("panda.external_torque").FixValue(context, external_torque)
    return context


def _run_perception(planner_and_scenario, proposals, scores):
    planner, scenario = planner_and_scenario
    context = _fixed_inputs(planner, proposals, scores, np.asarray(scenario.robot.initial_positions))
    Simulator(planner, context).AdvanceTo(0.1)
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


class _SegmentChecker:
    """A known scene in which every move from home to a pre-grasp turned left (base joint > 0)
    collides, and nothing else does."""

    def __init__(self, home):
        self.home = np.asarray(home, float)

    def in_collision(self, q) -> bool:
        return False

    def path_in_collision(self, q_from, q_to) -> bool:
        return bool(np.allclose(q_from, self.home) and q_to[0] > 0.0)


def test_a_proposal_whose_move_to_the_pregrasp_collides_is_skipped():
    scenario = Scenario()
    home = np.asarray(scenario.robot.initial_positions)
    planner = GraspPlanner(
        MakeArmControllerPlant(scenario.robot.base_pose), home, ALONE, collision_checker=_SegmentChecker(home)
    )
    R = RotationMatrix.MakeYRotation(-np.pi / 2)
    left = _proposal([0.3, 0.25, 0.55], R)  # the base turns toward +y to reach it
    right = _proposal([0.3, -0.25, 0.55], R)
    plan = _run_perception((planner, scenario), [left, right], scores=np.ones(100))
    assert plan.proposal_index == 1
    assert plan.skipped == [(0, "collision")]
    assert plan.q_pregrasp[0] < 0.0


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


@pytest.mark.parametrize("follow_time_constant", [0.0, 0.1])
def test_the_pull_turns_toward_where_the_hand_actually_moves(follow_time_constant):
    scenario = Scenario()
    q0 = np.asarray(scenario.robot.initial_positions)
    plant = MakeArmControllerPlant(scenario.robot.base_pose)
    planner = GraspPlanner(
        plant, q0, PlannerParams(follow_time_constant=follow_time_constant, cloud_obstacles=False)
    )
    context = planner.CreateDefaultContext()
    # The hand moves (measured joint velocities only) along some direction other than the planned pull.
    qdot = np.array([0.3, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0])
    plant_context = plant.CreateDefaultContext()
    plant.SetPositions(plant_context, q0)
    tcp = plant.GetFrameByName("tcp")
    X_WG = tcp.CalcPoseInWorld(plant_context)
    J_WG = plant.CalcJacobianTranslationalVelocity(
        plant_context, JacobianWrtVariable.kQDot, tcp, np.zeros(3), plant.world_frame(), plant.world_frame()
    )
    v_W = J_WG @ qdot
    planned_G = np.array([0.0, 0.0, -1.0])
    assert np.degrees(np.arccos(np.dot(X_WG.rotation() @ planned_G, v_W) / np.linalg.norm(v_W))) > 45
    pulling = PlanState(
        phase=Phase.ACTUATE,
        X_WG=X_WG,
        direction_G=planned_G,
        pull_direction_G=planned_G,
        q_grasp=q0,
        actuation_start=0.0,
        p_WG_actuation_start=X_WG.translation(),
    )
    context.SetAbstractState(0, pulling)
    planner.GetInputPort("panda.state").FixValue(context, np.concatenate([q0, qdot]))
    planner.GetInputPort("gripper.state").FixValue(context, np.array([0.02, 0.02, 0.0, 0.0]))
    Simulator(planner, context).AdvanceTo(1.0)  # ten time constants
    V_WD = planner.GetOutputPort("command").Eval(context).V_WD[3:]
    assert planner.GetOutputPort("phase").Eval(context)[0] == Phase.ACTUATE
    angle = np.degrees(np.arccos(np.dot(V_WD, v_W) / (np.linalg.norm(V_WD) * np.linalg.norm(v_W))))
    if follow_time_constant > 0:
        assert angle < 1.0  # pulls where the part gives way
    else:
        assert np.allclose(V_WD / np.linalg.norm(V_WD), X_WG.rotation() @ planned_G)  # the plan throughout

    # A hand that does not move leaves the pull direction alone.
    context.SetTime(0.0)
    context.SetAbstractState(0, pulling)
    planner.GetInputPort("panda.state").FixValue(context, np.concatenate([q0, np.zeros(7)]))
    Simulator(planner, context).AdvanceTo(0.5)
    V_WD = planner.GetOutputPort("command").Eval(context).V_WD[3:]
    assert np.allclose(V_WD / np.linalg.norm(V_WD), X_WG.rotation() @ planned_G)


@pytest.mark.parametrize("contact_side", [+1.0, -1.0])
def test_an_approach_stopped_short_by_a_finger_recentres_away_from_it(planner, contact_side):
    """The arm stands 2 cm short of the grasp, pushed back 20 N at 5 cm along ±y_G (a finger on
    the part), as its external joint torques tell: with recentre_step the planner backs off and
    moves the grasp 1 cm along y_G away from that finger; without it, it closes there."""
    arm, scenario = planner
    X_WReady = arm._fk(np.asarray(PANDA_HOME_POSITIONS))  # in front of the robot, pointing down
    proposal = _proposal(X_WReady.translation(), X_WReady.rotation())
    X_WShort = proposal.X_WG @ RigidTransform([0.0, 0.0, -0.02])
    q_grasp = arm.plan_grasp(proposal, np.asarray(scenario.robot.initial_positions))[3]
    q_short = arm.solve_ik(X_WShort, q_grasp)
    plant, plant_context = arm._plant, arm._plant.CreateDefaultContext()
    plant.SetPositions(plant_context, q_short)
    J = plant.CalcJacobianSpatialVelocity(
        plant_context, JacobianWrtVariable.kV, arm._tcp, np.zeros(3), arm._world, arm._world
    )
    R_WG = arm._fk(q_short).rotation()
    f_G = np.array([0.0, 0.0, -20.0])
    m_G = np.cross([0.0, contact_side * 0.05, 0.0], f_G)
    tau_external = J.T @ np.concatenate([R_WG @ m_G, R_WG @ f_G])
    for step, expected_phase in ((0.01, Phase.RECENTRE), (0.0, Phase.CLOSE)):
        recentring = GraspPlanner(
            plant,
            np.asarray(scenario.robot.initial_positions),
            PlannerParams(recentre_step=step, cloud_obstacles=False),
        )
        context = _fixed_inputs(recentring, [proposal], np.ones(10), q_short, tau_external)
        simulator = Simulator(recentring, context)
        simulator.AdvanceTo(0.1)
        plan = recentring.GetOutputPort("plan").Eval(context)
        approach_end = plan.phase_start + plan.move_time + recentring.params().approach_time
        simulator.AdvanceTo(approach_end + 0.05)
        plan = recentring.GetOutputPort("plan").Eval(context)
        assert plan.phase == expected_phase
        shift_G = (proposal.X_WG.inverse() @ plan.X_WG).translation()
        if step > 0:
            assert plan.recentres == 1
            assert np.allclose(shift_G, [0.0, -contact_side * step, 0.0], atol=1e-9)
        else:
            assert np.allclose(shift_G, 0.0) and plan.recentres == 0


@pytest.mark.parametrize("press_force", [0.0, 15.0])
def test_the_hand_presses_along_the_approach_only_while_the_pads_close(planner, press_force):
    """CLOSE commands close_press_force along +z_G (a pad meeting a round handle ahead of its
    centre would push the compliant hand back off it), except after a guarded stop (it would push
    what the guard stopped at); the pull that follows presses nothing."""
    arm, scenario = planner
    q = np.asarray(PANDA_HOME_POSITIONS)
    pressing = GraspPlanner(
        arm._plant,
        np.asarray(scenario.robot.initial_positions),
        PlannerParams(close_press_force=press_force, cloud_obstacles=False),
    )
    context = _fixed_inputs(pressing, [], [], q)
    X_WG = arm._fk(q)
    cases = ((Phase.CLOSE, None, press_force), (Phase.CLOSE, X_WG, 0.0), (Phase.ACTUATE, None, 0.0))
    for phase, X_WGuardedStop, expected_z in cases:
        state = PlanState(
            phase=phase,
            X_WG=X_WG,
            X_WGuardedStop=X_WGuardedStop,
            q_grasp=q,
            direction_G=np.array([0.0, 0.0, -1.0]),
            pull_direction_G=np.array([0.0, 0.0, -1.0]),
            p_WG_actuation_start=X_WG.translation(),
        )
        context.SetAbstractState(0, state)
        wrench_G = pressing.GetOutputPort("command").Eval(context).wrench_G
        assert np.allclose(wrench_G, [0.0, 0.0, 0.0, 0.0, 0.0, expected_z])


def test_an_unreachable_grasp_falls_back_on_a_reachable_one_at_the_same_point(planner):
    """A point whose best grasp comes from behind the arm's reach (approach along +x, toward
    the robot) but which also carries a grasp from the front: the planner takes the point."""
    p_WG = np.array([0.3, 0.1, 0.55])
    from_behind = RotationMatrix.MakeYRotation(np.pi / 2)  # z_G along +x
    from_front = RotationMatrix.MakeYRotation(-np.pi / 2)  # z_G along -x
    proposal = _proposal(p_WG, from_behind)
    plan = _run_perception(planner, [proposal], scores=np.ones(100))
    assert plan.phase == Phase.DONE and plan.skipped == [(0, "unreachable")]
    with_fallback = dataclasses.replace(
        proposal, alternatives=((RigidTransform(from_front, p_WG), np.array([0.0, 0.0, -1.0])),)
    )
    plan = _run_perception(planner, [with_fallback], scores=np.ones(100))
    assert plan.phase == Phase.PREGRASP and plan.proposal_index == 0 and plan.skipped == []
    z_W = plan.X_WG.rotation().matrix()[:, 2]
    assert z_W @ np.array([-1.0, 0.0, 0.0]) > 0.999
    X_WG = planner[0]._fk(plan.q_grasp)
    assert np.linalg.norm(X_WG.translation() - p_WG) < 0.002
