"""The OSC on the arm alone: task-space steps converge, zero-stiffness axes are compliant."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.plant_assembly import GRIPPER, PANDA, MakeArmControllerPlant
from aograsp_drake.robot_models import PANDA_HOME_POSITIONS, PANDA_TORQUE_LIMITS, PANDA_TUCKED_POSITIONS
from aograsp_drake.scenario import Scenario
from aograsp_drake.station import MakeStation
from aograsp_drake.systems.grasp_planner import min_jerk
from aograsp_drake.systems.operational_space_controller import OperationalSpaceController, TaskSpaceCommand


@pytest.fixture(scope="module")
def arm():
    scenario = Scenario()
    scenario.object.name = ""
    scenario.cameras = {}
    # The ready posture (not the folded start posture), which is also the null-space target.
    scenario.robot.initial_positions = list(PANDA_HOME_POSITIONS)
    builder = DiagramBuilder()
    station = builder.AddSystem(MakeStation(scenario))
    osc = builder.AddSystem(
        OperationalSpaceController(
            MakeArmControllerPlant(scenario.robot.base_pose), np.asarray(scenario.robot.initial_positions)
        )
    )
    builder.Connect(station.GetOutputPort(f"{PANDA}.state"), osc.GetInputPort("panda.state"))
    builder.Connect(osc.GetOutputPort("torque"), station.GetInputPort(f"{PANDA}.torque"))
    builder.ExportInput(osc.GetInputPort("command"), "command")
    builder.ExportInput(station.GetInputPort(f"{GRIPPER}.command"), "gripper.command")
    builder.ExportInput(station.GetInputPort("applied_spatial_force"), "applied_spatial_force")
    builder.ExportOutput(osc.GetOutputPort("torque"), "torque")
    return builder.Build(), osc, station


def _start(arm):
    diagram, osc, station = arm
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    diagram.GetInputPort("gripper.command").FixValue(context, [0.085])
    X_WG0 = RigidTransform(osc.GetOutputPort("X_WG").Eval(osc.GetMyContextFromRoot(context)))
    return simulator, context, X_WG0


def _X_WG(arm, context) -> RigidTransform:
    _, osc, _ = arm
    return RigidTransform(osc.GetOutputPort("X_WG").Eval(osc.GetMyContextFromRoot(context)))


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_ten_centimetre_step_converges_without_overshoot(arm, axis):
    diagram = arm[0]
    simulator, context, X_WG0 = _start(arm)
    step = np.zeros(3)
    step[axis] = 0.10
    X_WD = RigidTransform(X_WG0.rotation(), X_WG0.translation() + step)
    diagram.GetInputPort("command").FixValue(context, AbstractValue.Make(TaskSpaceCommand(X_WD=X_WD)))
    progress, max_torque_ratio = [], 0.0
    for t in np.arange(0.01, 1.5 + 1e-9, 0.01):
        simulator.AdvanceTo(t)
        progress.append((_X_WG(arm, context).translation() - X_WG0.translation())[axis])
        torque = diagram.GetOutputPort("torque").Eval(context)
        max_torque_ratio = max(max_torque_ratio, float(np.max(np.abs(torque) / PANDA_TORQUE_LIMITS)))
    X_WG = _X_WG(arm, context)
    assert np.linalg.norm(X_WG.translation() - X_WD.translation()) < 0.005
    assert np.rad2deg((X_WG.rotation().inverse() @ X_WD.rotation()).ToAngleAxis().angle()) < 2.0
    assert max(progress) < 0.10 * 1.2
    assert max_torque_ratio <= 1.0 + 1e-9


def test_zero_stiffness_axis_is_free_and_the_others_hold(arm):
    diagram, osc, station = arm
    simulator, context, X_WG0 = _start(arm)
    stiffness = np.array([60.0, 60.0, 60.0, 1000.0, 0.0, 1000.0])  # free along y_G
    diagram.GetInputPort("command").FixValue(
        context, AbstractValue.Make(TaskSpaceCommand(X_WD=X_WG0, stiffness_G=stiffness))
    )
    plant = station.GetSubsystemByName("plant")
    gripper_base = plant.GetBodyByName("robotiq_base")
    # 10 N along y_G, applied at the TCP (0.155 m from the gripper base along its z).
    push = ExternallyAppliedSpatialForce()
    push.body_index = gripper_base.index()
    push.p_BoBq_B = np.array([0.0, 0.0, 0.155])
    push.F_Bq_W = SpatialForce(np.zeros(3), X_WG0.rotation() @ np.array([0.0, 10.0, 0.0]))
    diagram.GetInputPort("applied_spatial_force").FixValue(context, [push])
    simulator.AdvanceTo(0.5)
    displacement_G = X_WG0.rotation().inverse() @ (_X_WG(arm, context).translation() - X_WG0.translation())
    assert displacement_G[1] > 0.05  # moved freely along the compliant axis
    assert abs(displacement_G[0]) < 0.005 and abs(displacement_G[2]) < 0.005


def _follow_joint_path(arm, track_posture: bool) -> np.ndarray:
    """From the folded start posture through a pre-grasp posture to a grasp posture reached with
    the elbow bent (an episode's PREGRASP and APPROACH, in joint space), each command the path's
    TCP pose, velocity and posture; returns the final joint error."""
    diagram, osc, station = arm
    simulator, context, _ = _start(arm)
    plant = station.GetSubsystemByName("plant")
    panda = plant.GetModelInstanceByName(PANDA)
    q_start = np.asarray(PANDA_TUCKED_POSITIONS)
    plant.SetPositions(plant.GetMyContextFromRoot(context), panda, q_start)
    q_pregrasp = np.array([-0.1, 0.207, -0.033, -0.834, 0.052, 1.577, 0.638])
    q_grasp = np.array([-0.08, 0.159, -0.039, -1.222, 0.045, 1.917, 0.637])
    controller_plant = MakeArmControllerPlant(Scenario().robot.base_pose)
    controller_context = controller_plant.CreateDefaultContext()
    tcp, world = controller_plant.GetFrameByName("tcp"), controller_plant.world_frame()
    segments = ((q_start, q_pregrasp, 2.6), (q_pregrasp, q_grasp, 1.2))
    t0 = 0.0
    for q_from, q_to, duration in segments:
        for t in np.arange(0.01, duration + 1e-9, 0.01):
            s, ds = min_jerk(t / duration)
            q, qdot = q_from + s * (q_to - q_from), ds / duration * (q_to - q_from)
            controller_plant.SetPositions(controller_context, q)
            J = controller_plant.CalcJacobianSpatialVelocity(
                controller_context, JacobianWrtVariable.kQDot, tcp, np.zeros(3), world, world
            )
            command = TaskSpaceCommand(
                X_WD=controller_plant.CalcRelativeTransform(controller_context, world, tcp),
                V_WD=J @ qdot,
                posture=q,
                track_posture=track_posture,
                posture_velocity=qdot,
            )
            diagram.GetInputPort("command").FixValue(context, AbstractValue.Make(command))
            simulator.AdvanceTo(t0 + t)
        t0 += duration
    simulator.AdvanceTo(t0 + 0.5)
    return plant.GetPositions(plant.GetMyContextFromRoot(context), panda) - q_grasp


def test_tracked_posture_keeps_the_arm_on_the_planned_joint_path(arm):
    """Task-space stiffness with the posture in its null space alone let this path drift onto
    the stretched-elbow branch (the elbow 1 rad off, at its limit; the hand then stopped 13 mm
    short of grasps in the development suite); tracking the posture in joint space does not."""
    error = _follow_joint_path(arm, track_posture=True)
    assert np.max(np.abs(error)) < 0.01
    drifted = _follow_joint_path(arm, track_posture=False)
    assert np.max(np.abs(drifted)) > 0.3  # the case this guards against
