"""The episode diagram: the station plus whatever drives it, assembled in one function.

With an object:  camera -> SegmentedCloudExtractor -> GraspProposer (the policy's point scorer)
-> GraspPlanner -> OperationalSpaceController -> station, and an EpisodeMonitor for scoring.
Without an object, or when asked to (`hold_still`), the arm just holds its posture (a station
smoke test).
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource, ConstantVectorSource

from aograsp_drake import gripper_model
from aograsp_drake.collision_check import EnvironmentCollisionChecker
from aograsp_drake.grasping import make_policy_scorer
from aograsp_drake.plant_assembly import GRIPPER, OBJECT, PANDA, MakeArmControllerPlant, body_indices
from aograsp_drake.scenario import Scenario, ScenarioError
from aograsp_drake.station import MakeStation, resolve_scenario_object
from aograsp_drake.systems.episode_monitor import EpisodeMonitor, PartInfo
from aograsp_drake.systems.grasp_planner import GraspPlanner
from aograsp_drake.systems.grasp_proposer import GraspProposer
from aograsp_drake.systems.operational_space_controller import OperationalSpaceController
from aograsp_drake.systems.segmented_cloud_extractor import SegmentedCloudExtractor


def MakeHoldController(scenario: Scenario, builder: DiagramBuilder, station) -> None:
    """Joint PD + gravity and Coriolis compensation holding the arm at its initial posture.

    Drake's InverseDynamicsController (C++, no Python in the step loop) on a separate arm plant
    that knows the gripper's inertia but not the object.
    """
    controller_plant = MakeArmControllerPlant(scenario.robot.base_pose)
    kp = np.full(7, scenario.robot.hold_kp)
    kd = np.full(7, scenario.robot.hold_kd)
    controller = builder.AddSystem(
        InverseDynamicsController(controller_plant, kp, np.zeros(7), kd, has_reference_acceleration=False)
    )
    controller.set_name("hold_controller")
    q0 = np.asarray(scenario.robot.initial_positions, float)
    desired = builder.AddSystem(ConstantVectorSource(np.concatenate([q0, np.zeros(7)])))
    desired.set_name("hold_posture")
    builder.Connect(station.GetOutputPort(f"{PANDA}.state"), controller.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(), controller.get_input_port_desired_state())
    builder.Connect(controller.get_output_port_control(), station.GetInputPort(f"{PANDA}.torque"))
    opening = builder.AddSystem(ConstantVectorSource([scenario.gripper.initial_opening]))
    opening.set_name("gripper_opening")
    builder.Connect(opening.get_output_port(), station.GetInputPort(f"{GRIPPER}.command"))


def object_parts(plant) -> list[PartInfo]:
    """The object's movable parts (1-DoF joints) with their body and joint indices in `plant`."""
    instance = plant.GetModelInstanceByName(OBJECT)
    joints = sorted(
        (
            plant.get_joint(j)
            for j in plant.GetJointIndices(instance)
            if plant.get_joint(j).num_positions() == 1
        ),
        key=lambda joint: joint.position_start(),
    )
    first = joints[0].position_start() if joints else 0
    return [
        PartInfo(
            link=joint.child_body().name(),
            joint=joint.name(),
            joint_type=joint.type_name(),  # "revolute" | "prismatic"
            body_index=int(joint.child_body().index()),
            position_index=joint.position_start() - first,
        )
        for joint in joints
    ]


def MakePolicyScorer(scenario: Scenario):
    """The policy's point scorer; a missing or incompatible checkpoint is a scenario error."""
    try:
        return make_policy_scorer(scenario.policy.name, scenario.policy.checkpoint or None)
    except ValueError as e:  # CheckpointError included
        raise ScenarioError(f"policy.checkpoint: {' '.join(str(e).split())}") from None


