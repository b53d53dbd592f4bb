"""Drake acceptance tests of the object library: parse + finalize every category × 20 seeds
and the 21 real-world-style objects, closed objects stay closed under gravity, a constant
joint effort opens every joint to its limit, collision shapes are primitives or convex."""

import numpy as np
import pytest
from pydrake.geometry import Box, Convex, Cylinder, Role, Sphere
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.objects import CATEGORIES, list_named_objects, resolve_object
from aograsp_drake.scenes import add_object

SEEDS = range(20)
SIMULATED_SEEDS = range(3)
OPEN_EFFORT = {"revolute": 10.0, "prismatic": 25.0}  # N·m (~20 N at a handle), N


def build(name, time_step=2e-3):
    files = resolve_object(name)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=time_step, discrete_contact_approximation="sap"), builder
    )
    instance = add_object(plant, files)
    plant.Finalize()
    return files, plant, scene_graph, instance, builder.Build()


def part_radius(files, joint):
    """Largest distance of the part's bounding box from its hinge axis (for drift at the part)."""
    bbox = np.array([files.metadata["bbox"]["min"], files.metadata["bbox"]["max"]])
    corners = np.array([[bbox[i, 0], bbox[j, 1], bbox[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    offsets = corners - joint["origin"]
    return np.linalg.norm(np.cross(offsets, joint["axis"]), axis=1).max()


@pytest.mark.parametrize("category", CATEGORIES)
def test_every_seed_parses_and_finalizes(category):
    for seed in SEEDS:
        files, plant, scene_graph, instance, _ = build(f"{category}:{seed}")
        joints = files.metadata["joints"]
        assert plant.num_positions() == len(joints) >= 1
        assert plant.num_actuators() == 0, "object joints are passive"
        for joint in joints:
            drake_joint = plant.GetJointByName(joint["name"], instance)
            assert drake_joint.position_lower_limits()[0] == 0.0
            assert np.isclose(drake_joint.position_upper_limits()[0], joint["upper"])
        inspector = scene_graph.model_inspector()
        for geometry_id in inspector.GetAllGeometryIds(Role.kProximity):
            assert isinstance(inspector.GetShape(geometry_id), (Box, Cylinder, Sphere, Convex))


def test_named_objects_parse_and_finalize():
    for name in list_named_objects():
        files, plant, _, _, _ = build(name)
        assert plant.num_positions() == len(files.metadata["joints"]) >= 1
        assert files.metadata["name"] == name


def simulate_closed_then_pushed(name):
    """0.5 s with no input, then a constant opening effort on every joint for 2 s.
    Returns (files, joint metadata, q after 0.5 s, q history while pushed, dt=0.05 s)."""
    files, plant, _, instance, diagram = build(name)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    effort = np.zeros(plant.num_velocities())
    port = plant.get_applied_generalized_force_input_port()
    port.FixValue(plant_context, effort)
    simulator.AdvanceTo(0.5)
    q_closed = plant.GetPositions(plant_context).copy()
    joints = files.metadata["joints"]
    index = [plant.GetJointByName(j["name"], instance).position_start() for j in joints]
    for joint, _ in zip(joints, index):
        effort[plant.GetJointByName(joint["name"], instance).velocity_start()] = OPEN_EFFORT[joint["type"]]
    port.FixValue(plant_context, effort)
    history = []
    for k in range(40):
        simulator.AdvanceTo(0.5 + 0.05 * (k + 1))
        history.append(plant.GetPositions(plant_context)[index])
    return files, joints, q_closed[index], np.array(history)


SIMULATED = [f"{c}:{s}" for c in CATEGORIES for s in SIMULATED_SEEDS] + list_named_objects()


@pytest.mark.parametrize("name", SIMULATED)
def test_closed_stays_closed_and_effort_opens_to_the_limit(name):
    files, joints, q_closed, history = simulate_closed_then_pushed(name)
    for i, joint in enumerate(joints):
        lever = part_radius(files, joint) if joint["type"] == "revolute" else 1.0
        assert abs(q_closed[i]) * lever < 1e-3, f"{joint['name']} drifted open"
        threshold = np.radians(30.0) if joint["type"] == "revolute" else 0.10
        assert history[:, i].max() > threshold, f"{joint['name']} did not open"
        upper = joint["upper"]
        assert history[:, i].max() <= upper + 0.02, f"{joint['name']} overshot its limit"
        assert abs(history[-1, i] - upper) < 0.01, f"{joint['name']} not at its limit"
