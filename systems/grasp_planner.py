"""The grasp-pose planner: a state machine from ranked grasp proposals to arm and gripper commands.

Phases (as in the paper's real-robot procedure):
    PERCEIVE  read the proposals once (this is when the camera renders and the scorer runs),
              take the first one whose pre-grasp and grasp poses both have an IK solution
    PREGRASP  joint-space minimum-jerk move to the pre-grasp pose (standoff back along the approach);
              with `cloud_obstacles`, the first proposal whose grasp and pre-grasp postures and
              straight approach are clear of what the camera saw (voxels, `planning_world`) is
              taken, and the move follows a collision-free path (RRT-Connect where the straight
              line is blocked), timed within a fraction of the Panda's joint limits
    APPROACH  straight task-space line along the approach axis to the grasp pose; guarded (with
              `guard_force` > 0): the hand wrench that the arm's external joint torques imply
              (what a Franka's joint torque sensors give) stops the approach on first contact,
              and the gripper closes where it stopped instead of pushing the part away
    RECENTRE  (with `recentre_step` > 0) an approach that ended short while the hand was pushed
              back (a finger on the part): back off, shift the grasp along the closing axis away
              from the contact (located from the hand wrench's moment), approach again
    CLOSE     close the gripper until the fingers stall (or a timeout)
    ACTUATE   for `actuation_duration` s, drive the TCP along the proposal's direction of motion,
              fixed in the gripper frame, compliant in every other direction; with
              `follow_time_constant` > 0 the direction turns toward the hand's measured velocity,
              i.e. where the grasped part gives way (a door's arc, a drawer's rail); with
              `probe_in_plane`, a part that does not give way along it is pulled along the
              directions in the plane of its surface in turn (a sliding door), the planned
              direction keeping a feed-forward force meanwhile (what it held up stays up), until
              the hand moves along one; if none does, the planned direction and the probes
              once more at `stuck_pull_force_scale` times the force; with `stall_window` > 0,
              a pull that gave way and then stalls goes on at that force
    RELEASE   open the gripper
    RETREAT   (a failed attempt with attempts left) back out along the approach, gripper open
    RETURN    joint-space minimum-jerk move home, out of the camera's view, then PERCEIVE again
              with a fresh view: the next attempt takes the best proposal not tried yet
    DONE      hold; the episode ends (the system reports termination)
An attempt fails when the gripper closes on nothing (`missed`), the pads lose the part during the
pull (`slipped`: the fingers close up), or, judged when the pull has had its whole time, no
direction moved the hand and it has not moved `min_pull_progress` since (`not_actuated`); the
planner sees only the arm's and the gripper's own state, never the object's joints. An attempt
with attempts left is pulled exactly as the last one is, so more attempts never cut short a
pull that one attempt would have carried on. `max_attempts` = 1 is the paper's protocol.
Every phase has a timeout. The planner keeps its mode in abstract state and changes it in a
periodic unrestricted update; its outputs are pure functions of state, time and inputs.

Input ports: `grasp_proposals` (list[WorldGraspProposal]), `scores` (np.ndarray, to tell an
empty cloud from an empty proposal list), `panda.state` (14), `gripper.state` (4),
`panda.external_torque` (7, N m: read only by the guarded approach and re-centring), `obstacle_voxels_W` ((M, 3)
voxel centres of the seen scene: read only with `cloud_obstacles`).
Output ports: `command` (TaskSpaceCommand for the OSC), `gripper_command` (pad opening, m),
`phase` (1), `attempt` (1: the attempt under way, from 1), `plan` (PlanState, for scoring and
logs).
"""

import dataclasses as dc
import enum
import logging
import time

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.solvers import Solve
from pydrake.systems.framework import BasicVector, EventStatus, LeafSystem
from pydrake.trajectories import PiecewisePolynomial

from aograsp_drake.gripper_geometry import MAX_OPENING
from aograsp_drake.gripper_model import opening_from_travel
from aograsp_drake.robot_models import PANDA_ACCELERATION_LIMITS, PANDA_HOME_POSITIONS, PANDA_VELOCITY_LIMITS
from aograsp_drake.settings_checks import range_problems
from aograsp_drake.systems.operational_space_controller import TaskSpaceCommand
from aograsp_drake.vocabulary import Outcome, PathFailure, SkipReason

_logger = logging.getLogger(__name__)

# N: a hand pushed back less than this along the approach has not met anything.
_MIN_PUSHBACK_FORCE = 3.0


class Phase(enum.IntEnum):
    PERCEIVE = 0
    PREGRASP = 1
    APPROACH = 2
    CLOSE = 3
    ACTUATE = 4
    RELEASE = 5
    DONE = 6
    RETREAT = 7
    RETURN = 8
    RECENTRE = 9


