"""The station: the arm holds still, the gripper strokes and squeezes, the cameras see right."""

import numpy as np
import pytest
from pydrake.geometry import AddContactMaterial, Box, ProximityProperties
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import (
    AddModel,
    AddWeld,
    ModelDirective,
    ModelDirectives,
    ProcessModelDirectives,
)
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake import gripper_model
from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.objects import ObjectFiles
from aograsp_drake.plant_assembly import GRIPPER, PANDA, ConfigureGripper, MakeParser
from aograsp_drake.scenario import GripperConfig, Scenario, look_at_transform, make_transform
from aograsp_drake.station import MakeStation
from aograsp_drake.systems.gripper_driver import GripperDriver

BOX_SDF = """<?xml version="1.0"?>
<sdf version="1.9">
  <model name="test_box">
    <link name="base">
      <inertial><mass>1.0</mass></inertial>
      <visual name="v"><geometry><box><size>{sx} {sy} {sz}</size></box></geometry></visual>
      <collision name="c"><geometry><box><size>{sx} {sy} {sz}</size></box></geometry></collision>
    </link>
  </model>
</sdf>
"""


def _no_object_scenario() -> Scenario:
    scenario = Scenario()
    scenario.object.name = ""
    return scenario


def test_arm_holds_still_for_one_second():
    scenario = _no_object_scenario()
    scenario.cameras = {}
    diagram = MakeEpisodeDiagram(scenario)
    simulator = Simulator(diagram)
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
    plant_context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
    flange = plant.GetFrameByName("panda_link8")
    p_WF_start = plant.CalcRelativeTransform(plant_context, plant.world_frame(), flange).translation()
    simulator.AdvanceTo(1.0)
    p_WF_end = plant.CalcRelativeTransform(plant_context, plant.world_frame(), flange).translation()
    assert np.linalg.norm(p_WF_end - p_WF_start) < 1e-3
    # The arm really is under gravity: without the controller the same posture sags.
    q = plant.GetPositions(plant_context, plant.GetModelInstanceByName(PANDA))
    np.testing.assert_allclose(q, scenario.robot.initial_positions, atol=1e-3)


def _opening(station, context) -> float:
    q_left, q_right = station.GetOutputPort(f"{GRIPPER}.state").Eval(context)[:2]
    return gripper_model.opening_from_travel(q_left, q_right)


def test_gripper_open_close_open_strokes_80mm():
    scenario = _no_object_scenario()
    scenario.cameras = {}
    station = MakeStation(scenario)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    station.GetInputPort(f"{PANDA}.torque").FixValue(context, np.zeros(7))
    command = station.GetInputPort(f"{GRIPPER}.command")
    command.FixValue(context, [0.085])
    simulator.AdvanceTo(0.1)
    opened = _opening(station, context)
    command.FixValue(context, [0.0])
    simulator.AdvanceTo(1.0)
    closed = _opening(station, context)
    command.FixValue(context, [0.085])
    simulator.AdvanceTo(1.9)
    reopened = _opening(station, context)
    assert opened - closed >= 0.080
    assert reopened - closed >= 0.080
    assert closed < 0.003


