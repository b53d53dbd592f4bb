"""The paper's simulation labelling protocol: a floating Robotiq 2F-85 tries one grasp.

Spawn the fully open gripper at a grasp pose X_OG; if it penetrates the object the grasp fails
(`collision`); otherwise close it with the grip force; then drag it along the ground-truth
optimal actuation direction of the part it holds (the arc about a revolute joint's axis, or a
prismatic joint's +q axis) and score: `success` if that part's joint moved beyond the
threshold toward open (+q) while a pad still touches the part.

Outcomes:
- `collision`: the open gripper penetrates the object at spawn (decided without simulating);
- `missed`: the fingers close on nothing, or end touching nothing (nothing between the fingers
  is also decided without simulating, see `_free_stroke`);
- `slipped`: the pads lost the held movable part during the pull;
- `closed_instead`: held, but the part moved the threshold toward closed;
- `not_actuated`: held, but the joint did not open enough (or the gripper fell far behind its
  target while the part stayed put), or only fixed parts were held;
- `success`: the held part's joint opened beyond the threshold with a pad still on the part;
- `error`: the trial raised (e.g. an FCL failure); the message says what.

Speed is the point (the dataset generator runs this hundreds of thousands of times), so the
design follows a measured recipe (`benchmarks/datagen_speed.py` measures each step):
- one Diagram per object state, built once; every trial resets the context
  (`SetTimeStateAndParametersFrom`) instead of rebuilding;
- the gripper hangs from the world on a chain of 3 prismatic + 3 revolute joints driven by SAP
  PD actuators (compliant, critically damped), gravity off for the gripper. The chain's root
  frame R is a FixedOffsetFrame whose pose is a context *parameter*, set to each trial's grasp
  pose, so every grasp starts at zero joint angles (far from gimbal lock; targets are offsets);
- targets come from a `TrajectorySource` updated between phases: no Python in the step loop;
  Python looks at the state every `check_period` only to stop early;
- spawn collisions and grasps with nothing between the fingers are rejected by
  `QueryObject.HasCollisions()` before any simulation, and the contact-free part of the
  closing stroke is skipped (the fingers start just before their first contact).

Frames (docs/conventions.md): W world = O (the object is welded at identity), G the gripper TCP
frame (+z_G approach, +y_G closing axis), R the chain's root (the trial's spawn pose of G).
"""

import dataclasses as dc
import math
import time
import typing

import numpy as np
from pydrake.geometry import CollisionFilterDeclaration, GeometrySet
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    PdControllerGains,
    PrismaticJoint,
    RevoluteJoint,
    SpatialInertia,
    UnitInertia,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from aograsp_drake import gripper_model
from aograsp_drake.grasping.handles import rotation_about_axis
from aograsp_drake.gripper_geometry import FLANGE_TO_TCP, PAD_SIZE
from aograsp_drake.gripper_geometry import MASS as GRIPPER_MASS
from aograsp_drake.plant_assembly import (
    GRIPPER,
    OBJECT,
    AddPlantContents,
    ConfigureGripper,
    GripperMount,
    PlantContents,
)
from aograsp_drake.scenario import GripperConfig, TaskConfig
from aograsp_drake.systems.gripper_driver import desired_finger_travel
from aograsp_drake.vocabulary import Outcome

# The chain that floats the gripper: translations along R's axes, then yaw-pitch-roll about
# the TCP, so that X_RG(q) = [RollPitchYaw(roll, pitch, yaw), (x, y, z)] exactly.
_CHAIN = (
    ("floating_x", "prismatic", (1.0, 0.0, 0.0)),
    ("floating_y", "prismatic", (0.0, 1.0, 0.0)),
    ("floating_z", "prismatic", (0.0, 0.0, 1.0)),
    ("floating_yaw", "revolute", (0.0, 0.0, 1.0)),
    ("floating_pitch", "revolute", (0.0, 1.0, 0.0)),
    ("floating_roll", "revolute", (1.0, 0.0, 0.0)),
)
# The chain's links carry a token mass so the mass matrix stays well conditioned; the gripper
# itself (0.925 kg) dominates.
_LINK_MASS = 1e-3
_LINK_RADIUS = 0.01
# Radius of gyration of the gripper about axes through the TCP (the housing sits ~8 cm behind
# it), for the critical damping of the rotational joints.
_GYRATION_RADIUS = 0.08
# A revolute pull's angular rate is pull_speed / r; a grasp closer than this to the axis is
# pulled as if it were this far, so the commanded rotation stays bounded.
_MIN_ARC_RADIUS = 0.05
# Knot spacing of the pull trajectory (s): the arc is followed piecewise linearly in joint space.
_KNOT_PERIOD = 0.02
# Closing has finished once the finger moves slower than this (m/s) after at least
# _MIN_CLOSE_TIME (s) of simulated closing.
_FINGER_STALL_SPEED = 5e-3
_MIN_CLOSE_TIME = 0.04
# The contact-free stroke is found to this resolution (m), and the simulated close starts this
# far (m) before the first contact.
_STROKE_RESOLUTION = 1e-3
_STROKE_MARGIN = 2e-3
# Pads closer than this (m) have closed on nothing (they stop 1 mm apart when empty).
_EMPTY_OPENING = 1.5e-3