@dc.dataclass
class PlannerParams:
    """The state machine's timing, geometry and pull (the scenario's `planner:`); s, m, rad/s."""

    update_period: float = 0.01
    perceive_time: float = 0.05  # s after start: let the arm settle before the snapshot.
    pregrasp_standoff: float = 0.12  # m back along the approach axis.
    min_move_time: float = 1.5
    max_joint_speed: float = 0.8  # rad/s, average, sets the pre-grasp move's duration.
    approach_time: float = 1.2
    # Guarded approach: stop once the external force at the hand exceeds this (N); 0: unguarded.
    guard_force: float = 0.0
    # Re-centring: an approach that ends more than recentre_shortfall (m) short of the grasp
    # while the hand is pushed back (a finger landed on the part) backs off recentre_backoff,
    # shifts recentre_step along the closing axis away from the contact (located from the hand
    # wrench's moment), and approaches again, at most max_recentres times; recentre_step 0: off.
    recentre_step: float = 0.0
    max_recentres: int = 2
    recentre_shortfall: float = 0.008
    recentre_backoff: float = 0.02
    recentre_time: float = 0.5
    # N pressed along the approach while the pads close (not after a guarded stop): a pad
    # meeting a round handle ahead of its centre pushes the compliant hand back off it.
    close_press_force: float = 15.0
    close_min_time: float = 0.4
    close_timeout: float = 1.5
    stall_speed: float = 0.002  # m/s of finger travel: closed on something (or nothing).
    # m between the pads after closing: nothing was grasped. A close on nothing reads 1.0 mm;
    # 2 mm, not 3 (until 2026-12-25), so that a 3 mm flap that the pads squeeze to 2.7 mm holds.
    missed_opening: float = 0.002
    actuation_duration: float = 3.0  # s of compliant pulling, as in the paper.
    pull_speed: float = 0.1  # m/s along the direction of motion.
    pull_damping: float = 400.0  # N s/m along it: the pull force is this times the speed deficit.
    compliant_damping: float = 10.0  # N s/m on the other translational axes.
    rotational_damping: float = 0.5  # N m s/rad: the gripper turns with the part.
    # Steer the pull toward where the grasped part gives way: the measured hand velocity (from
    # the arm's joint velocities, no object state), low-passed with this time constant (s), once
    # the hand moves faster than follow_min_speed (m/s). 0: the proposal's direction throughout.
    follow_time_constant: float = 0.3
    follow_min_speed: float = 0.02
    # A part that has not given way along the planned direction after pull_probe_time: pull
    # along the directions in the plane of its surface instead (perpendicular to the planned
    # one, nearest ±y_G first: a sliding door), probe_time each, until one moves the hand
    # min_pull_progress; the time spent on directions that did not give is added to the pull.
    probe_in_plane: bool = True
    probe_time: float = 0.5
    # While a probe pulls across, the planned direction keeps this much force (N, feed-forward;
    # 40 = the planned pull's at a standstill, pull_damping x pull_speed): a lift-up door that
    # the planned pull held up does not fall shut under the probes. 0: the probe alone.
    probe_hold_force: float = 40.0
    # A direction settles only when the hand moved min_pull_progress within this cosine of it
    # (then the pull goes where the hand went): a part giving way across it (a door falling shut
    # under its weight) is not opening along it.
    probe_min_alignment: float = 0.5
    # A pull that no direction moved (every probe failed) is tried once more, planned direction
    # and probes, with this many times the force before the attempt ends `not_actuated`: a stiff
    # hinge meets more force only after the usual force has failed along every direction, so a
    # part that gives at the usual force is pulled exactly as before. 1: no second round.
    stuck_pull_force_scale: float = 1.5
    # A pull that has given way and then stalls (the hand moved less than stall_progress (m) in
    # a stall_window (s) after its direction settled: a lift-up door held by its weight and
    # hinge friction a few degrees on) goes on at stuck_pull_force_scale times the force, once.
    # stall_window 0: no such step (the default: a part at its stop stalls too, and the
    # stronger pull throws the pads off it). stall_progress 3 mm, not 1 cm: a lid still rising
    # 1 cm/s was stepped up and slipped.
    stall_window: float = 0.0
    stall_progress: float = 0.003
    release_time: float = 0.5
    # Attempts per episode; after a failed one the arm backs out, goes home and perceives again.
    max_attempts: int = 1
    retreat_time: float = 1.0
    # A pull that has not moved the hand this far (m) after this long (s) has not opened anything.
    pull_probe_time: float = 1.0
    min_pull_progress: float = 0.02
    # A new attempt's grasp point is at least this far (m) from the points already tried.
    retry_min_distance: float = 0.03
    # After an attempt whose part did not give (no direction moved the hand: the pull got stuck,
    # whether the attempt then ended `not_actuated` or `slipped`), the later attempts pull with
    # this many times the force (pull_damping and probe_hold_force; not compounded): a stiff
    # hinge is met with more force on the retry, never on the first try (where more force
    # throws the hand off doors that stall and then give). 1: the same force.
    retry_pull_force_scale: float = 2.0
    # Plan around the perceived scene (the depth image's voxels) instead of the floor and support
    # alone. The path search of one candidate stops on its work, `search_budget` checked
    # postures (an edge counts the postures it samples), so that a rerun plans the same path on
    # any machine under any load; `planning_timeout` (s of wall clock) only caps it as a safety
    # net. Until 2026-12-25 the search stopped at 1 s of wall clock, so runs differed.
    cloud_obstacles: bool = True
    voxel_size: float = 0.015
    occupied_depth: float = 0.05
    search_budget: int = 6000
    planning_timeout: float = 5.0
    # A start posture that the perceived scene occupies (an open door's voxels at the hand) is
    # left to the nearest free posture within this many rad per joint before the path search;
    # 0: such a start has no path.
    start_escape_radius: float = 0.2
    path_speed_fraction: float = 0.3  # the planned path's speed, a fraction of the Panda's limits
    ik_position_tolerance: float = 0.001  # m per axis
    ik_orientation_tolerance_deg: float = 2.0
    # On joint-space moves and the approach, the controller tracks the planned postures in full
    # joint space (TaskSpaceCommand.track_posture), not only in the task's null space: without
    # it the arm could drift onto the stretched-elbow branch and stop 1-2 cm off the grasp.
    track_posture: bool = True

    def problems(self) -> list[str]:
        """The settings the planner cannot run with, each naming its field."""
        return range_problems(
            self,
            positive=(
                "update_period",
                "min_move_time",
                "max_joint_speed",
                "approach_time",
                "recentre_time",
                "close_timeout",
                "stall_speed",
                "actuation_duration",
                "pull_speed",
                "pull_damping",
                "probe_time",
                "retreat_time",
                "pull_probe_time",
                "retry_pull_force_scale",
                "voxel_size",
                "search_budget",
                "planning_timeout",
                "path_speed_fraction",
                "ik_position_tolerance",
                "ik_orientation_tolerance_deg",
            ),
            non_negative=(
                "perceive_time",
                "pregrasp_standoff",
                "guard_force",
                "recentre_step",
                "max_recentres",
                "recentre_shortfall",
                "recentre_backoff",
                "close_press_force",
                "close_min_time",
                "missed_opening",
                "compliant_damping",
                "rotational_damping",
                "follow_time_constant",
                "follow_min_speed",
                "probe_hold_force",
                "release_time",
                "min_pull_progress",
                "retry_min_distance",
                "occupied_depth",
                "start_escape_radius",
                "stall_window",
                "stall_progress",
            ),
            # stuck_pull_force_scale 1: no second round.
            at_least={"max_attempts": 1, "stuck_pull_force_scale": 1.0},
            # path_speed_fraction: of the Panda's own velocity and acceleration limits.
            within={"probe_min_alignment": (-1.0, 1.0), "path_speed_fraction": (0.0, 1.0)},
        )