def _gripper_and_box_diagram(grip_force: float, box_width: float):
    """The gripper alone, fingers pointing down, around a fixed box of `box_width` along y_G."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=0.001, discrete_contact_approximation="similar"), builder
    )
    X_WBase = make_transform([0.0, 0.0, 0.5], rpy_deg=[180.0, 0.0, 0.0])
    ProcessModelDirectives(
        ModelDirectives(
            directives=[
                ModelDirective(add_model=AddModel(file=gripper_model.PACKAGE_URI, name=GRIPPER)),
                ModelDirective(
                    add_weld=AddWeld(
                        parent="world", child=f"{GRIPPER}::{gripper_model.BASE_LINK}", X_PC=X_WBase
                    )
                ),
            ]
        ),
        plant,
        MakeParser(plant),
    )
    properties = ProximityProperties()
    AddContactMaterial(point_stiffness=1e7, friction=CoulombFriction(0.8, 0.6), properties=properties)
    # TCP is 0.155 below the base when pointing down.
    X_WBox = RigidTransform([0.0, 0.0, 0.5 - gripper_model.gg.FLANGE_TO_TCP])
    plant.RegisterCollisionGeometry(plant.world_body(), X_WBox, Box(0.03, box_width, 0.03), "box", properties)
    ConfigureGripper(plant, grip_force, GripperConfig.kp, GripperConfig.kd)
    plant.Finalize()
    driver = builder.AddSystem(GripperDriver())
    builder.Connect(
        driver.get_output_port(), plant.get_desired_state_input_port(plant.GetModelInstanceByName(GRIPPER))
    )
    builder.ExportInput(driver.get_input_port(), "command")
    return builder.Build(), plant


@pytest.mark.parametrize("grip_force", [40.0, 100.0])
def test_gripper_closes_on_40mm_box_and_squeezes_with_grip_force(grip_force):
    diagram, plant = _gripper_and_box_diagram(grip_force, box_width=0.040)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    diagram.GetInputPort("command").FixValue(context, [0.0])
    simulator.AdvanceTo(1.0)
    plant_context = plant.GetMyContextFromRoot(context)
    q_left, q_right = plant.GetPositions(plant_context)
    # The silicone pads give a little under the squeeze (PAD_STIFFNESS), about 1 mm at 100 N.
    assert gripper_model.opening_from_travel(q_left, q_right) == pytest.approx(
        0.040 - 2 * grip_force / gripper_model.PAD_STIFFNESS, abs=1e-3
    )
    contact_results = plant.get_contact_results_output_port().Eval(plant_context)
    left_pad = plant.GetBodyByName("left_finger").index()
    squeeze = 0.0
    for i in range(contact_results.num_point_pair_contacts()):
        info = contact_results.point_pair_contact_info(i)
        if left_pad in (info.bodyA_index(), info.bodyB_index()):
            squeeze += np.linalg.norm(info.contact_force())
    assert squeeze == pytest.approx(grip_force, rel=0.1)


def _box_object(tmp_path, size) -> ObjectFiles:
    path = tmp_path / "box.sdf"
    path.write_text(BOX_SDF.format(sx=size[0], sy=size[1], sz=size[2]))
    return ObjectFiles("test_box", path, tmp_path / "unused.json", {})


def test_depth_and_label_images_of_a_known_box(tmp_path):
    scenario = Scenario()
    # A 0.4 m box whose front face (x = +0.2 in O) is 1.0 m in front of a camera looking along -x.
    scenario.object.pose = make_transform([0.0, 0.0, 0.6])
    scenario.robot.base_pose = make_transform([0.0, 2.0, 0.0])  # out of the camera's view
    camera = scenario.cameras["camera0"]
    camera.X_PB = look_at_transform(eye=[1.2, 0.0, 0.6], target=[0.0, 0.0, 0.6])
    station = MakeStation(scenario, object_files=_box_object(tmp_path, (0.4, 0.4, 0.4)))
    context = station.CreateDefaultContext()
    depth = station.GetOutputPort("camera0.depth_image").Eval(context).data[:, :, 0]
    label = station.GetOutputPort("camera0.label_image").Eval(context).data[:, :, 0]
    h, w = depth.shape
    assert depth[h // 2, w // 2] == pytest.approx(1.0, abs=2e-3)
    plant = station.GetSubsystemByName("plant")
    (box_body,) = plant.GetBodyIndices(plant.GetModelInstanceByName("object"))
    object_pixels = label == int(box_body)
    assert int(box_body) > 0
    # The box covers the image centre and only pixels whose depth is the box's.
    assert object_pixels[h // 2, w // 2]
    assert np.all(np.abs(depth[object_pixels] - 1.0) < 0.25)
    assert 0.05 < object_pixels.mean() < 0.9
    # Pixels off the box do not carry its label.
    assert not object_pixels[5, 5]
