"""The simulated station: plant + scene graph, Panda + Robotiq 2F-85, the articulated object,
RGB-D cameras, Meshcat. One builder function, `MakeStation`, returns a Diagram whose ports
are exported with `{instance}.{port}` names:

inputs   `panda.torque` (7 joint torques, N m), `gripper.command` (pad opening, m: 0 closes
         with the configured grip force, 0.085 opens fully), `applied_spatial_force`
         (optional external wrenches, e.g. for tests)
outputs  `panda.state` (q, v: 14), `gripper.state` (both fingers' travel and rates: 4),
         `object.state`, `contact_results`, `body_poses`, `query_object`, and per camera
         `{name}.depth_image` (ImageDepth32F), `{name}.label_image` (ImageLabel16I),
         `{name}.rgb_image`, `{name}.body_pose_in_world` (X_WB of the camera body).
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
    MakeRenderEngineVtk,
    Meshcat,
    ProximityProperties,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import (
    AddModel,
    AddWeld,
    ModelDirective,
    ModelDirectives,
    Parser,
    ProcessModelDirectives,
)
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import FixedOffsetFrame, PdControllerGains
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraConfig, RgbdSensor
from pydrake.visualization import ApplyVisualizationConfig

from aograsp_drake import gripper_model
from aograsp_drake.gripper_geometry import FLANGE_TO_TCP
from aograsp_drake.paths import PACKAGE_XML
from aograsp_drake.robot_models import (
    FLANGE_TO_GRIPPER_YAW,
    PANDA_BASE_LINK,
    PANDA_FLANGE_LINK,
    panda_arm_urdf,
)
from aograsp_drake.scenario import RobotConfig, Scenario, make_transform
from aograsp_drake.systems.gripper_driver import GripperDriver

PANDA = "panda"
GRIPPER = "gripper"
OBJECT = "object"
# With the driver's overtravel, Kp saturates the effort limit once a part stops the pads, and
# Kp / Kd sets the free closing speed: 3000 * 0.2 / 5000 = 0.12 m/s (the 2F-85: 0.02-0.15 m/s).
GRIPPER_KP = 3000.0
GRIPPER_KD = 5000.0


@dc.dataclass
class ObjectModel:
    """The resolved articulated object of a scenario."""

    name: str
    model_path: Path
    metadata: dict


def make_parser(plant: MultibodyPlant) -> Parser:
    parser = Parser(plant)
    parser.package_map().AddPackageXml(str(PACKAGE_XML))
    return parser


def robot_directives(robot: RobotConfig) -> list[ModelDirective]:
    """The Panda welded at its base pose and the gripper welded on its flange."""
    X_FG = make_transform([0.0, 0.0, 0.0], rpy_deg=[0.0, 0.0, float(np.rad2deg(FLANGE_TO_GRIPPER_YAW))])
    return [
        ModelDirective(add_model=AddModel(file=panda_arm_urdf().as_uri(), name=PANDA)),
        ModelDirective(
            add_weld=AddWeld(parent="world", child=f"{PANDA}::{PANDA_BASE_LINK}", X_PC=robot.base_pose)
        ),
        ModelDirective(add_model=AddModel(file=gripper_model.PACKAGE_URI, name=GRIPPER)),
        ModelDirective(
            add_weld=AddWeld(
                parent=f"{PANDA}::{PANDA_FLANGE_LINK}",
                child=f"{GRIPPER}::{gripper_model.BASE_LINK}",
                X_PC=X_FG,
            )
        ),
    ]


def object_directives(obj: ObjectModel, X_WO: Transform) -> list[ModelDirective]:
    return [
        ModelDirective(add_model=AddModel(file=obj.model_path.as_uri(), name=OBJECT)),
        ModelDirective(add_weld=AddWeld(parent="world", child=f"{OBJECT}::base", X_PC=X_WO)),
    ]


def resolve_scenario_object(scenario: Scenario) -> ObjectModel | None:
    """The object the scenario names, generated into the cache if needed; None for no object."""
    from aograsp_drake.objects import resolve_object
    from aograsp_drake.objects.external import load_model

    config = scenario.object
    if config.model_file:
        # The library's bring-your-own loader: checks the metadata, or derives it from a URDF.
        files = load_model(config.model_file, config.metadata_file or None)
    elif config.name:
        files = resolve_object(config.name)
    else:
        return None
    return ObjectModel(files.name, Path(files.model_path), files.metadata)


def configure_gripper(plant: MultibodyPlant, grip_force: float) -> None:
    """PD-controlled finger actuator whose effort limit sets the squeeze force.

    One actuator drives the left finger and the coupler moves the right one, so the actuator's
    force is shared by both pads: an effort limit of 2 F squeezes a grasped part with F.
    """
    gripper = plant.GetModelInstanceByName(GRIPPER)
    actuator = plant.GetJointActuatorByName(gripper_model.FINGER_ACTUATOR, gripper)
    actuator.set_controller_gains(PdControllerGains(p=GRIPPER_KP, d=GRIPPER_KD))
    actuator.set_effort_limit(2.0 * grip_force)


def _add_static_box(plant: MultibodyPlant, name: str, X_WBox: RigidTransform, size, rgba) -> None:
    properties = ProximityProperties()
    AddContactMaterial(friction=CoulombFriction(0.8, 0.6), properties=properties)
    world = plant.world_body()
    plant.RegisterCollisionGeometry(world, X_WBox, Box(*size), name, properties)
    plant.RegisterVisualGeometry(world, X_WBox, Box(*size), name, np.asarray(rgba, float))


def add_floor(plant: MultibodyPlant) -> None:
    """The floor, z = 0 (a thick box: Drake warns that half spaces lack deformable contact)."""
    _add_static_box(
        plant, "floor", RigidTransform([0.0, 0.0, -0.05]), (8.0, 8.0, 0.1), (0.78, 0.76, 0.72, 1.0)
    )


def add_object_support(plant: MultibodyPlant, X_WO: RigidTransform, metadata: dict) -> None:
    """A table-like block under an object placed above the floor, matching its footprint."""
    height = X_WO.translation()[2]
    bbox = metadata.get("bbox")
    if height <= 1e-3 or not bbox:
        return
    lower, upper = np.asarray(bbox["min"], float), np.asarray(bbox["max"], float)
    # Cover the carcass footprint (handles stick out in front; keep the support behind them).
    size = (upper[0] - lower[0] - 0.02, upper[1] - lower[1], height)
    center_O = np.array([(upper[0] + lower[0]) / 2 - 0.01, (upper[1] + lower[1]) / 2, -height / 2])
    X_WSupport = X_WO @ RigidTransform(center_O)
    _add_static_box(plant, "object_support", X_WSupport, size, (0.55, 0.45, 0.35, 1.0))


def _collision_ids(plant: MultibodyPlant, bodies) -> GeometrySet:
    return GeometrySet([gid for body in bodies for gid in plant.GetCollisionGeometriesForBody(body)])


def _bodies(plant: MultibodyPlant, instance_name: str):
    return [plant.get_body(i) for i in plant.GetBodyIndices(plant.GetModelInstanceByName(instance_name))]


def filter_self_collisions(plant: MultibodyPlant, scene_graph) -> None:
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


def set_default_state(plant: MultibodyPlant, scenario: Scenario, has_object: bool) -> None:
    panda = plant.GetModelInstanceByName(PANDA)
    plant.SetDefaultPositions(panda, np.asarray(scenario.robot.initial_positions, float))
    travel = gripper_model.travel_from_opening(scenario.robot.initial_gripper_opening)
    plant.SetDefaultPositions(plant.GetModelInstanceByName(GRIPPER), np.array([travel, travel]))
    if not has_object:
        return
    instance = plant.GetModelInstanceByName(OBJECT)
    for joint_name, q in scenario.object.joint_positions.items():
        if not plant.HasJointNamed(joint_name, instance):
            names = [plant.get_joint(j).name() for j in plant.GetJointIndices(instance)]
            raise ValueError(
                f"object.joint_positions: the object has no joint {joint_name!r} (joints: {names})"
            )
        plant.GetJointByName(joint_name, instance).set_default_positions([q])


def MakeStation(
    scenario: Scenario, meshcat: Meshcat | None = None, object_model: ObjectModel | None = None
) -> Diagram:
    """The whole simulated hardware of a scenario as one Diagram (see the module docstring)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    plant.set_name("plant")
    if object_model is None:
        object_model = resolve_scenario_object(scenario)
    directives = robot_directives(scenario.robot)
    if object_model is not None:
        directives += object_directives(object_model, scenario.object.pose)
    ProcessModelDirectives(ModelDirectives(directives=directives), plant, make_parser(plant))
    configure_gripper(plant, scenario.robot.grip_force)
    add_floor(plant)
    if object_model is not None:
        add_object_support(plant, scenario.object.pose.GetDeterministicValue(), object_model.metadata)
    plant.Finalize()
    filter_self_collisions(plant, scene_graph)
    set_default_state(plant, scenario, has_object=object_model is not None)

    panda = plant.GetModelInstanceByName(PANDA)
    gripper = plant.GetModelInstanceByName(GRIPPER)
    builder.ExportInput(plant.get_actuation_input_port(panda), f"{PANDA}.torque")
    builder.ExportOutput(plant.get_state_output_port(panda), f"{PANDA}.state")
    driver = builder.AddSystem(GripperDriver())
    driver.set_name("gripper_driver")
    builder.Connect(driver.get_output_port(), plant.get_desired_state_input_port(gripper))
    builder.ExportInput(driver.get_input_port(), f"{GRIPPER}.command")
    builder.ExportOutput(plant.get_state_output_port(gripper), f"{GRIPPER}.state")
    if object_model is not None:
        builder.ExportOutput(
            plant.get_state_output_port(plant.GetModelInstanceByName(OBJECT)), f"{OBJECT}.state"
        )
    builder.ExportInput(plant.get_applied_spatial_force_input_port(), "applied_spatial_force")
    builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")

    for name, camera in scenario.cameras.items():
        sensor = add_camera(camera, name, builder, plant, scene_graph)
        builder.ExportOutput(sensor.GetOutputPort("depth_image_32f"), f"{name}.depth_image")
        builder.ExportOutput(sensor.GetOutputPort("label_image"), f"{name}.label_image")
        builder.ExportOutput(sensor.GetOutputPort("color_image"), f"{name}.rgb_image")
        builder.ExportOutput(sensor.GetOutputPort("body_pose_in_world"), f"{name}.body_pose_in_world")

    if meshcat is not None:
        ApplyVisualizationConfig(scenario.visualization, builder, meshcat=meshcat)
    diagram = builder.Build()
    diagram.set_name("station")
    return diagram