def _AddPerception(builder: DiagramBuilder, scenario: Scenario, station, meshcat: Meshcat | None):
    """Camera images -> segmented cloud -> the policy's scores and ranked grasps."""
    plant = station.GetSubsystemByName("plant")
    camera_name = next(iter(scenario.cameras))
    sensor = station.GetSubsystemByName(f"rgbd_sensor_{camera_name}")
    noise = scenario.perception.depth_noise
    extractor = builder.AddSystem(
        SegmentedCloudExtractor.FromRgbdSensor(
            sensor,
            body_indices(plant, OBJECT),
            num_points=scenario.perception.num_points,
            noise=noise if noise.enabled else None,
            seed=scenario.random_seed,
        )
    )
    extractor.set_name("segmented_cloud_extractor")
    builder.Connect(
        station.GetOutputPort(f"{camera_name}.depth_image"), extractor.GetInputPort("depth_image")
    )
    builder.Connect(
        station.GetOutputPort(f"{camera_name}.label_image"), extractor.GetInputPort("label_image")
    )
    builder.Connect(
        station.GetOutputPort(f"{camera_name}.body_pose_in_world"), extractor.GetInputPort("camera_pose")
    )
    proposer = builder.AddSystem(
        GraspProposer(
            MakePolicyScorer(scenario),
            scenario.proposals,
            seed=scenario.random_seed,
            meshcat=meshcat,
        )
    )
    proposer.set_name("grasp_proposer")
    builder.Connect(extractor.GetOutputPort("point_cloud_C"), proposer.GetInputPort("point_cloud_C"))
    builder.Connect(extractor.GetOutputPort("X_WC"), proposer.GetInputPort("X_WC"))
    return proposer.GetOutputPort("grasp_proposals"), proposer.GetOutputPort("scores")


def _AddObstacleVoxelizer(builder: DiagramBuilder, scenario: Scenario, station, planner) -> None:
    """Depth image -> voxels of everything the camera sees but the robot -> the planner."""
    from aograsp_drake.systems.obstacle_voxelizer import ObstacleVoxelizer

    plant = station.GetSubsystemByName("plant")
    camera_name = next(iter(scenario.cameras))
    voxelizer = builder.AddSystem(
        ObstacleVoxelizer.FromRgbdSensor(
            station.GetSubsystemByName(f"rgbd_sensor_{camera_name}"),
            body_indices(plant, PANDA) + body_indices(plant, GRIPPER),
            voxel_size=scenario.planner.voxel_size,
            occupied_depth=scenario.planner.occupied_depth,
        )
    )
    voxelizer.set_name("obstacle_voxelizer")
    for name in ("depth_image", "label_image"):
        builder.Connect(station.GetOutputPort(f"{camera_name}.{name}"), voxelizer.GetInputPort(name))
    builder.Connect(
        station.GetOutputPort(f"{camera_name}.body_pose_in_world"), voxelizer.GetInputPort("camera_pose")
    )
    builder.Connect(voxelizer.GetOutputPort("voxels_W"), planner.GetInputPort("obstacle_voxels_W"))


def _AddFixedProposals(builder: DiagramBuilder, proposals: list):
    source = builder.AddSystem(ConstantValueSource(AbstractValue.Make(list(proposals))))
    source.set_name("fixed_proposals")
    # A non-empty score vector tells the planner the cloud was not empty.
    scores = builder.AddSystem(ConstantValueSource(AbstractValue.Make(np.ones(max(len(proposals), 1)))))
    scores.set_name("fixed_scores")
    return source.get_output_port(), scores.get_output_port()


