"""One way to fill a MultibodyPlant, used by every plant of the project.

`PlantContents` says what goes in: the Panda at its base pose, the Robotiq 2F-85 (mounted on
the flange, lumped into one rigid body for control, or free for the caller to float), the
floor, the object and the table-like support under it, and any extra static boxes.
`AddPlantContents` adds them in one fixed order (the order decides body and geometry indices,
so it stays as the station has always had it) and returns the model instances by name; after
`plant.Finalize()`, `FilterRobotSelfCollisions` removes the contact the robot's own collision
model makes with itself. The station (`station.MakeStation`), the arm's controller plant
(`MakeArmControllerPlant`), the planner's collision world (`collision_check`) and the
floating-gripper lab all assemble their plants here, so an obstacle added to the contents is
in each of them.
"""

import dataclasses as dc
from pathlib import Path

import numpy as np
from pydrake.common.schema import Transform
from pydrake.geometry import (
    AddContactMaterial,
    Box,
    CollisionFilterDeclaration,
    GeometrySet,
    ProximityProperties,
)
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.parsing import (
    AddModel,
    AddWeld,
    ModelDirective,
    ModelDirectives,
    Parser,
    ProcessModelDirectives,
)
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import FixedOffsetFrame, ModelInstanceIndex, MultibodyForces, PdControllerGains

from aograsp_drake import gripper_model
from aograsp_drake.gripper_geometry import FLANGE_TO_TCP
from aograsp_drake.objects import ObjectFiles
from aograsp_drake.objects.viewpoints import box_corners
from aograsp_drake.paths import PACKAGE_XML
from aograsp_drake.robot_models import (
    FLANGE_TO_GRIPPER_YAW,
    PANDA_BASE_LINK,
    PANDA_FLANGE_LINK,
    panda_arm_urdf,
)

# Model instance names, the same in every plant.
PANDA = "panda"
GRIPPER = "gripper"
OBJECT = "object"
# The frame of the lumped gripper's TCP in the controller plant.
TCP_FRAME = "tcp"
# A horizontal hinge this close (m) above the object's bottom is a drop-down door's: the
# support stops at its hinge line (object_support_box).
DROP_DOOR_HINGE_HEIGHT = 0.05
# Hinge friction (AddHingeFriction): the in-solver damper's gain, N m s/rad (N s/m). Below the
# friction limit a part creeps at (resting torque) / this: a lid held by a 2 N m limit against
# 1.5 N m of gravity moves 0.006 rad in 4 s; a 25 N m dishwasher door, 0.02 rad in 3 s.
HINGE_FRICTION_DAMPING = 1000.0
# Joints whose resting torque (gravity and springs) stays below this (N m) over their range get
# no friction: vertical hinges and horizontal slides, which gravity does not move.
MIN_RESTING_TORQUE = 1e-3


class GripperMount:
    """How the gripper enters a plant."""

    MOUNTED = "mounted"  # welded on the Panda's flange, both fingers simulated
    LUMPED = "lumped"  # one rigid body on the flange with the gripper's inertia and a `tcp` frame
    FREE = "free"  # unattached: the caller floats it (the floating-gripper lab)
    NONE = "none"


@dc.dataclass
class StaticBox:
    """A box welded to the world, with collision and visual geometry."""

    name: str
    X_WB: RigidTransform
    size: tuple[float, float, float]
    rgba: tuple[float, float, float, float] = (0.6, 0.6, 0.6, 1.0)


@dc.dataclass
class PlantContents:
    """What a plant holds. The defaults are the station's hardware without an object."""

    # The Panda's base pose (panda_link0 in world); None: no arm.
    robot_base_pose: Transform | None = dc.field(default_factory=Transform)
    gripper: str = GripperMount.MOUNTED
    floor: bool = True
    # The articulated object, welded at X_WO; above the floor it stands on a support block.
    object: ObjectFiles | None = None
    X_WO: Transform = dc.field(default_factory=Transform)
    object_support: bool = True
    obstacles: list[StaticBox] = dc.field(default_factory=list)


def MakeParser(plant: MultibodyPlant) -> Parser:
    """A parser that resolves the project's `package://` URIs offline."""
    parser = Parser(plant)
    parser.package_map().AddPackageXml(str(PACKAGE_XML))
    return parser