def add_camera(config: CameraConfig, name: str, builder: DiagramBuilder, plant, scene_graph) -> RgbdSensor:
    """An RgbdSensor that renders only when its outputs are evaluated.

    Drake's ApplyCameraConfig also adds an LCM image publisher at `fps`, which renders three
    images every 1/fps s whether anyone looks or not (2+ ms per simulated ms here); the
    perception systems pull one frame when they need it instead.
    """
    if not scene_graph.HasRenderer(config.renderer_name):
        scene_graph.AddRenderer(config.renderer_name, MakeRenderEngineVtk(RenderEngineVtkParams()))
    color_camera, depth_camera = config.MakeCameras()
    X_PB = config.X_PB.GetDeterministicValue()
    parent = plant.world_frame()
    if config.X_PB.base_frame:
        parent = plant.GetFrameByName(config.X_PB.base_frame)
    X_BodyB = parent.GetFixedPoseInBodyFrame() @ X_PB
    sensor = builder.AddSystem(
        RgbdSensor(plant.GetBodyFrameIdOrThrow(parent.body().index()), X_BodyB, color_camera, depth_camera)
    )
    sensor.set_name(f"rgbd_sensor_{name}")
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    return sensor


def make_arm_controller_plant(scenario: Scenario) -> MultibodyPlant:
    """The arm alone for control and IK, with the gripper as one rigid body on the flange.

    A separate plant, never the simulation plant: the object must not enter the controller's
    dynamics. The base sits at the scenario's base pose so task-space quantities are in world.
    """
    gripper_only = MultibodyPlant(0.0)
    make_parser(gripper_only).AddModels(url=gripper_model.PACKAGE_URI)
    gripper_only.Finalize()
    context = gripper_only.CreateDefaultContext()
    base_frame = gripper_only.GetFrameByName(gripper_model.BASE_LINK)
    body_indices = [
        i for i in gripper_only.GetBodyIndices(gripper_only.GetModelInstanceByName("robotiq_2f85"))
    ]
    M_GBo_B = gripper_only.CalcSpatialInertia(context, base_frame, body_indices)

    plant = MultibodyPlant(0.0)
    plant.set_name("arm_controller_plant")
    parser = make_parser(plant)
    directives = robot_directives(scenario.robot)[:2]
    ProcessModelDirectives(ModelDirectives(directives=directives), plant, parser)
    panda = plant.GetModelInstanceByName(PANDA)
    lumped = plant.AddRigidBody("gripper_lumped", panda, M_GBo_B)
    X_FG = RigidTransform(RotationMatrix.MakeZRotation(FLANGE_TO_GRIPPER_YAW))
    plant.WeldFrames(plant.GetFrameByName(PANDA_FLANGE_LINK, panda), lumped.body_frame(), X_FG)
    plant.AddFrame(FixedOffsetFrame("tcp", lumped.body_frame(), RigidTransform([0.0, 0.0, FLANGE_TO_TCP])))
    plant.Finalize()
    return plant


__all__ = [
    "MakeStation",
    "make_arm_controller_plant",
    "resolve_scenario_object",
    "ObjectModel",
    "PANDA",
    "GRIPPER",
    "OBJECT",
]