def MakeEpisodeDiagram(
    scenario: Scenario,
    meshcat: Meshcat | None = None,
    hold_still: bool = False,
    fixed_proposals: list | None = None,
) -> Diagram:
    """The episode of `scenario`, its object resolved here (a bad one is a ScenarioError).

    `hold_still`: only hold the arm's posture (no perception, planner or monitor), which is also
    what a scenario without an object does. `fixed_proposals` (a list of WorldGraspProposal)
    replaces perception and the policy: the planner gets exactly these grasps, e.g. a
    hand-placed one in a test or a demo."""
    object_files = resolve_scenario_object(scenario)
    if object_files is not None and not hold_still and not scenario.cameras and fixed_proposals is None:
        raise ScenarioError("cameras: an episode with an object needs a camera (or fixed proposals)")
    builder = DiagramBuilder()
    station = builder.AddSystem(MakeStation(scenario, meshcat=meshcat, object_files=object_files))
    plant = station.GetSubsystemByName("plant")
    if object_files is None or hold_still:
        MakeHoldController(scenario, builder, station)
        diagram = builder.Build()
        diagram.set_name("episode")
        return diagram

    if fixed_proposals is not None:
        proposals_port, scores_port = _AddFixedProposals(builder, fixed_proposals)
    else:
        proposals_port, scores_port = _AddPerception(builder, scenario, station, meshcat)

    controller_plant = MakeArmControllerPlant(scenario.robot.base_pose)
    home = np.asarray(scenario.robot.initial_positions, float)
    # One collision world: the seen scene's (which holds the floor and support too), or theirs.
    planning_world = collision_checker = None
    planner_params = scenario.planner
    if planner_params.cloud_obstacles and not scenario.cameras:
        # Fixed proposals and no camera: nothing seen, so the floor and the support are the scene.
        planner_params = dc.replace(planner_params, cloud_obstacles=False)
    if planner_params.cloud_obstacles:
        from aograsp_drake.planning_world import PlanningWorld

        planning_world = PlanningWorld(scenario, object_files)
    else:
        collision_checker = EnvironmentCollisionChecker(scenario, object_files)
    planner = builder.AddSystem(
        GraspPlanner(
            controller_plant,
            home,
            planner_params,
            collision_checker=collision_checker,
            planning_world=planning_world,
        )
    )
    planner.set_name("planner")
    builder.Connect(proposals_port, planner.GetInputPort("grasp_proposals"))
    builder.Connect(scores_port, planner.GetInputPort("scores"))
    builder.Connect(station.GetOutputPort(f"{PANDA}.state"), planner.GetInputPort("panda.state"))
    builder.Connect(station.GetOutputPort(f"{GRIPPER}.state"), planner.GetInputPort("gripper.state"))
    builder.Connect(
        station.GetOutputPort(f"{PANDA}.external_torque"), planner.GetInputPort("panda.external_torque")
    )
    builder.Connect(planner.GetOutputPort("gripper_command"), station.GetInputPort(f"{GRIPPER}.command"))
    if planning_world is not None:
        _AddObstacleVoxelizer(builder, scenario, station, planner)

    osc = builder.AddSystem(OperationalSpaceController(controller_plant, home, params=scenario.controller))
    osc.set_name("osc")
    builder.Connect(station.GetOutputPort(f"{PANDA}.state"), osc.GetInputPort("panda.state"))
    builder.Connect(planner.GetOutputPort("command"), osc.GetInputPort("command"))
    builder.Connect(osc.GetOutputPort("torque"), station.GetInputPort(f"{PANDA}.torque"))

    parts = object_parts(plant)
    movable = {part.body_index for part in parts}
    monitor = builder.AddSystem(
        EpisodeMonitor(
            parts,
            gripper_body_indices=body_indices(plant, GRIPPER),
            robot_body_indices=body_indices(plant, GRIPPER) + body_indices(plant, PANDA),
            fixed_object_body_indices=[b for b in body_indices(plant, OBJECT) if b not in movable],
            target_part=scenario.object.target_part,
            pad_body_indices=tuple(
                int(plant.GetBodyByName(name, plant.GetModelInstanceByName(GRIPPER)).index())
                for name in gripper_model.FINGER_BODIES
            ),
        )
    )
    monitor.set_name("monitor")
    builder.Connect(station.GetOutputPort("contact_results"), monitor.GetInputPort("contact_results"))
    if parts:
        builder.Connect(station.GetOutputPort(f"{OBJECT}.state"), monitor.GetInputPort("object.state"))
    builder.Connect(planner.GetOutputPort("phase"), monitor.GetInputPort("phase"))
    builder.Connect(planner.GetOutputPort("attempt"), monitor.GetInputPort("attempt"))
    diagram = builder.Build()
    diagram.set_name("episode")
    return diagram
