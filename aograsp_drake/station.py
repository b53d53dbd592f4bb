"""The simulated station: plant + scene graph, Panda + Robotiq 2F-85, the articulated object,
RGB-D cameras, Meshcat. One builder function, `MakeStation`, returns a Diagram whose ports
are exported with `{instance}.{port}` names:

inputs   `panda.torque` (7 joint torques, N m), `gripper.command` (pad opening, m: 0 closes
         with the configured grip force, 0.085 opens fully), `applied_spatial_force`
         (optional external wrenches, e.g. for tests)
outputs  `panda.state` (q, v: 14), `panda.external_torque` (7, N m: the contact forces' joint
         torques), `gripper.state` (both fingers' travel and rates: 4),
         `object.state`, `contact_results`, `body_poses`, `query_object`, and per camera
         `{name}.depth_image` (ImageDepth32F), `{name}.label_image` (ImageLabel16I),
         `{name}.rgb_image`, `{name}.body_pose_in_world` (X_WB of the camera body).
Parts that gravity turns are held by hinge friction (`object.hinge_friction`), so an open lid
or drop-down door stays where the scenario puts it until the robot moves it.
"""

import numpy as np
from pydrake.geometry import MakeRenderEngineVtk, Meshcat, RenderEngineVtkParams
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource
from pydrake.systems.sensors import CameraConfig, RgbdSensor
from pydrake.visualization import ApplyVisualizationConfig

from aograsp_drake import gripper_model
from aograsp_drake.objects import ObjectFiles
from aograsp_drake.plant_assembly import (
    GRIPPER,
    OBJECT,
    PANDA,
    AddHingeFriction,
    AddPlantContents,
    ConfigureGripper,
    FilterRobotSelfCollisions,
    PlantContents,
    object_resting_torques,
)
from aograsp_drake.scenario import Scenario, ScenarioError
from aograsp_drake.systems.gripper_driver import GripperDriver


def resolve_scenario_object(scenario: Scenario) -> ObjectFiles | None:
    """The object the scenario names, generated into the cache if needed; None for no object.
    A name or file that does not resolve is a ScenarioError naming the `object` field."""
    from aograsp_drake.objects import resolve_object
    from aograsp_drake.objects.external import load_model

    config = scenario.object
    object_files = None
    try:
        if config.model_file:
            # The library's bring-your-own loader: checks the metadata, or derives it from a URDF.
            object_files = load_model(config.model_file, config.metadata_file or None)
        elif config.name:
            object_files = resolve_object(config.name)
    except (KeyError, ValueError, FileNotFoundError) as e:
        raise ScenarioError(f"object: {e}") from None
    _check_object_fits(scenario, object_files)
    return object_files


def _check_object_fits(scenario: Scenario, object_model: ObjectFiles | None) -> None:
    """What the station would otherwise find inside MakeEpisodeDiagram (a ValueError, or Drake's
    `GetFrameByName(): no Frame named 'base'`), as scenario errors before anything is built:
    the model's root link must be `base` (it is welded to the world), and every name in
    object.joint_positions must be one of its joints."""
    base = object_model.metadata.get("base_link", "base") if object_model is not None else "base"
    if base != "base":
        raise ScenarioError(
            f"object: the station welds the model's root link 'base' to the world; {object_model.name}'s "
            f"root link is {base!r} (rename it 'base')"
        )
    if not scenario.object.joint_positions:
        return
    if object_model is None:
        raise ScenarioError("object.joint_positions: given, but the scenario has no object")
    joints = [joint["name"] for joint in object_model.metadata.get("joints", [])]
    unknown = [name for name in scenario.object.joint_positions if name not in joints]
    if unknown:
        raise ScenarioError(
            f"object.joint_positions: {object_model.name} has no joint {', '.join(map(repr, unknown))} "
            f"(joints: {', '.join(joints) or 'none'})"
        )


def station_contents(scenario: Scenario, object_files: ObjectFiles | None) -> PlantContents:
    """The station's plant: the Panda with the gripper on its flange, the floor, the object."""
    return PlantContents(
        robot_base_pose=scenario.robot.base_pose, object=object_files, X_WO=scenario.object.pose
    )


def set_default_state(plant: MultibodyPlant, scenario: Scenario, has_object: bool) -> None:
    panda = plant.GetModelInstanceByName(PANDA)
    plant.SetDefaultPositions(panda, np.asarray(scenario.robot.initial_positions, float))
    travel = gripper_model.travel_from_opening(scenario.gripper.initial_opening)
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
    scenario: Scenario, meshcat: Meshcat | None = None, object_files: ObjectFiles | None = None
) -> Diagram:
    """The whole simulated hardware of a scenario as one Diagram (see the module docstring).

    The object is the scenario's; `object_files` puts another one in its place (e.g. a test's
    box that is not in the object library)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    plant.set_name("plant")
    if object_files is None:
        object_files = resolve_scenario_object(scenario)
    instances = AddPlantContents(plant, station_contents(scenario, object_files))
    ConfigureGripper(plant, scenario.gripper.grip_force, scenario.gripper.kp, scenario.gripper.kd)
    held_joints = 0
    if object_files is not None and scenario.object.hinge_friction > 0:
        resting_torques = object_resting_torques(
            object_files, scenario.object.pose, scenario.object.joint_positions
        )
        held_joints = AddHingeFriction(
            plant, instances[OBJECT], resting_torques, scenario.object.hinge_friction
        )
    plant.Finalize()
    FilterRobotSelfCollisions(plant, scene_graph)
    set_default_state(plant, scenario, has_object=object_files is not None)

    panda = plant.GetModelInstanceByName(PANDA)
    gripper = plant.GetModelInstanceByName(GRIPPER)
    builder.ExportInput(plant.get_actuation_input_port(panda), f"{PANDA}.torque")
    builder.ExportOutput(plant.get_state_output_port(panda), f"{PANDA}.state")
    # What the Franka's joint torque sensors report as external torque (contact only, N m).
    builder.ExportOutput(plant.get_generalized_contact_forces_output_port(panda), f"{PANDA}.external_torque")
    driver = builder.AddSystem(GripperDriver())
    driver.set_name("gripper_driver")
    builder.Connect(driver.get_output_port(), plant.get_desired_state_input_port(gripper))
    builder.ExportInput(driver.get_input_port(), f"{GRIPPER}.command")
    if held_joints:
        # The friction dampers act only with a desired state: zero velocity (no stiffness). The
        # port has a (q, v) pair for every actuator of the object, its own model's ones too.
        size = 2 * plant.num_actuators(instances[OBJECT])
        hold = builder.AddSystem(ConstantVectorSource(np.zeros(size)))
        hold.set_name("hinge_friction")
        builder.Connect(hold.get_output_port(), plant.get_desired_state_input_port(instances[OBJECT]))
    builder.ExportOutput(plant.get_state_output_port(gripper), f"{GRIPPER}.state")
    if object_files is not None:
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


__all__ = ["MakeStation", "add_camera", "resolve_scenario_object", "set_default_state", "station_contents"]