@dc.dataclass
class PlanState:
    phase: Phase = Phase.PERCEIVE
    phase_start: float = 0.0
    proposal_index: int = -1
    X_WG: RigidTransform | None = None
    X_WPregrasp: RigidTransform | None = None
    direction_G: np.ndarray | None = None
    q_start: np.ndarray | None = None
    q_pregrasp: np.ndarray | None = None
    q_grasp: np.ndarray | None = None
    move_time: float = 0.0
    skipped: list = dc.field(default_factory=list)  # (index, SkipReason) of proposals not taken
    reason: str = ""  # why the plan ended early: an Outcome (no_points, no_feasible_grasp, missed)
    actuation_start: float = -1.0
    actuation_end: float = -1.0
    close_opening: float = MAX_OPENING  # m between the pads when the attempt's close ended
    attempt: int = 1
    # The attempts that have ended: (proposal index, Outcome), and the grasp points tried (W).
    attempts: list = dc.field(default_factory=list)
    tried_points_W: list = dc.field(default_factory=list)
    retrying: bool = False  # the attempt failed and another follows
    pull_force_scale: float = 1.0  # retry_pull_force_scale once an attempt was not_actuated
    # At stuck_pull_force_scale: this pull's second round, or (stall_window > 0) its stall step.
    escalated: bool = False
    X_WGuardedStop: RigidTransform | None = None  # where a guarded approach stopped
    guarded_stops: int = 0
    recentres: int = 0  # re-centrings, all attempts
    attempt_recentres: int = 0
    X_WRecentreStart: RigidTransform | None = None
    p_WG_actuation_start: np.ndarray | None = None
    # Per attempt whose pull ended: (attempt, the hand's net travel over the pull (m), its
    # component along the planned direction of motion (m)), from the arm's own kinematics.
    pull_travels: list = dc.field(default_factory=list)
    # Per attempt whose close ended: (attempt, the hand force f_G (N) that the arm's external
    # joint torques imply then), what a Franka senses; a diagnostic that nothing decides on.
    close_forces_G: list = dc.field(default_factory=list)
    # The pull's direction in G: the proposal's at the start, then (follow_time_constant > 0)
    # where the hand actually moves.
    pull_direction_G: np.ndarray | None = None
    # probe_in_plane: the probes tried (0: the planned direction), when and where the current one
    # started (probe_start < 0: settled, a direction gives or none did), and the time they took.
    probes: int = 0
    probe_start: float = -1.0
    p_WG_probe_start: np.ndarray | None = None
    probe_time_spent: float = 0.0
    pull_stuck: bool = False  # every probe failed to move the hand
    p_WG_stuck: np.ndarray | None = None  # where the hand was when the pull got stuck
    # stall_window > 0: when and where the current stall window of the settled pull started.
    stall_start: float = -1.0
    p_WG_stall_start: np.ndarray | None = None
    X_WRetreatStart: RigidTransform | None = None
    q_return_start: np.ndarray | None = None
    pregrasp_path: PiecewisePolynomial | None = None  # with cloud_obstacles: q(t) to the pre-grasp
    planning_time_s: float = 0.0  # wall time in candidate checks and path search, all attempts


def in_plane_directions_G(planned_G: np.ndarray) -> list[np.ndarray]:
    """The probe directions for a pull along `planned_G` (G) that does not give: ±u then ±v, unit
    vectors perpendicular to it, u nearest the closing axis y_G (the pads bear on the part along
    it), v = planned × u (they may slide). Never back along the planned direction: an edge grasp
    pulls along ±y_G already, and probing its reverse shuts a part that opened up to its stop."""
    d = np.asarray(planned_G, float) / np.linalg.norm(planned_G)
    for axis in (np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])):
        u = axis - (axis @ d) * d
        if np.linalg.norm(u) > 0.3:  # y_G almost along the pull: x_G's perpendicular part
            break
    u /= np.linalg.norm(u)
    v = np.cross(d, u)
    return [u, -u, v, -v]


def min_jerk(tau: float) -> tuple[float, float]:
    """s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on [0, 1] and ds/dτ."""
    tau = min(max(tau, 0.0), 1.0)
    return 10 * tau**3 - 15 * tau**4 + 6 * tau**5, 30 * tau**2 - 60 * tau**3 + 30 * tau**4


