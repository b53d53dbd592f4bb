"""The guarded approach: a plate on a slide in the approach path stops the hand on first contact,
sensed as a Franka senses it (the arm's external joint torques), instead of shoving the plate."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_planner import Phase
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal
from tests.conftest import own_object_scenario

PLATE_X = 0.35  # centre of the 2 cm plate; its face toward the robot is at x = 0.36
PLATE_SDF = f"""<?xml version="1.0"?>
<sdf version="1.9"><model name="plate_on_slide">
  <link name="base"/>
  <link name="plate">
    <pose>{PLATE_X} 0 0.5 0 0 0</pose>
    <inertial><mass>2.0</mass><inertia><ixx>0.01</ixx><iyy>0.01</iyy><izz>0.01</izz></inertia></inertial>
    <collision name="c"><geometry><box><size>0.02 0.3 0.3</size></box></geometry></collision>
    <visual name="v"><geometry><box><size>0.02 0.3 0.3</size></box></geometry></visual>
  </link>
  <joint name="slide" type="prismatic"><parent>base</parent><child>plate</child>
    <axis><xyz>1 0 0</xyz><limit><lower>-0.3</lower><upper>0.3</upper></limit>
    <dynamics><damping>100.0</damping></dynamics></axis></joint>
</model></sdf>
"""


def _scenario(tmp_path, guard_force: float) -> Scenario:
    metadata = {
        "joints": [{"name": "slide", "type": "prismatic", "axis": [1, 0, 0], "origin": [0, 0, 0]}],
        "parts": [],
        "bbox": {"min": [0.3, -0.15, 0.35], "max": [0.4, 0.15, 0.65]},
    }
    scenario = own_object_scenario(tmp_path, "plate", PLATE_SDF, metadata)
    scenario.planner.guard_force = guard_force
    # Blind to the plate (planning around what the camera sees would keep the hand off it): the
    # guard alone must stop the approach.
    scenario.planner.cloud_obstacles = False
    return scenario


def _approach_into_the_plate(scenario: Scenario) -> tuple[float, list[float], int]:
    """Runs until the approach ends: (the plate's displacement, TCP x at each step of the
    approach with contact, guarded stops)."""
    # Approach along -x (z_G), fingers closing along y: the target TCP is 4 cm behind the face.
    R_WG = RotationMatrix(np.column_stack([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))
    X_WG = RigidTransform(R_WG, [PLATE_X - 0.03, 0.0, 0.5])
    proposal = WorldGraspProposal(X_WG, np.array([0.0, 0.0, -1.0]), 1.0, 1.0, 0, X_WG.translation())
    diagram = MakeEpisodeDiagram(scenario, fixed_proposals=[proposal])
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    station = diagram.GetSubsystemByName("station")
    planner = diagram.GetSubsystemByName("planner")
    osc = diagram.GetSubsystemByName("osc")
    t, contact_x = 0.0, []
    while t < 8.0:
        t += 0.01
        simulator.AdvanceTo(t)
        plan = planner.GetOutputPort("plan").Eval(planner.GetMyContextFromRoot(context))
        if plan.phase == Phase.APPROACH:
            tau = station.GetOutputPort("panda.external_torque").Eval(station.GetMyContextFromRoot(context))
            if np.linalg.norm(tau) > 0.0:
                X_WTcp = osc.GetOutputPort("X_WG").Eval(osc.GetMyContextFromRoot(context))
                contact_x.append(float(X_WTcp.translation()[0]))
        if plan.phase not in (Phase.PERCEIVE, Phase.PREGRASP, Phase.APPROACH) and t > plan.phase_start + 0.3:
            break
    q_plate = station.GetOutputPort("object.state").Eval(station.GetMyContextFromRoot(context))[0]
    return float(q_plate), contact_x, plan.guarded_stops


@pytest.mark.parametrize("guard_force", [0.0, 5.0], ids=["unguarded", "guarded"])
def test_a_plate_in_the_approach_path(tmp_path, guard_force):
    pushed, contact_x, stops = _approach_into_the_plate(_scenario(tmp_path, guard_force))
    assert contact_x, "the hand never touched the plate"
    if guard_force == 0.0:
        # Unguarded, the hand shoves the plate along its slide.
        assert stops == 0 and pushed < -0.01
    else:
        # Guarded: stopped within a few mm of the first contact; the plate barely moves.
        assert stops == 1
        assert abs(pushed) < 0.01
        assert contact_x[0] - min(contact_x) < 0.005