def _model_directives(contents: PlantContents) -> list[ModelDirective]:
    directives = []
    if contents.robot_base_pose is not None:
        directives += [
            ModelDirective(add_model=AddModel(file=panda_arm_urdf().as_uri(), name=PANDA)),
            ModelDirective(
                add_weld=AddWeld(
                    parent="world", child=f"{PANDA}::{PANDA_BASE_LINK}", X_PC=contents.robot_base_pose
                )
            ),
        ]
    add_gripper = ModelDirective(add_model=AddModel(file=gripper_model.PACKAGE_URI, name=GRIPPER))
    if contents.gripper == GripperMount.MOUNTED:
        if contents.robot_base_pose is None:
            raise ValueError("a mounted gripper needs the robot (robot_base_pose)")
        yaw_deg = float(np.rad2deg(FLANGE_TO_GRIPPER_YAW))
        X_FG = Transform(RigidTransform(RollPitchYaw(np.deg2rad([0.0, 0.0, yaw_deg])), np.zeros(3)))
        directives.append(add_gripper)
        directives.append(
            ModelDirective(
                add_weld=AddWeld(
                    parent=f"{PANDA}::{PANDA_FLANGE_LINK}",
                    child=f"{GRIPPER}::{gripper_model.BASE_LINK}",
                    X_PC=X_FG,
                )
            )
        )
    if contents.object is not None:
        directives += [
            ModelDirective(add_model=AddModel(file=Path(contents.object.model_path).as_uri(), name=OBJECT)),
            ModelDirective(add_weld=AddWeld(parent="world", child=f"{OBJECT}::base", X_PC=contents.X_WO)),
        ]
    if contents.gripper == GripperMount.FREE:
        directives.append(add_gripper)
    return directives


def AddPlantContents(plant: MultibodyPlant, contents: PlantContents) -> dict[str, ModelInstanceIndex]:
    """Adds `contents` to an unfinalized plant: models first (Panda, gripper, object), then the
    static boxes (floor, support, obstacles). Returns the model instances added, by name."""
    added = ProcessModelDirectives(
        ModelDirectives(directives=_model_directives(contents)), plant, MakeParser(plant)
    )
    instances = {info.model_name: info.model_instance for info in added}
    if contents.gripper == GripperMount.LUMPED:
        _add_lumped_gripper(plant, instances[PANDA])
    boxes = [*([floor_box()] if contents.floor else []), *contents.obstacles]
    if contents.object is not None and contents.object_support:
        support = object_support_box(contents.X_WO.GetDeterministicValue(), contents.object.metadata)
        if support is not None:
            boxes.insert(1 if contents.floor else 0, support)
    for box in boxes:
        add_static_box(plant, box)
    return instances


def object_resting_torques(
    object_files: ObjectFiles, X_WO: Transform, joint_positions: dict[str, float], samples: int = 33
) -> dict[str, float]:
    """The largest |torque| (N m; N for a slide) that the object's force elements, gravity and
    its own springs (a drop-down door's counterbalance), exert on each 1-DoF joint at rest over
    its range, the other joints at `joint_positions`: what a hinge's friction must resist to hold
    the part anywhere (a plant of the object alone, welded at X_WO)."""
    plant = MultibodyPlant(0.0)
    contents = PlantContents(
        robot_base_pose=None,
        gripper=GripperMount.NONE,
        floor=False,
        object=object_files,
        X_WO=X_WO,
        object_support=False,
    )
    instance = AddPlantContents(plant, contents)[OBJECT]
    plant.Finalize()
    context = plant.CreateDefaultContext()
    forces = MultibodyForces(plant)
    q = plant.GetPositions(context).copy()
    joints = [plant.get_joint(index) for index in plant.GetJointIndices(instance)]
    joints = [joint for joint in joints if joint.num_velocities() == 1]
    for joint in joints:
        q[joint.position_start()] = joint_positions.get(joint.name(), 0.0)
    torques = {}
    for joint in joints:
        lower, upper = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
        if not (np.isfinite(lower) and np.isfinite(upper)):
            lower, upper = -np.pi, np.pi
        largest = 0.0
        for value in np.linspace(lower, upper, samples):
            q_sample = q.copy()
            q_sample[joint.position_start()] = value
            plant.SetPositions(context, q_sample)
            plant.CalcForceElementsContribution(context, forces)  # springs (gravity is not in it)
            resting = plant.CalcGravityGeneralizedForces(context) + forces.generalized_forces()
            largest = max(largest, abs(float(resting[joint.velocity_start()])))
        torques[joint.name()] = largest
    return torques