class GraspPlanner(LeafSystem):
    def __init__(
        self,
        controller_plant: MultibodyPlant,
        home_posture: np.ndarray,
        params: PlannerParams = PlannerParams(),
        collision_checker=None,
        ik_nominal_posture: np.ndarray = np.asarray(PANDA_HOME_POSITIONS),
        planning_world=None,
    ):
        """`home_posture` is held while perceiving; IK prefers solutions near `ik_nominal_posture`.
        `collision_checker`, if given, has `in_collision(q)` and `path_in_collision(q0, q1)`
        (e.g. aograsp_drake.collision_check.EnvironmentCollisionChecker)."""
        LeafSystem.__init__(self)
        if params.cloud_obstacles and planning_world is None:
            raise ValueError("cloud_obstacles needs a planning_world (aograsp_drake.planning_world)")
        self._collision_checker = collision_checker
        self._planning_world = planning_world if params.cloud_obstacles else None
        self._plant = controller_plant
        self._context = controller_plant.CreateDefaultContext()
        self._tcp = controller_plant.GetFrameByName("tcp")
        self._world = controller_plant.world_frame()
        self._home = np.asarray(home_posture, float)
        self._ik_nominal = np.asarray(ik_nominal_posture, float)
        self._params = params
        self._proposals = self.DeclareAbstractInputPort("grasp_proposals", AbstractValue.Make([]))
        self._scores = self.DeclareAbstractInputPort("scores", AbstractValue.Make(np.zeros(0)))
        self._arm_state = self.DeclareVectorInputPort("panda.state", 14)
        self._gripper_state = self.DeclareVectorInputPort("gripper.state", 4)
        self._external_torque = self.DeclareVectorInputPort("panda.external_torque", 7)
        self._voxels = self.DeclareAbstractInputPort(
            "obstacle_voxels_W", AbstractValue.Make(np.zeros((0, 3)))
        )
        self._state_index = self.DeclareAbstractState(AbstractValue.Make(PlanState()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(params.update_period, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "command", lambda: AbstractValue.Make(TaskSpaceCommand()), self._calc_command
        )
        # These depend on the plan alone: cached until the next update changes it.
        plan_ticket = {self.abstract_state_ticket(self._state_index)}
        self.DeclareVectorOutputPort(
            "gripper_command", 1, self._calc_gripper_command, prerequisites_of_calc=plan_ticket
        )
        self.DeclareVectorOutputPort("phase", 1, self._calc_phase, prerequisites_of_calc=plan_ticket)
        self.DeclareVectorOutputPort("attempt", 1, self._calc_attempt, prerequisites_of_calc=plan_ticket)
        self.DeclareAbstractOutputPort(
            "plan",
            lambda: AbstractValue.Make(PlanState()),
            self._calc_plan,
            prerequisites_of_calc=plan_ticket,
        )

    def params(self) -> PlannerParams:
        return self._params

    # ---- kinematics on the controller plant ----------------------------------------------

    def _fk(self, q: np.ndarray) -> RigidTransform:
        self._plant.SetPositions(self._context, q)
        return self._plant.CalcRelativeTransform(self._context, self._world, self._tcp)

    def _tcp_velocity(self, q: np.ndarray, qdot: np.ndarray) -> np.ndarray:
        self._plant.SetPositions(self._context, q)
        J = self._plant.CalcJacobianSpatialVelocity(
            self._context, JacobianWrtVariable.kQDot, self._tcp, np.zeros(3), self._world, self._world
        )
        return J @ qdot

    def solve_ik(self, X_WG: RigidTransform, q_seed: np.ndarray) -> np.ndarray | None:
        """Joint positions putting the TCP at X_WG (within tolerance and joint limits), or None."""
        p = self._params
        ik = InverseKinematics(self._plant)
        q = ik.q()
        tol = np.full(3, p.ik_position_tolerance)
        ik.AddPositionConstraint(
            self._tcp, np.zeros(3), self._world, X_WG.translation() - tol, X_WG.translation() + tol
        )
        ik.AddOrientationConstraint(
            self._world,
            X_WG.rotation(),
            self._tcp,
            RotationMatrix(),
            np.deg2rad(p.ik_orientation_tolerance_deg),
        )
        prog = ik.get_mutable_prog()
        prog.AddQuadraticErrorCost(np.eye(len(q)), self._ik_nominal, q)
        prog.SetInitialGuess(q, q_seed)
        result = Solve(prog)
        return result.GetSolution(q) if result.is_success() else None

    def plan_grasp(self, proposal, q_now: np.ndarray) -> tuple | str:
        """IK for the pre-grasp and grasp poses; the grasp flipped 180° about the approach
        (the same parallel-jaw grasp) is tried too, then the point's alternative grasps (other
        approaches, `ProposalParams.max_alternatives`) and their flips. Returns (X_WG,
        direction_G, q_pregrasp, q_grasp, the path to the pre-grasp or None for the straight
        line) or why the last of them is infeasible (a SkipReason)."""
        standoff = RigidTransform([0.0, 0.0, -self._params.pregrasp_standoff])
        flip = RigidTransform(RotationMatrix.MakeZRotation(np.pi))
        reason = SkipReason.UNREACHABLE
        candidates = []
        for X_WGrasp, grasp_direction_G in [
            (proposal.X_WG, proposal.direction_of_motion_G),
            *proposal.alternatives,
        ]:
            candidates.append((X_WGrasp, grasp_direction_G))
            candidates.append((X_WGrasp @ flip, flip.rotation().inverse() @ grasp_direction_G))
        for X_WG, direction_G in candidates:
            q_pregrasp = self.solve_ik(X_WG @ standoff, q_now)
            if q_pregrasp is None:
                continue
            q_grasp = self.solve_ik(X_WG, q_pregrasp)
            if q_grasp is None:
                continue
            world = self._planning_world
            checker = self._collision_checker
            path = None
            if world is not None:
                # Not at module level: motion_planning's world is built from the scenario schema,
                # which nests this module's PlannerParams.
                from aograsp_drake.motion_planning import plan_joint_path

                # The pads may touch the seen part at the grasp and on the way in to it; on the
                # way to the pre-grasp, nothing may. One kept-clear block per candidate: with
                # ~10^4 voxels each filter call costs 0.24 s, two per switch (open dishwashers).
                grasp_free = world.config_free(q_grasp)
                approach_free = grasp_free and world.edge_free(q_pregrasp, q_grasp)
                # The measured posture can sit a hair outside a joint limit (a limit pressed, a push).
                q_from = np.clip(q_now, world.q_lower, world.q_upper)
                with world.fingers_kept_clear():
                    if not (grasp_free and world.config_free(q_pregrasp)):
                        reason = SkipReason.GRASP_COLLISION
                        continue
                    if not approach_free:
                        reason = SkipReason.APPROACH_COLLISION
                        continue
                    path = plan_joint_path(
                        world,
                        q_from,
                        q_pregrasp,
                        timeout_s=self._params.planning_timeout,
                        search_budget=self._params.search_budget,
                        start_escape_radius=self._params.start_escape_radius,
                    )
                if isinstance(path, str):
                    reason = (
                        SkipReason.PLANNING_TIMEOUT
                        if path == PathFailure.PLANNING_TIMEOUT
                        else SkipReason.NO_PATH
                    )
                    continue
            elif checker is not None and (
                checker.path_in_collision(q_now, q_pregrasp) or checker.path_in_collision(q_pregrasp, q_grasp)
            ):
                reason = SkipReason.COLLISION
                continue
            return X_WG, np.asarray(direction_G, float), q_pregrasp, q_grasp, path
        return reason

    # ---- the state machine ---------------------------------------------------------------

    def _update(self, context, state):
        plan: PlanState = dc.replace(context.get_abstract_state(self._state_index).get_value())
        t = context.get_time()
        q = self._arm_state.Eval(context)[:7]
        p = self._params
        elapsed = t - plan.phase_start

        def go(phase: Phase):
            plan.phase = phase
            plan.phase_start = t
            if phase == Phase.RETREAT:
                plan.X_WRetreatStart = self._fk(q)

        def fail_attempt(outcome: Outcome, next_phase: Phase):
            """Ends the attempt; with attempts left the arm backs out (`next_phase` first)."""
            plan.reason = outcome
            plan.attempts.append((plan.proposal_index, outcome))
            plan.retrying = plan.attempt < p.max_attempts
            if outcome == Outcome.NOT_ACTUATED or plan.pull_stuck:
                plan.pull_force_scale = p.retry_pull_force_scale
            go(next_phase if plan.retrying else Phase.DONE)

        if plan.phase == Phase.ACTUATE and p.follow_time_constant > 0:
            plan.pull_direction_G = self._followed_direction_G(context, plan.pull_direction_G)
        if plan.phase == Phase.ACTUATE and plan.probe_start >= 0:
            self._probe_if_stuck(plan, q, t)
        elif plan.phase == Phase.ACTUATE and p.stall_window > 0 and not (plan.pull_stuck or plan.escalated):
            self._escalate_if_stalled(plan, q, t)
        if plan.phase == Phase.PERCEIVE and elapsed >= p.perceive_time:
            self._perceive(context, plan, q)
            if plan.X_WG is None:
                plan.attempts.append((-1, plan.reason))
            go(Phase.PREGRASP if plan.X_WG is not None else Phase.DONE)
        elif plan.phase == Phase.PREGRASP and elapsed >= plan.move_time:
            go(Phase.APPROACH)
        elif (
            plan.phase == Phase.APPROACH
            and p.guard_force > 0
            and self._contact_force(context, q) > p.guard_force
        ):
            if self._recentre(context, plan, q):
                go(Phase.RECENTRE)
            else:
                plan.X_WGuardedStop = self._fk(q)
                plan.guarded_stops += 1
                go(Phase.CLOSE)
        elif plan.phase == Phase.APPROACH and elapsed >= p.approach_time:
            go(Phase.RECENTRE if self._recentre(context, plan, q) else Phase.CLOSE)
        elif plan.phase == Phase.RECENTRE and elapsed >= p.recentre_time:
            go(Phase.APPROACH)
        elif plan.phase == Phase.CLOSE and elapsed >= p.close_min_time:
            gripper = self._gripper_state.Eval(context)
            opening = opening_from_travel(gripper[0], gripper[1])
            stalled = abs(gripper[2]) < p.stall_speed
            if stalled or elapsed >= p.close_timeout:
                plan.close_forces_G.append((plan.attempt, self._hand_force_G(context, q, plan.X_WG)))
                if opening < p.missed_opening:
                    fail_attempt(Outcome.MISSED, Phase.RETREAT)
                else:
                    plan.close_opening = opening
                    plan.actuation_start = t
                    plan.p_WG_actuation_start = self._fk(q).translation()
                    plan.pull_direction_G = np.array(plan.direction_G, dtype=float)
                    plan.probes, plan.probe_time_spent = 0, 0.0
                    plan.pull_stuck = plan.escalated = False
                    plan.stall_start = -1.0
                    plan.probe_start = t if p.probe_in_plane else -1.0
                    plan.p_WG_probe_start = plan.p_WG_actuation_start
                    go(Phase.ACTUATE)
        elif (
            plan.phase == Phase.ACTUATE
            and plan.attempt < p.max_attempts
            and self._pads_closed_up(context, plan)
        ):
            self._end_pull(plan, q, t)
            fail_attempt(Outcome.SLIPPED, Phase.RELEASE)
        elif plan.phase == Phase.ACTUATE and elapsed >= p.actuation_duration + plan.probe_time_spent:
            self._end_pull(plan, q, t)
            if plan.attempt < p.max_attempts and self._gave_nothing(plan, q):
                fail_attempt(Outcome.NOT_ACTUATED, Phase.RELEASE)
            else:
                go(Phase.RELEASE)
        elif plan.phase == Phase.RELEASE and elapsed >= p.release_time:
            if plan.retrying:
                go(Phase.RETREAT)
            else:
                plan.attempts.append((plan.proposal_index, plan.reason))  # "": executed to the end
                go(Phase.DONE)
        elif plan.phase == Phase.RETREAT and elapsed >= p.retreat_time:
            plan.q_return_start = np.array(q)
            largest_joint_move = float(np.max(np.abs(self._home - q)))
            plan.move_time = max(p.min_move_time, largest_joint_move / p.max_joint_speed)
            go(Phase.RETURN)
        elif plan.phase == Phase.RETURN and elapsed >= plan.move_time:
            plan.attempt += 1
            plan.reason, plan.retrying = "", False
            plan.X_WG = plan.X_WPregrasp = plan.X_WGuardedStop = None
            plan.attempt_recentres = 0
            plan.actuation_start = plan.actuation_end = -1.0
            go(Phase.PERCEIVE)
        state.get_mutable_abstract_state(self._state_index).set_value(plan)
        if plan.phase == Phase.DONE:
            return EventStatus.ReachedTermination(self, f"plan done ({plan.reason or 'executed'})")
        return EventStatus.Succeeded()

    def _followed_direction_G(self, context, direction_G: np.ndarray) -> np.ndarray:
        """The pull direction one update later: turned toward the hand's measured velocity (in G),
        a first-order filter of time constant `follow_time_constant`; unchanged while the hand
        is (almost) still, so a part that does not give keeps being pulled the planned way."""
        p = self._params
        x = self._arm_state.Eval(context)
        v_W = self._tcp_velocity(x[:7], x[7:])[3:]
        speed = float(np.linalg.norm(v_W))
        if speed < p.follow_min_speed:
            return direction_G
        v_G = self._fk(x[:7]).rotation().inverse().multiply(v_W / speed)
        blend = min(1.0, p.update_period / p.follow_time_constant)
        turned = (1.0 - blend) * direction_G + blend * v_G
        norm = float(np.linalg.norm(turned))
        return turned / norm if norm > 1e-9 else direction_G

    def _probe_if_stuck(self, plan: PlanState, q: np.ndarray, t: float) -> None:
        """At the end of each probe window: settle on the direction if the hand moved along it
        (a probe: on the way the hand went), else pull along the next in-plane direction (or,
        with none left, mark the pull stuck)."""
        p = self._params
        window = p.pull_probe_time if plan.probes == 0 else p.probe_time
        if t - plan.probe_start < window:
            return
        X_WG = self._fk(q)
        p_WG = X_WG.translation()
        moved_W = p_WG - plan.p_WG_probe_start
        moved = float(np.linalg.norm(moved_W))
        pulled_W = X_WG.rotation() @ plan.pull_direction_G
        alignment = moved_W @ pulled_W / max(moved * np.linalg.norm(pulled_W), 1e-9)
        if moved >= p.min_pull_progress and alignment >= p.probe_min_alignment:
            plan.probe_start = -1.0
            if plan.probes > 0:
                plan.pull_direction_G = X_WG.rotation().inverse() @ (moved_W / moved)
            return
        plan.probe_time_spent += window
        directions_G = in_plane_directions_G(plan.direction_G)
        if plan.probes >= len(directions_G):
            # Nothing gave: back to the planned way, the best guess there is; once more, harder
            # (the second round), or for the rest of the pull.
            plan.pull_direction_G = np.array(plan.direction_G, dtype=float)
            if not plan.escalated and p.stuck_pull_force_scale > plan.pull_force_scale:
                plan.escalated, plan.probes = True, 0
                plan.probe_start, plan.p_WG_probe_start = t, p_WG
            else:
                plan.probe_start, plan.pull_stuck, plan.p_WG_stuck = -1.0, True, p_WG
            return
        plan.pull_direction_G = directions_G[plan.probes]
        plan.probes += 1
        plan.probe_start, plan.p_WG_probe_start = t, p_WG

    def _escalate_if_stalled(self, plan: PlanState, q: np.ndarray, t: float) -> None:
        """Windows of stall_window along the settled pull: one in which the hand moved less than
        stall_progress raises the force to stuck_pull_force_scale for the rest of the pull."""
        p_WG = self._fk(q).translation()
        if plan.stall_start < 0:
            plan.stall_start, plan.p_WG_stall_start = t, p_WG
            return
        if t - plan.stall_start < self._params.stall_window:
            return
        if np.linalg.norm(p_WG - plan.p_WG_stall_start) < self._params.stall_progress:
            plan.escalated = True
        plan.stall_start, plan.p_WG_stall_start = t, p_WG

    def _force_scale(self, plan: PlanState) -> float:
        """How many times the usual pull force this pull commands: the attempt's scale, raised to
        stuck_pull_force_scale in the pull's second round or after its stall step."""
        if plan.escalated:
            return max(plan.pull_force_scale, self._params.stuck_pull_force_scale)
        return plan.pull_force_scale

    def _end_pull(self, plan: PlanState, q: np.ndarray, t: float) -> None:
        plan.actuation_end = t
        travel_W = self._fk(q).translation() - plan.p_WG_actuation_start
        planned_W = plan.X_WG.rotation() @ np.asarray(plan.direction_G, float)
        planned_W /= np.linalg.norm(planned_W)
        plan.pull_travels.append((plan.attempt, float(np.linalg.norm(travel_W)), float(travel_W @ planned_W)))

    def _pads_closed_up(self, context, plan: PlanState) -> bool:
        """Whether the pads have closed up during the pull, the part slipped out (`slipped`): below
        missed_opening and to less than half the opening at which the close ended, so that a part
        thinner than missed_opening, which the pads squeeze a little further, still holds (a flap
        closed on at 2.5 mm and pulled at 1.8 mm; a part lost lets the pads close to 1.0 mm)."""
        gripper = self._gripper_state.Eval(context)
        opening = opening_from_travel(gripper[0], gripper[1])
        return opening < min(self._params.missed_opening, 0.5 * plan.close_opening)

    def _gave_nothing(self, plan: PlanState, q: np.ndarray) -> bool:
        """At the end of a pull, from the robot's own sensing only: whether the part never gave
        way (`not_actuated`). With the probes: every direction failed and the hand has not moved
        min_pull_progress since (a flap that gives only after the probes ran out has opened);
        without them: the hand's net travel over the pull is below min_pull_progress."""
        p_WG = self._fk(q).translation()
        if self._params.probe_in_plane:
            return plan.pull_stuck and np.linalg.norm(p_WG - plan.p_WG_stuck) < self._params.min_pull_progress
        return np.linalg.norm(p_WG - plan.p_WG_actuation_start) < self._params.min_pull_progress

    def _hand_wrench_W(self, context, q: np.ndarray) -> np.ndarray:
        """[moment about the TCP; force] (W) that explains the arm's external joint torques,
        τ_ext = Jᵀ F (least squares: the Panda is redundant)."""
        tau_external = self._external_torque.Eval(context)
        self._plant.SetPositions(self._context, q)
        J = self._plant.CalcJacobianSpatialVelocity(
            self._context, JacobianWrtVariable.kV, self._tcp, np.zeros(3), self._world, self._world
        )
        return np.linalg.lstsq(J.T, tau_external, rcond=None)[0]

    def _hand_force_G(self, context, q: np.ndarray, X_WG: RigidTransform) -> tuple:
        """The hand wrench's force in the grasp frame (N); zeros when the torques are not wired."""
        if not self._external_torque.HasValue(context):
            return (0.0, 0.0, 0.0)
        f_W = self._hand_wrench_W(context, q)[3:]
        return tuple(float(f) for f in X_WG.rotation().inverse() @ f_W)

    def _contact_force(self, context, q: np.ndarray) -> float:
        """|f| of the hand wrench implied by the arm's external joint torques."""
        return float(np.linalg.norm(self._hand_wrench_W(context, q)[3:]))

    def _recentre(self, context, plan: PlanState, q: np.ndarray) -> bool:
        """Whether the approach ended short, pushed back by a contact off the closing axis' centre;
        if so, moves the grasp (and its postures) `recentre_step` along y_G away from the
        contact, and sets where the back-off starts."""
        p = self._params
        if p.recentre_step <= 0 or plan.attempt_recentres >= p.max_recentres:
            return False
        X_WHand = self._fk(q)
        shortfall = float((X_WHand.inverse() @ plan.X_WG).translation()[2])
        if shortfall < p.recentre_shortfall:
            return False
        R_GW = plan.X_WG.rotation().inverse()
        wrench_W = self._hand_wrench_W(context, q)
        m_G, f_G = R_GW @ wrench_W[:3], R_GW @ wrench_W[3:]
        if f_G[2] > -_MIN_PUSHBACK_FORCE:  # not pushed back along the approach: no contact
            return False
        y_contact = m_G[0] / f_G[2]  # m = r × f with f ≈ f_z z_G: m_x = r_y f_z
        shift_G = np.array([0.0, -np.sign(y_contact) * p.recentre_step, 0.0])
        X_WShifted = plan.X_WG @ RigidTransform(shift_G)
        # Seeded from the planned postures: the measured one may press a joint limit.
        q_grasp = self.solve_ik(X_WShifted, plan.q_grasp)
        if q_grasp is None:
            return False
        back_G = np.array([0.0, 0.0, -(shortfall + p.recentre_backoff)])
        X_WBack = X_WShifted @ RigidTransform(back_G)
        q_back = self.solve_ik(X_WBack, q_grasp)
        plan.recentres += 1
        plan.attempt_recentres += 1
        plan.X_WRecentreStart = X_WHand
        plan.X_WG, plan.X_WPregrasp = X_WShifted, X_WBack
        plan.q_pregrasp = np.array(q) if q_back is None else q_back
        plan.q_grasp = q_grasp
        return True

    def _already_tried(self, plan: PlanState, proposal) -> bool:
        p_W = np.asarray(proposal.X_WG.translation())
        return any(
            np.linalg.norm(p_W - tried) < self._params.retry_min_distance for tried in plan.tried_points_W
        )

    def _perceive(self, context, plan: PlanState, q: np.ndarray) -> None:
        scores = self._scores.Eval(context)
        proposals = self._proposals.Eval(context)
        plan.q_start = np.array(q)
        if len(scores) == 0:
            plan.reason = Outcome.NO_POINTS
            return
        start = time.perf_counter()
        try:
            if self._planning_world is not None:
                self._planning_world.set_obstacle_voxels(self._voxels.Eval(context), self._params.voxel_size)
            self._choose_proposal(plan, proposals, q)
        finally:
            plan.planning_time_s += time.perf_counter() - start

    def _choose_proposal(self, plan: PlanState, proposals: list, q: np.ndarray) -> None:
        for index, proposal in enumerate(proposals):
            if self._already_tried(plan, proposal):
                continue
            result = self.plan_grasp(proposal, q)
            if isinstance(result, str):
                plan.skipped.append((index, result))
                continue
            plan.X_WG, plan.direction_G, plan.q_pregrasp, plan.q_grasp, path = result
            plan.X_WPregrasp = plan.X_WG @ RigidTransform([0.0, 0.0, -self._params.pregrasp_standoff])
            plan.proposal_index = index
            plan.tried_points_W.append(np.asarray(proposal.X_WG.translation()))
            largest_joint_move = float(np.max(np.abs(plan.q_pregrasp - q)))
            plan.move_time = max(
                self._params.min_move_time, largest_joint_move / self._params.max_joint_speed
            )
            plan.pregrasp_path = None
            if path is not None and len(path.waypoints) > 2:  # around an obstacle
                from aograsp_drake.motion_planning import time_parameterize

                fraction = self._params.path_speed_fraction
                plan.pregrasp_path = time_parameterize(
                    path.waypoints,
                    fraction * np.asarray(PANDA_VELOCITY_LIMITS),
                    fraction * np.asarray(PANDA_ACCELERATION_LIMITS),
                )
                plan.move_time = plan.pregrasp_path.end_time()
            if plan.skipped:
                _logger.info("planner: skipped %d proposals (%s)", len(plan.skipped), plan.skipped)
            return
        plan.reason = Outcome.NO_FEASIBLE_GRASP

    # ---- outputs -------------------------------------------------------------------------

    def _plan(self, context) -> PlanState:
        return context.get_abstract_state(self._state_index).get_value()

    def _calc_plan(self, context, output) -> None:
        output.set_value(self._plan(context))

    def _calc_phase(self, context, output: BasicVector) -> None:
        output.SetFromVector([float(self._plan(context).phase)])

    def _calc_attempt(self, context, output: BasicVector) -> None:
        output.SetFromVector([float(self._plan(context).attempt)])

    def _calc_gripper_command(self, context, output: BasicVector) -> None:
        phase = self._plan(context).phase
        output.SetFromVector([0.0 if phase in (Phase.CLOSE, Phase.ACTUATE) else MAX_OPENING])

    def _calc_command(self, context, output) -> None:
        plan = self._plan(context)
        p = self._params
        elapsed = context.get_time() - plan.phase_start
        q_now = self._arm_state.Eval(context)[:7]
        if plan.phase == Phase.PREGRASP and plan.pregrasp_path is not None:
            t_path = min(elapsed, plan.move_time)
            q = plan.pregrasp_path.value(t_path).ravel()
            qdot = plan.pregrasp_path.EvalDerivative(t_path, 1).ravel()
            command = self._joint_path_command(q, qdot)
        elif plan.phase == Phase.PREGRASP:
            s, ds = min_jerk(elapsed / plan.move_time)
            q = plan.q_start + s * (plan.q_pregrasp - plan.q_start)
            qdot = ds / plan.move_time * (plan.q_pregrasp - plan.q_start)
            command = self._joint_path_command(q, qdot)
        elif plan.phase == Phase.APPROACH:
            s, ds = min_jerk(elapsed / p.approach_time)
            p_start, p_end = plan.X_WPregrasp.translation(), plan.X_WG.translation()
            X_WD = RigidTransform(plan.X_WG.rotation(), p_start + s * (p_end - p_start))
            V_WD = np.concatenate([np.zeros(3), ds / p.approach_time * (p_end - p_start)])
            posture = plan.q_pregrasp + s * (plan.q_grasp - plan.q_pregrasp)
            command = TaskSpaceCommand(
                X_WD=X_WD,
                V_WD=V_WD,
                posture=posture,
                track_posture=p.track_posture,
                posture_velocity=ds / p.approach_time * (plan.q_grasp - plan.q_pregrasp),
            )
        elif plan.phase == Phase.RECENTRE and plan.X_WRecentreStart is not None:
            # Back off and shift across in one straight move to the new approach's start.
            s, ds = min_jerk(elapsed / p.recentre_time)
            p_start, p_end = plan.X_WRecentreStart.translation(), plan.X_WPregrasp.translation()
            X_WD = RigidTransform(plan.X_WG.rotation(), p_start + s * (p_end - p_start))
            V_WD = np.concatenate([np.zeros(3), ds / p.recentre_time * (p_end - p_start)])
            command = TaskSpaceCommand(X_WD=X_WD, V_WD=V_WD, posture=plan.q_pregrasp)
        elif plan.phase in (Phase.CLOSE,) and plan.X_WG is not None:
            # After a guarded stop the grasp posture is ahead of the hand: null space only; and
            # no press, which would push what the guard stopped at.
            stopped = plan.X_WGuardedStop is not None
            press = 0.0 if stopped else p.close_press_force
            command = TaskSpaceCommand(
                X_WD=plan.X_WGuardedStop if stopped else plan.X_WG,
                posture=plan.q_grasp,
                track_posture=p.track_posture and not stopped,
                wrench_G=np.array([0.0, 0.0, 0.0, 0.0, 0.0, press]),
            )
        elif plan.phase in (Phase.ACTUATE, Phase.RELEASE) and plan.X_WG is not None:
            command = self._pull_command(q_now, plan, pulling=plan.phase == Phase.ACTUATE)
        elif plan.phase == Phase.RETREAT and plan.X_WRetreatStart is not None:
            # Straight back out along the approach axis, the pads open.
            s, ds = min_jerk(elapsed / p.retreat_time)
            X_WStart = plan.X_WRetreatStart
            back_W = -p.pregrasp_standoff * X_WStart.rotation().col(2)
            X_WD = RigidTransform(X_WStart.rotation(), X_WStart.translation() + s * back_W)
            V_WD = np.concatenate([np.zeros(3), ds / p.retreat_time * back_W])
            command = TaskSpaceCommand(X_WD=X_WD, V_WD=V_WD, posture=q_now)
        elif plan.phase == Phase.RETURN:
            s, ds = min_jerk(elapsed / plan.move_time)
            q = plan.q_return_start + s * (self._home - plan.q_return_start)
            qdot = ds / plan.move_time * (self._home - plan.q_return_start)
            command = self._joint_path_command(q, qdot)
        else:
            hold = self._home if plan.phase == Phase.PERCEIVE else q_now
            command = TaskSpaceCommand(X_WD=self._fk(hold), posture=hold)
        output.set_value(command)

    def _joint_path_command(self, q: np.ndarray, qdot: np.ndarray) -> TaskSpaceCommand:
        """Follow a joint-space path q(t): its TCP pose and velocity, and q itself as posture."""
        return TaskSpaceCommand(
            X_WD=self._fk(q),
            V_WD=self._tcp_velocity(q, qdot),
            posture=q,
            track_posture=self._params.track_posture,
            posture_velocity=qdot,
        )

    def _pull_command(self, q_now: np.ndarray, plan: PlanState, pulling: bool) -> TaskSpaceCommand:
        """Velocity servo along the direction of motion (fixed in G), zero stiffness elsewhere."""
        p = self._params
        X_WG = self._fk(q_now)
        direction_G = plan.direction_G if plan.pull_direction_G is None else plan.pull_direction_G
        direction_W = X_WG.rotation() @ direction_G
        speed = p.pull_speed if pulling else 0.0
        damping_G = np.full(6, p.compliant_damping)
        damping_G[:3] = p.rotational_damping
        # Damping along the pull direction only: B = c I + (B_pull − c) d dᵀ is not diagonal in
        # G, so approximate with per-axis damping weighted by |d| (d is usually close to −z_G).
        weights = np.abs(direction_G) / max(np.linalg.norm(direction_G), 1e-9)
        damping_G[3:] += (self._force_scale(plan) * p.pull_damping - p.compliant_damping) * weights
        V_WD = np.concatenate([np.zeros(3), speed * direction_W])
        wrench_G = np.zeros(6)
        if pulling and plan.probes > 0 and plan.probe_start >= 0:  # probing across: hold
            planned_G = np.asarray(plan.direction_G, float)
            wrench_G[3:] = (
                self._force_scale(plan) * p.probe_hold_force * planned_G / np.linalg.norm(planned_G)
            )
            # Only what holds a part up, never its downward part: a lid whose planned pull
            # points out and down would be pressed shut against the probe lifting it.
            up_G = X_WG.rotation().inverse() @ np.array([0.0, 0.0, 1.0])
            wrench_G[3:] -= min(0.0, float(wrench_G[3:] @ up_G)) * up_G
        return TaskSpaceCommand(
            X_WD=X_WG,
            V_WD=V_WD,
            stiffness_G=np.zeros(6),
            damping_G=damping_G,
            wrench_G=wrench_G,
            posture=q_now,
        )
