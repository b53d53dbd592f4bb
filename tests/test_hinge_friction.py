"""Hinge friction: parts that gravity turns (a lift-up door, a lid) stay where the scenario puts
them until the robot moves them; vertical hinges and slides get none."""

import math

import pytest
from conftest import REPO_ROOT, library_object_scenario
from pydrake.systems.analysis import Simulator

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.objects import resolve_object
from aograsp_drake.plant_assembly import OBJECT, object_resting_torques
from aograsp_drake.scenario import ScenarioError, load_scenario
from aograsp_drake.station import MakeStation


def _hinge(object_name: str) -> str:
    (joint,) = resolve_object(object_name).metadata["joints"]
    return joint["name"]


def test_only_joints_that_gravity_turns_get_friction():
    torques = {}
    names = (
        "cabinet_cylindrical_hinge_left",
        "drawer",
        "cabinet_cylindrical_hinge_up",
        "cabinet_cylindrical_hinge_down",
    )
    for name in names:
        scenario = library_object_scenario(name)
        torques[name] = object_resting_torques(
            resolve_object(name), scenario.object.pose, scenario.object.joint_positions
        )[_hinge(name)]
        plant = MakeStation(scenario).GetSubsystemByName("plant")
        actuators = plant.num_actuators(plant.GetModelInstanceByName(OBJECT))
        assert actuators == (1 if name.endswith(("_up", "_down")) else 0), name
        if actuators:
            (index,) = plant.GetJointActuatorIndices(plant.GetModelInstanceByName(OBJECT))
            limit = plant.get_joint_actuator(index).effort_limit()
            assert limit == pytest.approx(scenario.object.hinge_friction * torques[name])
    assert torques["cabinet_cylindrical_hinge_left"] < 1e-6 and torques["drawer"] < 1e-6
    # A door about a horizontal hinge (no spring): its weight times its centre's lever, N m.
    assert torques["cabinet_cylindrical_hinge_up"] > 1.0
    # A bottom-hinged door's counterbalance spring carries its weight: what is left at rest is
    # the spring's 1.5 N m preload toward closed (objects/parts.py, hold_closed_against_gravity).
    assert torques["cabinet_cylindrical_hinge_down"] == pytest.approx(1.5, abs=0.05)


@pytest.mark.parametrize("hinge_friction", [1.2, 0.0])
def test_a_lifted_door_stays_where_it_is_left(hinge_friction):
    """A lift-up door opened 45°, the arm holding still for 2 s: held by its hinge's friction it
    stays within 0.01 rad; without friction it falls shut."""
    name = "cabinet_cylindrical_hinge_up"
    scenario = library_object_scenario(name, {_hinge(name): math.radians(45.0)})
    scenario.object.hinge_friction = hinge_friction
    diagram = MakeEpisodeDiagram(scenario, hold_still=True)
    simulator = Simulator(diagram)
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
    context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
    door = plant.GetJointByName(_hinge(name))
    simulator.AdvanceTo(2.0)
    drift = door.get_angle(context) - math.radians(45.0)
    if hinge_friction > 0:
        assert abs(drift) < 0.01
    else:
        assert drift < -0.2


@pytest.mark.parametrize(
    "path", sorted((REPO_ROOT / "scenarios" / "procedural_val_turned").glob("*.yaml")), ids=lambda p: p.stem
)
def test_a_turned_door_stays_where_it_is_left(path):
    """The turned development family's doors (hinged on top or below, no counterbalance spring),
    the arm holding still for 2 s: each stays within 0.025 rad, closed or open (the friction's
    creep, (resting torque) / HINGE_FRICTION_DAMPING: measured at most 0.018 rad, a heavy safe
    door; a move of the 10° that scores takes it over 15 s)."""
    scenario = load_scenario(path)
    diagram = MakeEpisodeDiagram(scenario, hold_still=True)
    simulator = Simulator(diagram)
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
    context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
    instance = plant.GetModelInstanceByName(OBJECT)
    start = plant.GetPositions(context, instance).copy()
    simulator.AdvanceTo(2.0)
    assert abs(plant.GetPositions(context, instance) - start).max() < 0.025


@pytest.mark.parametrize("value", ["-1", ".nan", ".inf"])
def test_a_bad_hinge_friction_names_the_field(value):
    with pytest.raises(ScenarioError, match="object.hinge_friction: must be >= 0 and finite"):
        load_scenario(REPO_ROOT / "scenarios" / "default.yaml", [f"object.hinge_friction={value}"])
