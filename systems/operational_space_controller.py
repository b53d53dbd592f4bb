"""Operational-space compliant controller for the Panda: task-space impedance at the gripper TCP.

Drake has no built-in OSC / Cartesian impedance controller; this one is built from the
controller plant's `CalcMassMatrix`, `CalcJacobianSpatialVelocity`, `CalcBiasTerm` and
`CalcGravityGeneralizedForces`, on its own arm-only plant (the gripper lumped as one body), so
the object never enters the controller's model.

Control law (G = TCP frame, D = desired TCP frame; vectors [rotation; translation]):
    e_G  = [log(R_GD); p_GD_G]                 pose error in G
    F_G  = K ⊙ e_G + B ⊙ (V_des_G − V_G) + F_ff_G   wrench in G, per-axis stiffness K and damping B
    F_W  = blockdiag(R_WG, R_WG) F_G
    τ    = Jᵀ F_W + C(q, v) v − τ_g(q) + (I − Jᵀ J̄ᵀ) τ_posture + τ_limits
(or τ_posture unprojected when the command tracks its posture: a planned joint trajectory)
with J̄ = M⁻¹ Jᵀ Λ the dynamically consistent inverse, Λ = (J M⁻¹ Jᵀ + λ I)⁻¹ (λ keeps it
finite near singularities), τ_posture a joint PD toward a posture, τ_limits a spring that
pushes away from joint limits inside a margin; τ is clipped to the Panda's torque limits.
When B is not given it is chosen critically damped from Λ expressed in G: B_i = 2 ζ sqrt(K_i Λ_ii),
with a floor so that axes with K_i = 0 still have some damping.
Stiffness 0 along an axis makes the TCP free along it (compliant), which is how the actuation
phase pulls along a direction fixed in the gripper frame and lets the part's joint decide the path.
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import BasicVector, LeafSystem

from aograsp_drake.robot_models import PANDA_TORQUE_LIMITS
from aograsp_drake.settings_checks import range_problems


@dc.dataclass
class TaskSpaceCommand:
    """What the OSC should do. Axis order: [rx, ry, rz, x, y, z] in the TCP frame G."""

    X_WD: RigidTransform = dc.field(default_factory=RigidTransform)
    V_WD: np.ndarray = dc.field(default_factory=lambda: np.zeros(6))  # Desired spatial velocity in W.
    stiffness_G: np.ndarray = dc.field(
        default_factory=lambda: np.array([60.0, 60.0, 60.0, 1000.0, 1000.0, 1000.0])
    )
    damping_G: np.ndarray | None = None  # None: critically damped from the task-space inertia.
    wrench_G: np.ndarray = dc.field(default_factory=lambda: np.zeros(6))  # Feed-forward wrench in G.
    posture: np.ndarray | None = None  # Null-space joint target; None: the controller's default.
    # The posture is the planned joint trajectory itself (consistent with X_WD): track it in
    # full joint space, not only in the task's null space, so the arm stays on the planned
    # branch instead of drifting toward the stretched-elbow singularity, along which task-space
    # stiffness barely acts. `posture_velocity` is its rate (None: 0).
    track_posture: bool = False
    posture_velocity: np.ndarray | None = None


@dc.dataclass
class OscParams:
    """The controller's gains and rate (the scenario's `controller:`)."""

    damping_ratio: float = 1.0
    # Damping floors (N m s/rad, N s/m) for axes whose stiffness is zero or tiny.
    min_damping_G: list[float] = dc.field(default_factory=lambda: [1.0, 1.0, 1.0, 15.0, 15.0, 15.0])
    posture_kp: float = 20.0
    posture_kd: float = 4.0
    singularity_damping: float = 1e-4
    joint_limit_margin: float = 0.1  # rad
    joint_limit_stiffness: float = 50.0  # N m / rad inside the margin
    # > 0: torques are computed at this period (s) and held in between (a zero-order hold, as a
    # real torque loop does; 500 Hz halves the Python cost of 1 kHz without changing the tests'
    # results); 0 computes them at every evaluation.
    control_period: float = 0.002

    def problems(self) -> list[str]:
        """The settings the controller cannot run with, each naming its field."""
        problems = range_problems(
            self,
            non_negative=(
                "damping_ratio",
                "posture_kp",
                "posture_kd",
                "singularity_damping",
                "joint_limit_margin",
                "joint_limit_stiffness",
                "control_period",
            ),
        )
        if len(self.min_damping_G) != 6 or not all(d >= 0 for d in self.min_damping_G):
            problems.append(
                f"min_damping_G: must be 6 values >= 0 (3 rotational, 3 translational), got {self.min_damping_G}"
            )
        return problems


def pose_error_G(X_WG: RigidTransform, X_WD: RigidTransform) -> np.ndarray:
    """[log(R_GD); p_GD_G]: the twist (in G) that takes G onto D."""
    X_GD = X_WG.inverse() @ X_WD
    angle_axis = X_GD.rotation().ToAngleAxis()
    return np.concatenate([angle_axis.axis() * angle_axis.angle(), X_GD.translation()])


class OperationalSpaceController(LeafSystem):
    """Inputs `panda.state` (14: q, v) and `command` (TaskSpaceCommand); outputs `torque` (7,
    N m, held between updates when `params.control_period` > 0) and `X_WG` (RigidTransform: the
    TCP pose the controller sees, for planners and tests)."""

    def __init__(
        self,
        controller_plant: MultibodyPlant,
        default_posture: np.ndarray,
        tcp_frame_name: str = "tcp",
        params: OscParams = OscParams(),
        torque_limits: np.ndarray = np.asarray(PANDA_TORQUE_LIMITS),
    ):
        LeafSystem.__init__(self)
        self._plant = controller_plant
        self._plant_context = controller_plant.CreateDefaultContext()
        self._tcp = controller_plant.GetFrameByName(tcp_frame_name)
        self._world = controller_plant.world_frame()
        self._params = params
        self._default_posture = np.asarray(default_posture, float)
        self._torque_limits = np.asarray(torque_limits, float)
        self._q_lower = controller_plant.GetPositionLowerLimits()
        self._q_upper = controller_plant.GetPositionUpperLimits()
        nq = controller_plant.num_positions()
        self._state = self.DeclareVectorInputPort("panda.state", 2 * nq)
        self._command = self.DeclareAbstractInputPort("command", AbstractValue.Make(TaskSpaceCommand()))
        if params.control_period > 0:
            self._torque_state = self.DeclareDiscreteState(nq)
            self.DeclarePeriodicDiscreteUpdateEvent(params.control_period, 0.0, self._update_torque)
            self.DeclareStateOutputPort("torque", self._torque_state)
        else:
            self.DeclareVectorOutputPort("torque", nq, self._calc_torque)
        # The TCP pose the controller sees (for planners and tests); cheap to expose.
        self.DeclareAbstractOutputPort("X_WG", lambda: AbstractValue.Make(RigidTransform()), self._calc_X_WG)

    def params(self) -> OscParams:
        return self._params

    def _set_state(self, context) -> tuple[np.ndarray, np.ndarray]:
        x = self._state.Eval(context)
        nq = self._plant.num_positions()
        q, v = x[:nq], x[nq:]
        self._plant.SetPositions(self._plant_context, q)
        self._plant.SetVelocities(self._plant_context, v)
        return q, v

    def _calc_X_WG(self, context, output) -> None:
        self._set_state(context)
        output.set_value(self._plant.CalcRelativeTransform(self._plant_context, self._world, self._tcp))

    def _calc_torque(self, context, output: BasicVector) -> None:
        q, v = self._set_state(context)
        output.SetFromVector(self.compute_torque(q, v, self._command.Eval(context)))

    def _update_torque(self, context, discrete_state) -> None:
        q, v = self._set_state(context)
        discrete_state.set_value(self._torque_state, self.compute_torque(q, v, self._command.Eval(context)))

    def compute_torque(self, q: np.ndarray, v: np.ndarray, command: TaskSpaceCommand) -> np.ndarray:
        """The control law of the module docstring; the plant context must hold (q, v)."""
        plant, ctx, g = self._plant, self._plant_context, self._params
        M = plant.CalcMassMatrix(ctx)
        J_W = plant.CalcJacobianSpatialVelocity(
            ctx, JacobianWrtVariable.kV, self._tcp, np.zeros(3), self._world, self._world
        )
        X_WG = plant.CalcRelativeTransform(ctx, self._world, self._tcp)
        R_WG = X_WG.rotation().matrix()
        R6 = np.zeros((6, 6))
        R6[:3, :3] = R_WG
        R6[3:, 3:] = R_WG

        M_inv = np.linalg.inv(M)
        Lambda_W = np.linalg.inv(J_W @ M_inv @ J_W.T + g.singularity_damping * np.eye(6))
        Lambda_G = R6.T @ Lambda_W @ R6

        stiffness = np.asarray(command.stiffness_G, float)
        if command.damping_G is None:
            damping = (
                2.0
                * g.damping_ratio
                * np.sqrt(np.maximum(stiffness, 0.0) * np.maximum(np.diag(Lambda_G), 0.0))
            )
            damping = np.maximum(damping, g.min_damping_G)
        else:
            damping = np.asarray(command.damping_G, float)

        V_WG = J_W @ v
        V_G = R6.T @ V_WG
        V_des_G = R6.T @ np.asarray(command.V_WD, float)
        F_G = (
            stiffness * pose_error_G(X_WG, command.X_WD)
            + damping * (V_des_G - V_G)
            + np.asarray(command.wrench_G, float)
        )
        tau_task = J_W.T @ (R6 @ F_G)

        tau_bias = plant.CalcBiasTerm(ctx) - plant.CalcGravityGeneralizedForces(ctx)
        posture = self._default_posture if command.posture is None else np.asarray(command.posture, float)
        if command.track_posture:
            v_posture = np.zeros_like(v) if command.posture_velocity is None else command.posture_velocity
            tau_posture = M @ (g.posture_kp * (posture - q) + g.posture_kd * (v_posture - v))
        else:
            tau_posture = M @ (g.posture_kp * (posture - q) - g.posture_kd * v)
            J_bar = M_inv @ J_W.T @ Lambda_W
            tau_posture = (np.eye(len(q)) - J_W.T @ J_bar.T) @ tau_posture
        tau = tau_task + tau_bias + tau_posture + self._joint_limit_torque(q)
        return np.clip(tau, -self._torque_limits, self._torque_limits)

    def _joint_limit_torque(self, q: np.ndarray) -> np.ndarray:
        margin = self._params.joint_limit_margin
        below = np.maximum(self._q_lower + margin - q, 0.0)
        above = np.maximum(q - (self._q_upper - margin), 0.0)
        return self._params.joint_limit_stiffness * (below - above)