def AddHingeFriction(
    plant: MultibodyPlant, instance: ModelInstanceIndex, resting_torques: dict[str, float], factor: float
) -> int:
    """Joints that gravity turns (a lid, a drop-down door, a box flap) hold where they are left,
    as a real hinge's friction holds them: on each joint whose `resting_torques` entry exceeds
    MIN_RESTING_TORQUE, a joint actuator under the discrete solver's own PD control with no
    stiffness, a stiff damper, and an effort limit of `factor` times that torque, i.e. Coulomb
    friction, implicit in the solver; the robot opens the part by exceeding it. Call before
    Finalize; the instance's desired-state input must then be connected (to zeros) or the
    dampers are disarmed. Returns the number of joints given friction."""
    if factor <= 0.0:
        return 0
    added = 0
    for name, torque in sorted(resting_torques.items()):
        if torque < MIN_RESTING_TORQUE:
            continue
        joint = plant.GetJointByName(name, instance)
        actuator = plant.AddJointActuator(f"{name}_friction", joint, effort_limit=factor * torque)
        actuator.set_controller_gains(PdControllerGains(p=0.0, d=HINGE_FRICTION_DAMPING))
        added += 1
    return added


def _add_lumped_gripper(plant: MultibodyPlant, panda: ModelInstanceIndex) -> None:
    """The gripper as one rigid body on the flange (its inertia, both fingers open), with the
    TCP frame: what the controller needs, without the fingers' degrees of freedom."""
    gripper_only = MultibodyPlant(0.0)
    MakeParser(gripper_only).AddModels(url=gripper_model.PACKAGE_URI)
    gripper_only.Finalize()
    context = gripper_only.CreateDefaultContext()
    base_frame = gripper_only.GetFrameByName(gripper_model.BASE_LINK)
    bodies = list(gripper_only.GetBodyIndices(gripper_only.GetModelInstanceByName("robotiq_2f85")))
    M_GBo_B = gripper_only.CalcSpatialInertia(context, base_frame, bodies)
    lumped = plant.AddRigidBody("gripper_lumped", panda, M_GBo_B)
    X_FG = RigidTransform(RotationMatrix.MakeZRotation(FLANGE_TO_GRIPPER_YAW))
    plant.WeldFrames(plant.GetFrameByName(PANDA_FLANGE_LINK, panda), lumped.body_frame(), X_FG)
    plant.AddFrame(
        FixedOffsetFrame(TCP_FRAME, lumped.body_frame(), RigidTransform([0.0, 0.0, FLANGE_TO_TCP]))
    )


def MakeArmControllerPlant(robot_base_pose: Transform) -> MultibodyPlant:
    """The arm alone for control and IK, finalized, the gripper lumped on the flange.

    A separate plant, never the simulation plant: the object must not enter the controller's
    dynamics. The base sits at the scenario's base pose so task-space quantities are in world.
    """
    plant = MultibodyPlant(0.0)
    plant.set_name("arm_controller_plant")
    AddPlantContents(
        plant, PlantContents(robot_base_pose=robot_base_pose, gripper=GripperMount.LUMPED, floor=False)
    )
    plant.Finalize()
    return plant


def ConfigureGripper(plant: MultibodyPlant, grip_force: float, kp: float, kd: float) -> None:
    """PD-controlled finger actuator whose effort limit sets the squeeze force.

    One actuator drives the left finger and the coupler moves the right one, so the actuator's
    force is shared by both pads: an effort limit of 2 F squeezes a grasped part with F.
    """
    gripper = plant.GetModelInstanceByName(GRIPPER)
    actuator = plant.GetJointActuatorByName(gripper_model.FINGER_ACTUATOR, gripper)
    actuator.set_controller_gains(PdControllerGains(p=kp, d=kd))
    actuator.set_effort_limit(2.0 * grip_force)


def add_static_box(plant: MultibodyPlant, box: StaticBox) -> None:
    properties = ProximityProperties()
    AddContactMaterial(friction=CoulombFriction(0.8, 0.6), properties=properties)
    world = plant.world_body()
    shape = Box(*box.size)
    plant.RegisterCollisionGeometry(world, box.X_WB, shape, box.name, properties)
    plant.RegisterVisualGeometry(world, box.X_WB, shape, box.name, np.asarray(box.rgba, float))


def floor_box() -> StaticBox:
    """The floor, z = 0 (a thick box: Drake warns that half spaces lack deformable contact)."""
    return StaticBox("floor", RigidTransform([0.0, 0.0, -0.05]), (8.0, 8.0, 0.1), (0.78, 0.76, 0.72, 1.0))


