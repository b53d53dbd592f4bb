"""The whole episode with planner.cloud_obstacles: the camera sees a block on the straight joint
path from the arm's start to the pre-grasp, and the arm goes around it (no link touches it
before the gripper closes); without the seen scene the same move runs into it."""

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from test_motion_planning import Q_GOAL, Q_START

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.plant_assembly import MakeArmControllerPlant
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_planner import Phase
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal
from tests.conftest import own_object_scenario

# A block where the straight path's hand passes (x 0.30-0.45, y -0.06-0.06, z 0.255-0.66: the
# planner test's BLOCK, narrower, so that the seen surface and the occupied depth behind it leave
# the grasp posture free), part of the object's fixed base; a small flap on a hinge is its part.
BLOCK_CENTRE, BLOCK_SIZE = (0.375, 0.0, 0.4575), (0.15, 0.12, 0.405)
OBJECT_SDF = f"""<?xml version="1.0"?>
<sdf version="1.9"><model name="block_with_flap">
  <link name="base">
    <collision name="block"><pose>{" ".join(map(str, BLOCK_CENTRE))} 0 0 0</pose>
      <geometry><box><size>{" ".join(map(str, BLOCK_SIZE))}</size></box></geometry></collision>
    <visual name="block"><pose>{" ".join(map(str, BLOCK_CENTRE))} 0 0 0</pose>
      <geometry><box><size>{" ".join(map(str, BLOCK_SIZE))}</size></box></geometry></visual>
  </link>
  <link name="flap">
    <pose>0.2 0 0.05 0 0 0</pose>
    <inertial><mass>0.2</mass><inertia><ixx>0.001</ixx><iyy>0.001</iyy><izz>0.001</izz></inertia></inertial>
    <collision name="c"><geometry><box><size>0.05 0.05 0.01</size></box></geometry></collision>
    <visual name="v"><geometry><box><size>0.05 0.05 0.01</size></box></geometry></visual>
  </link>
  <joint name="hinge" type="revolute"><parent>base</parent><child>flap</child>
    <axis><xyz>0 1 0</xyz><limit><lower>0</lower><upper>1.5</upper></limit>
    <dynamics><damping>1.0</damping></dynamics></axis></joint>
</model></sdf>
"""


def _scenario(tmp_path, cloud_obstacles: bool) -> Scenario:
    joint = {"name": "hinge", "type": "revolute", "axis": [0, 1, 0], "origin": [0.2, 0, 0.05]}
    metadata = {
        "joints": [dict(joint, lower=0.0, upper=1.5)],
        "parts": [{"link": "flap", "joint": "hinge", "kind": "lid", "handles": []}],
        "bbox": {"min": [0.175, -0.06, 0.0], "max": [0.45, 0.06, 0.66]},
    }
    scenario = own_object_scenario(tmp_path, "object", OBJECT_SDF, metadata)
    scenario.robot.initial_positions = Q_START.tolist()
    scenario.planner.cloud_obstacles = cloud_obstacles
    scenario.planner.planning_timeout = 5.0
    return scenario


def _grasp_across_the_block() -> WorldGraspProposal:
    """A grasp (in free space) whose pre-grasp posture is Q_GOAL: across the block from Q_START."""
    scenario = Scenario()
    plant = MakeArmControllerPlant(scenario.robot.base_pose)
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, Q_GOAL)
    X_WPregrasp = plant.GetFrameByName("tcp").CalcPoseInWorld(context)
    X_WG = X_WPregrasp @ RigidTransform([0.0, 0.0, scenario.planner.pregrasp_standoff])
    return WorldGraspProposal(X_WG, np.array([0.0, 0.0, -1.0]), 1.0, 1.0, 0, X_WG.translation())


def _move_to_the_grasp(scenario: Scenario):
    """Runs until the gripper starts closing; returns (the planner's plan, whether an arm or
    gripper body touched the object's fixed block on the way)."""
    diagram = MakeEpisodeDiagram(scenario, fixed_proposals=[_grasp_across_the_block()])
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    planner = diagram.GetSubsystemByName("planner")
    monitor = diagram.GetSubsystemByName("monitor")
    t = 0.0
    while t < 15.0:
        t += 0.05
        simulator.AdvanceTo(t)
        plan = planner.GetOutputPort("plan").Eval(planner.GetMyContextFromRoot(context))
        if plan.phase not in (Phase.PERCEIVE, Phase.PREGRASP, Phase.APPROACH):
            break
    record = monitor.GetOutputPort("record").Eval(monitor.GetMyContextFromRoot(context))
    return plan, record.touched_fixed_parts


@pytest.mark.parametrize("cloud_obstacles", [False, True], ids=["straight", "around_the_seen_block"])
def test_the_arm_goes_around_what_the_camera_sees(tmp_path, cloud_obstacles):
    plan, touched = _move_to_the_grasp(_scenario(tmp_path, cloud_obstacles))
    assert plan.proposal_index == 0, (plan.reason, plan.skipped)
    if cloud_obstacles:
        assert plan.pregrasp_path is not None and len(plan.pregrasp_path.get_segment_times()) > 2
        assert not touched  # no link met the block before CLOSE
        assert plan.phase == Phase.CLOSE
    else:
        assert touched  # the straight joint path runs the arm into the block