@dc.dataclass
class FloatingGripperConfig:
    """How a floating-gripper trial is simulated and scored (plain fields: nests in YAML)."""

    # Simulation: SAP, point contact (same labels as hydroelastic at half the cost), 2 ms steps.
    time_step: float = 2e-3
    contact_model: str = "point"
    discrete_contact_approximation: str = "similar"
    # Squeeze force of the closed gripper (N), as `RobotConfig.grip_force`.
    grip_force: float = 60.0
    # Free closing speed of the pads (m/s; the 2F-85 does 0.02-0.15) and the longest the
    # simulated close may take (s).
    close_speed: float = 0.15
    close_timeout: float = 0.6
    # Start the simulated close just before the first contact, which a kinematic sweep finds
    # (exact for a weightless gripper: nothing moves it before a finger touches something).
    skip_free_stroke: bool = True
    # The pull: arc speed at the grasp point (m/s), for at most pull_duration (s).
    pull_speed: float = 0.2
    pull_duration: float = 1.0
    # Compliance of the floating gripper (critically damped): ~1000 N/m follows a door's arc,
    # 5000 N/m fights the hinge. Rotational stiffness about the TCP (N m / rad).
    pull_stiffness: float = 1000.0
    pull_rotational_stiffness: float = 20.0
    # Success thresholds on the held part's joint (same names and defaults as TaskConfig).
    revolute_success_deg: float = TaskConfig.revolute_success_deg
    prismatic_success_m: float = TaskConfig.prismatic_success_m
    # Early stopping: the state is inspected every check_period (s) of simulated time.
    check_period: float = 0.02
    # Stop with `success` as soon as the part passed the threshold while held; False pulls for
    # the whole pull_duration and requires the contact at its end (the paper's fixed-length pull).
    stop_at_success: bool = True
    # A pad within this distance (m) of a part touches it.
    contact_distance: float = 1e-3
    # The pull is hopeless (`not_actuated`) once the gripper lags its target by this much (m):
    # the spring already pulls with pull_stiffness * lag and the part does not follow.
    stall_tracking_error: float = 0.08
    # Grasps that hold only fixed parts are pulled back along -z_G anyway (`not_actuated` unless
    # the pull drags a movable part along); False labels them without simulating the pull.
    pull_fixed_parts: bool = True


@dc.dataclass
class TrialResult:
    """What one grasp trial did."""

    outcome: str  # one of TRIAL_OUTCOMES
    success: bool
    part_link: str = ""  # the movable link the pads held ("" if none)
    joint_name: str = ""  # its joint ("" if none)
    joint_displacement: float = 0.0  # of that joint during the pull (rad or m; +q opens)
    sim_time: float = 0.0  # simulated seconds (0 when decided before simulating)
    wall_time: float = 0.0  # seconds, the whole trial
    # Wall seconds per phase: "spawn" (reset + collision and sweep checks), "close", "pull".
    phase_wall_times: dict[str, float] = dc.field(default_factory=dict)
    message: str = ""  # why (the exception for `error`)


@dc.dataclass
class _Part:
    link: str
    joint_name: str
    threshold: float  # rad or m