def object_support_box(X_WO: RigidTransform, metadata: dict) -> StaticBox | None:
    """A table-like block under an object placed above the floor, matching its footprint.

    An object turned about its front axis (a side-hinged door now hinged on top, say) stands
    on the box of its turned footprint, the block's top at its lowest corner; an upright one
    (any yaw) on its frame's origin, the bottom of its footprint."""
    height = X_WO.translation()[2]
    bbox = metadata.get("bbox")
    if height <= 1e-3 or not bbox:
        return None
    # S: O's position, yawed with O's front (+x), z up. Upright objects have S = O.
    front_W = X_WO.rotation().matrix()[:, 0]
    if np.hypot(front_W[0], front_W[1]) < 1e-6:
        raise ValueError("object.pose must keep the object's front (+x of its frame) off the vertical")
    X_WS = RigidTransform(
        RotationMatrix.MakeZRotation(np.arctan2(front_W[1], front_W[0])), X_WO.translation()
    )
    R_SO = (X_WS.inverse() @ X_WO).rotation().matrix()
    corners_S = box_corners([bbox["min"], bbox["max"]]) @ R_SO.T
    lower, upper = corners_S.min(axis=0), corners_S.max(axis=0)
    bottom = lower[2] if not np.allclose(R_SO, np.eye(3), atol=1e-9) else 0.0
    height += bottom
    if height <= 1e-3:
        return None
    # Cover the carcass footprint (handles stick out in front; keep the support behind them),
    # and stop at the hinge line of a door hinged along its bottom edge: opening, its front
    # edge swings down past the hinge's height, as over a table's edge (a support under it
    # held the door inside itself by up to 17 mm, and the contact pushed it shut).
    set_back = 0.02
    for joint in metadata.get("joints", []):
        axis_S, origin_S = R_SO @ np.asarray(joint["axis"], float), R_SO @ np.asarray(joint["origin"], float)
        horizontal = joint.get("type") == "revolute" and abs(axis_S[2]) < 0.1
        if horizontal and origin_S[2] - lower[2] < DROP_DOOR_HINGE_HEIGHT:
            set_back = max(set_back, upper[0] - origin_S[0])
    size = (upper[0] - lower[0] - set_back, upper[1] - lower[1], height)
    center_S = np.array(
        [(upper[0] + lower[0]) / 2 - set_back / 2, (upper[1] + lower[1]) / 2, bottom - height / 2]
    )
    return StaticBox("object_support", X_WS @ RigidTransform(center_S), size, (0.55, 0.45, 0.35, 1.0))


def _collision_ids(plant: MultibodyPlant, bodies) -> GeometrySet:
    return GeometrySet([gid for body in bodies for gid in plant.GetCollisionGeometriesForBody(body)])


def _bodies(plant: MultibodyPlant, instance_name: str):
    return [plant.get_body(i) for i in plant.GetBodyIndices(plant.GetModelInstanceByName(instance_name))]


def FilterRobotSelfCollisions(plant: MultibodyPlant, scene_graph) -> None:
    """The arm's collision spheres overlap across links and the fingers meet when closed:
    neither is contact we want to simulate (the planner keeps the arm away from itself).
    The gripper's coupling also sits inside link7's collision sphere by design of the mount."""
    manager = scene_graph.collision_filter_manager()
    arm, gripper = (
        _collision_ids(plant, _bodies(plant, PANDA)),
        _collision_ids(plant, _bodies(plant, GRIPPER)),
    )
    manager.Apply(CollisionFilterDeclaration().ExcludeWithin(arm))
    manager.Apply(CollisionFilterDeclaration().ExcludeWithin(gripper))
    panda = plant.GetModelInstanceByName(PANDA)
    wrist = _collision_ids(
        plant, [plant.GetBodyByName(name, panda) for name in ("panda_link6", "panda_link7")]
    )
    manager.Apply(CollisionFilterDeclaration().ExcludeBetween(wrist, gripper))
    # The base link's neighbour reaches into the floor by the collision model's design.
    shoulder = _collision_ids(plant, [plant.GetBodyByName("panda_link1", panda)])
    manager.Apply(
        CollisionFilterDeclaration().ExcludeBetween(shoulder, _collision_ids(plant, [plant.world_body()]))
    )


def body_indices(plant: MultibodyPlant, instance_name: str) -> list[int]:
    """The body indices of a model instance (e.g. to match label-image values)."""
    return [int(i) for i in plant.GetBodyIndices(plant.GetModelInstanceByName(instance_name))]