class FloatingGripperLab:
    """One object state with a floating gripper, reusable for any number of trials.

    `object_files`: an `objects.ObjectFiles` (e.g. from `resolve_object`). `joint_positions`: the object's state,
    joint name -> q (unlisted joints closed). The object is welded at X_WO = identity.
    """

    def __init__(
        self,
        object_files,
        joint_positions: dict[str, float] | None = None,
        config: FloatingGripperConfig | None = None,
    ):
        self.config = config = config or FloatingGripperConfig()
        self.metadata = dict(object_files.metadata)
        self.joint_positions = dict(joint_positions or {})

        builder = DiagramBuilder()
        plant_config = MultibodyPlantConfig(
            time_step=config.time_step,
            # Sampled output ports keep the last step's results in abstract state; nothing here
            # reads them, and without them a trial's reset is just (time, q, v, spawn pose).
            use_sampled_output_ports=False,
            contact_model=config.contact_model,
            discrete_contact_approximation=config.discrete_contact_approximation,
        )
        plant, scene_graph = AddMultibodyPlant(plant_config, builder)
        plant.set_name("plant")
        contents = PlantContents(
            robot_base_pose=None,
            gripper=GripperMount.FREE,
            floor=False,
            object=object_files,
            object_support=False,
        )
        AddPlantContents(plant, contents)
        self._object = plant.GetModelInstanceByName(OBJECT)
        self._gripper = plant.GetModelInstanceByName(GRIPPER)
        self._configure_fingers(plant)
        self._spawn_frame = self._add_floating_chain(plant)
        plant.set_gravity_enabled(self._gripper, False)
        plant.Finalize()
        for name, q in self.joint_positions.items():
            if not plant.HasJointNamed(name, self._object):
                raise ValueError(f"joint_positions: the object has no joint {name!r}")
            plant.GetJointByName(name, self._object).set_default_positions([q])

        # The pads meet when closed on nothing, and FCL throws on exactly face-to-face boxes.
        gripper_ids = [
            gid
            for body in self._bodies(plant, self._gripper)
            for gid in plant.GetCollisionGeometriesForBody(body)
        ]
        scene_graph.collision_filter_manager().Apply(
            CollisionFilterDeclaration().ExcludeWithin(GeometrySet(gripper_ids))
        )

        # The plant's desired-state rows follow the gripper instance's actuators in index order.
        actuators = [plant.get_joint_actuator(i) for i in plant.GetJointActuatorIndices(self._gripper)]
        self._num_rows = len(actuators)
        self._finger_row = next(
            k for k, a in enumerate(actuators) if a.name() == gripper_model.FINGER_ACTUATOR
        )
        self._chain_rows = [
            next(k for k, a in enumerate(actuators) if a.joint().name() == n) for n, _, _ in _CHAIN
        ]
        self._trajectory_source = builder.AddSystem(
            TrajectorySource(
                self._hold_trajectory(), output_derivative_order=1, zero_derivatives_beyond_limits=True
            )
        )
        self._trajectory_source.set_name("gripper_targets")
        builder.Connect(
            self._trajectory_source.get_output_port(), plant.get_desired_state_input_port(self._gripper)
        )
        self.diagram = builder.Build()
        self.diagram.set_name("floating_gripper_lab")
        self.plant, self.scene_graph = plant, scene_graph

        self._simulator = Simulator(self.diagram)
        self._context = self._simulator.get_mutable_context()
        self._default_context = self._context.Clone()
        # `_reset` restores time and discrete state only (20x cheaper than copying the whole
        # context), which is complete only while that is all the state there is.
        if self._context.num_abstract_states() or self._context.num_continuous_states():
            raise RuntimeError("the lab's diagram has state that _reset does not restore")
        self._default_discrete_state = self._default_context.get_discrete_state().Clone()
        self._plant_context = plant.GetMyMutableContextFromRoot(self._context)
        self._sg_context = scene_graph.GetMyContextFromRoot(self._context)
        self._X_WR = RigidTransform()

        inspector = scene_graph.model_inspector()
        finger_bodies = [plant.GetBodyByName(f"{side}_finger", self._gripper) for side in ("left", "right")]
        self._pad_ids = frozenset(
            gid
            for body in finger_bodies
            for gid in plant.GetCollisionGeometriesForBody(body)
            if inspector.GetName(gid).endswith("_pad")
        )
        if len(self._pad_ids) != 2:
            raise RuntimeError(f"expected two finger pad geometries, found {len(self._pad_ids)}")
        self._finger_joints = [
            plant.GetJointByName(name, self._gripper)
            for name in (gripper_model.LEFT_FINGER_JOINT, gripper_model.RIGHT_FINGER_JOINT)
        ]
        # Finger travels at which the closing sweep is sampled: spaced closer than a pad is
        # thick, so the sampled pads tile the volume they sweep.
        step = 0.75 * PAD_SIZE[1]
        self._sweep_travels = [*np.arange(step, gripper_model.MAX_TRAVEL, step), gripper_model.MAX_TRAVEL]
        self._tcp_frame = plant.GetFrameByName(gripper_model.TCP_LINK, self._gripper)
        self._link_of_geometry = {
            gid: body.name()
            for body in self._bodies(plant, self._object)
            for gid in plant.GetCollisionGeometriesForBody(body)
        }
        self._parts = self._movable_parts()

    # ---- construction -----------------------------------------------------------------

    @staticmethod
    def _bodies(plant, instance):
        return [plant.get_body(i) for i in plant.GetBodyIndices(instance)]

    def _configure_fingers(self, plant) -> None:
        """The station's finger PD and effort limit (2 x grip force), damped to close at
        `close_speed`: the close target aims past the stroke, so the PD's free speed is
        Kp (target - q) / (Kd + joint damping); mid-stroke stands for the whole stroke."""
        ConfigureGripper(plant, self.config.grip_force, GripperConfig.kp, GripperConfig.kd)
        actuator = plant.GetJointActuatorByName(gripper_model.FINGER_ACTUATOR, self._gripper)
        self._close_target = desired_finger_travel(0.0)
        self._finger_kp = actuator.get_controller_gains().p
        self._finger_kd = (
            self._finger_kp * (self._close_target - gripper_model.MAX_TRAVEL / 2) / self.config.close_speed
        )
        actuator.set_controller_gains(PdControllerGains(p=self._finger_kp, d=self._finger_kd))
        # One actuator drives both coupled fingers, so it also carries both joints' damping.
        self._finger_damping = 2.0 * actuator.joint().default_damping()

    def _add_floating_chain(self, plant) -> FixedOffsetFrame:
        """World -> spawn frame R (a parameter) -> x, y, z, yaw, pitch, roll -> the gripper's TCP."""
        config = self.config
        spawn_frame = plant.AddFrame(FixedOffsetFrame("grasp_spawn", plant.world_frame(), RigidTransform()))
        base = plant.GetBodyByName(gripper_model.BASE_LINK, self._gripper)
        tcp_on_base = plant.AddFrame(
            FixedOffsetFrame("tcp_on_base", base.body_frame(), RigidTransform([0.0, 0.0, FLANGE_TO_TCP]))
        )
        link_inertia = SpatialInertia(_LINK_MASS, np.zeros(3), UnitInertia.SolidSphere(_LINK_RADIUS))
        inertia = GRIPPER_MASS * _GYRATION_RADIUS**2
        parent = spawn_frame
        for k, (name, kind, axis) in enumerate(_CHAIN):
            if k == len(_CHAIN) - 1:
                child = tcp_on_base
            else:
                child = plant.AddRigidBody(f"{name}_link", self._gripper, link_inertia).body_frame()
            if kind == "prismatic":
                joint = plant.AddJoint(PrismaticJoint(name, parent, child, axis, -np.inf, np.inf, 0.0))
                stiffness, damping = (
                    config.pull_stiffness,
                    2.0 * math.sqrt(config.pull_stiffness * GRIPPER_MASS),
                )
            else:
                joint = plant.AddJoint(RevoluteJoint(name, parent, child, axis, 0.0))
                stiffness = config.pull_rotational_stiffness
                damping = 2.0 * math.sqrt(stiffness * inertia)
            actuator = plant.AddJointActuator(f"{name}_actuator", joint)
            actuator.set_controller_gains(PdControllerGains(p=stiffness, d=damping))
            parent = child
        return spawn_frame

    def _movable_parts(self) -> dict[str, _Part]:
        """Metadata parts by link name, in metadata order."""
        parts = {}
        for part in self.metadata.get("parts", []):
            joint = self.plant.GetJointByName(part["joint"], self._object)
            if isinstance(joint, RevoluteJoint):
                threshold = math.radians(self.config.revolute_success_deg)
            else:
                threshold = self.config.prismatic_success_m
            parts[part["link"]] = _Part(part["link"], part["joint"], threshold)
        return parts

    def _target_row(self, q_chain) -> np.ndarray:
        row = np.zeros(self._num_rows)
        row[self._finger_row] = self._close_target
        row[self._chain_rows] = q_chain
        return row

    def _hold_trajectory(self) -> PiecewisePolynomial:
        """Hold the spawn pose (chain at zero) and close the fingers."""
        row = self._target_row(np.zeros(len(_CHAIN)))
        return PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([row, row]))

    # ---- the protocol ------------------------------------------------------------------

    def run_trials(self, grasps: typing.Iterable) -> list[TrialResult]:
        """`run_trial` for each grasp, in order."""
        return [self.run_trial(X_OG) for X_OG in grasps]

    def run_trial(self, X_OG) -> TrialResult:
        """One grasp trial at X_OG (4x4 array or RigidTransform: TCP frame G in object frame O)."""
        start = time.perf_counter()
        phases: dict[str, float] = {}
        try:
            result = self._run_trial(_as_rigid_transform(X_OG), phases)
        except Exception as e:  # One bad trial (e.g. an FCL failure) must not end a batch.
            result = TrialResult(Outcome.ERROR, False, message=f"{type(e).__name__}: {e}")
        result.sim_time = self._context.get_time()
        result.wall_time = time.perf_counter() - start
        result.phase_wall_times = phases
        return result

    def is_colliding(self, X_OG) -> bool:
        """Whether the fully open gripper at X_OG penetrates the object (no simulation)."""
        self._reset(_as_rigid_transform(X_OG))
        return self._has_collisions()

    def _run_trial(self, X_OG: RigidTransform, phases: dict) -> TrialResult:
        tic = time.perf_counter()
        self._reset(X_OG)  # X_WO is the identity: the grasp in O is the spawn pose in W.
        colliding = self._has_collisions()
        free_stroke = None if colliding else self._free_stroke()
        phases["spawn"] = time.perf_counter() - tic
        if colliding:
            return TrialResult(
                Outcome.COLLISION, False, message="the open gripper penetrates the object at spawn"
            )
        if free_stroke is None:
            return TrialResult(
                Outcome.MISSED, False, message="nothing lies between the fingers (found before simulating)"
            )

        tic = time.perf_counter()
        missed, held = self._close(free_stroke if self.config.skip_free_stroke else 0.0)
        phases["close"] = time.perf_counter() - tic
        if missed is not None:
            return missed
        if held is None and not self.config.pull_fixed_parts:
            return TrialResult(Outcome.NOT_ACTUATED, False, message="only fixed parts are held")
        tic = time.perf_counter()
        try:
            return self._pull(held)
        finally:
            phases["pull"] = time.perf_counter() - tic

    def _reset(self, X_WG: RigidTransform) -> None:
        """The lab's default state with the gripper's chain rooted at X_WG (the only parameter
        a trial changes)."""
        self._context.SetTime(0.0)
        self._context.SetDiscreteState(self._default_discrete_state)
        self._spawn_frame.SetPoseInParentFrame(self._plant_context, X_WG)
        self._X_WR = X_WG

    def _has_collisions(self) -> bool:
        return self.scene_graph.get_query_output_port().Eval(self._sg_context).HasCollisions()

    def _set_finger_travel(self, travel: float, rate: float = 0.0) -> None:
        for joint in self._finger_joints:
            joint.set_translation(self._plant_context, travel)
            joint.set_translation_rate(self._plant_context, rate)

    def _free_stroke(self) -> float | None:
        """How far the fingers close before touching anything (m of travel), found without
        simulating; None if they close on nothing.

        Nothing pushes the weightless gripper before a finger touches something, so closing
        sweeps the fingers straight inward; no collision at any sampled travel means no
        contact during the whole stroke (the samples tile the swept volume). Bisection then
        narrows down the first contact. The spawn check has already cleared the open fingers.
        """
        try:
            free = 0.0
            for travel in self._sweep_travels:
                self._set_finger_travel(travel)
                if self._has_collisions():
                    hit = travel
                    break
                free = travel
            else:
                return None
            while hit - free > _STROKE_RESOLUTION:
                middle = 0.5 * (free + hit)
                self._set_finger_travel(middle)
                if self._has_collisions():
                    hit = middle
                else:
                    free = middle
            return free
        finally:
            self._set_finger_travel(0.0)

    def _close(self, free_stroke: float) -> tuple[TrialResult | None, _Part | None]:
        """Closes the fingers: (a `missed` result or None, the held movable part or None).

        The fingers start `free_stroke` in (less a margin) at the speed the PD drives them in
        free space, as if the contact-free part of the stroke had been simulated.
        """
        config = self.config
        self._trajectory_source.UpdateTrajectory(self._hold_trajectory())
        travel = max(free_stroke - _STROKE_MARGIN, 0.0)
        if travel > 0.0:
            speed = self._finger_kp * (self._close_target - travel) / (self._finger_kd + self._finger_damping)
            self._set_finger_travel(travel, speed)
        self._simulator.Initialize()
        left = self._finger_joints[0]
        t = 0.0
        while True:
            t += config.check_period
            self._simulator.AdvanceTo(t)
            travel = left.GetOnePosition(self._plant_context)
            opening = gripper_model.opening_from_travel(travel, travel)
            if opening < _EMPTY_OPENING:
                return TrialResult(Outcome.MISSED, False, message="the pads closed on nothing"), None
            stalled = abs(left.GetOneVelocity(self._plant_context)) < _FINGER_STALL_SPEED
            if (t >= _MIN_CLOSE_TIME and stalled) or t >= config.close_timeout:
                break
        touched = self._touched_links()
        if not touched:
            return TrialResult(
                Outcome.MISSED,
                False,
                message=f"no pad touches the object (pads {opening * 1e3:.1f} mm apart)",
            ), None
        # The movable part most pads touch; ties go to the metadata's order.
        held = [part for link, part in self._parts.items() if link in touched]
        return None, max(held, key=lambda part: touched[part.link]) if held else None

    def _touched_links(self) -> dict[str, int]:
        """Object link name -> number of pads within contact_distance of it."""
        query = self.scene_graph.get_query_output_port().Eval(self._sg_context)
        touched: dict[str, set] = {}
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(self.config.contact_distance):
            for pad, other in ((pair.id_A, pair.id_B), (pair.id_B, pair.id_A)):
                if pad in self._pad_ids and other in self._link_of_geometry:
                    touched.setdefault(self._link_of_geometry[other], set()).add(pad)
        return {link: len(pads) for link, pads in touched.items()}

    def _joint_position(self, part: _Part) -> float:
        return self.plant.GetJointByName(part.joint_name, self._object).GetOnePosition(self._plant_context)

    def _pull(self, part: _Part | None) -> TrialResult:
        """Drags the gripper along the held part's actuation direction and scores the trial."""
        config = self.config
        t0 = self._context.get_time()
        times, X_WG_targets = self._pull_targets(
            part, self._tcp_frame.CalcPoseInWorld(self._plant_context), t0
        )
        X_RW = self._X_WR.inverse()
        rows = [self._target_row(_chain_positions(X_RW @ X_WG)) for X_WG in X_WG_targets]
        self._trajectory_source.UpdateTrajectory(
            PiecewisePolynomial.FirstOrderHold(times, np.column_stack(rows))
        )
        p_WG_targets = np.array([X.translation() for X in X_WG_targets])

        # A fixed-part grasp succeeds only if its pull drags some movable part along.
        candidates = [part] if part is not None else list(self._parts.values())
        q_start = {c.link: self._joint_position(c) for c in candidates}
        t_end = t0 + config.pull_duration
        t = t0
        displacement = 0.0
        closed_by = 0.0  # the furthest the held part moved toward closed
        while t < t_end - 1e-9:
            t = min(t + config.check_period, t_end)
            self._simulator.AdvanceTo(t)
            touched = self._touched_links()
            last_check = t >= t_end - 1e-9
            for candidate in candidates:
                moved = self._joint_position(candidate) - q_start[candidate.link]
                if (
                    candidate.link in touched
                    and moved >= candidate.threshold
                    and (config.stop_at_success or last_check)
                ):
                    return TrialResult(Outcome.SUCCESS, True, candidate.link, candidate.joint_name, moved)
            if part is None:
                if not touched:
                    return TrialResult(
                        Outcome.NOT_ACTUATED,
                        False,
                        message="only fixed parts were held; then contact was lost",
                    )
                why = "only fixed parts were held"
            else:
                displacement = self._joint_position(part) - q_start[part.link]
                if part.link not in touched:
                    return TrialResult(
                        Outcome.SLIPPED,
                        False,
                        part.link,
                        part.joint_name,
                        displacement,
                        message="contact lost",
                    )
                closed_by = max(closed_by, -displacement)
                if displacement >= part.threshold:
                    continue  # Passed the threshold; the pull goes on to test the hold.
                why = "the part does not follow"
            p_WG = self._tcp_frame.CalcPoseInWorld(self._plant_context).translation()
            p_WG_target = np.array([np.interp(t, times, p_WG_targets[:, i]) for i in range(3)])
            lag = np.linalg.norm(p_WG_target - p_WG)
            if lag > config.stall_tracking_error:
                return self._not_opened(part, displacement, closed_by, f"{why} (lag {lag * 100:.1f} cm)")
        return self._not_opened(part, displacement, closed_by, "held, but the joint opened too little")

    @staticmethod
    def _not_opened(part: _Part | None, displacement: float, closed_by: float, message: str) -> TrialResult:
        """`not_actuated`, or `closed_instead` when the held part moved the threshold toward
        closed (the pull follows the opening direction, but a grasp can still push it shut)."""
        if part is None:
            return TrialResult(Outcome.NOT_ACTUATED, False, message=message)
        if closed_by >= part.threshold:
            outcome, message = Outcome.CLOSED_INSTEAD, f"the part closed by {closed_by:.3g}"
        else:
            outcome = Outcome.NOT_ACTUATED
        return TrialResult(outcome, False, part.link, part.joint_name, displacement, message=message)

    def _pull_targets(self, part: _Part | None, X_WG0: RigidTransform, t0: float):
        """(times, X_WG targets) of the pull, starting at the gripper's current pose X_WG0.

        Revolute: the grasp rotates rigidly about the joint axis (the arc, not its tangent line:
        a straight tangent pull drifts ~5 cm off the arc in 1 s). Prismatic: translation along
        the axis (+q). Fixed parts: straight back along -z_G. Stops at the joint's upper limit.
        """
        config = self.config
        num_knots = max(2, int(math.ceil(config.pull_duration / _KNOT_PERIOD)) + 1)
        times = t0 + np.linspace(0.0, config.pull_duration, num_knots)
        distances = config.pull_speed * (times - t0)
        if part is None:
            direction_W = -X_WG0.rotation().col(2)
            return times, [
                RigidTransform(X_WG0.rotation(), X_WG0.translation() + direction_W * s) for s in distances
            ]
        joint = self.plant.GetJointByName(part.joint_name, self._object)
        X_WF = joint.frame_on_parent().CalcPoseInWorld(self._plant_context)
        remaining = joint.position_upper_limits()[0] - joint.GetOnePosition(self._plant_context)
        if isinstance(joint, PrismaticJoint):
            axis_W = X_WF.rotation() @ joint.translation_axis()
            return times, [
                RigidTransform(X_WG0.rotation(), X_WG0.translation() + axis_W * min(s, remaining))
                for s in distances
            ]
        axis_W = X_WF.rotation() @ joint.revolute_axis()
        p_WA = X_WF.translation()  # a point on the axis
        p_AG = X_WG0.translation() - p_WA
        radius = max(np.linalg.norm(p_AG - axis_W * (axis_W @ p_AG)), _MIN_ARC_RADIUS)
        targets = []
        for s in distances:
            R = RotationMatrix(rotation_about_axis(axis_W, min(s / radius, remaining)))
            targets.append(RigidTransform(R @ X_WG0.rotation(), p_WA + R @ p_AG))
        return times, targets


def _chain_positions(X_RG: RigidTransform) -> np.ndarray:
    """The chain's joint values (x, y, z, yaw, pitch, roll) that put G at X_RG.

    The angles jump by 2 pi only past +-180 deg, far beyond any pull from zero.
    """
    rpy = RollPitchYaw(X_RG.rotation())
    return np.concatenate([X_RG.translation(), [rpy.yaw_angle(), rpy.pitch_angle(), rpy.roll_angle()]])


def _as_rigid_transform(X) -> RigidTransform:
    """A checked RigidTransform from a 4x4 array (Drake does not check what it is given)."""
    if isinstance(X, RigidTransform):
        return X
    X = np.asarray(X, float)
    if X.shape != (4, 4) or not np.all(np.isfinite(X)):
        raise ValueError(f"a grasp pose must be a finite 4x4 matrix, got shape {X.shape}")
    R = X[:3, :3]
    if (
        not np.allclose(R.T @ R, np.eye(3), atol=1e-6)
        or np.linalg.det(R) < 0
        or not np.allclose(X[3], [0, 0, 0, 1])
    ):
        raise ValueError("a grasp pose must be a rigid transform (orthonormal, right-handed rotation)")
    return RigidTransform(RotationMatrix(R), X[:3, 3])


__all__ = [
    "FloatingGripperConfig",
    "FloatingGripperLab",
    "TrialResult",
]
