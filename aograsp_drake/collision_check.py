"""Robot-vs-environment collision checks for planning: the arm and the open gripper against the
known, static scene (floor, the object's support). The object itself is not in it: the robot
knows it only through the point cloud, and grasp orientations already keep the fingers clear of
that cloud.
"""

import numpy as np
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.objects import ObjectFiles
from aograsp_drake.plant_assembly import (
    PANDA,
    AddPlantContents,
    FilterRobotSelfCollisions,
    PlantContents,
    object_support_box,
)
from aograsp_drake.scenario import Scenario

# rad: the largest joint step between a segment's checked samples; at the Panda's reach (about
# 1 m from the shoulder) a 0.02 rad step moves the hand 2 cm, less than its collision radii.
EDGE_STEP = 0.02


def planning_contents(scenario: Scenario, object_files: ObjectFiles | None) -> PlantContents:
    """The robot and the static scene it knows: the floor and the object's support, not the
    object itself."""
    support = None
    if object_files is not None:
        support = object_support_box(scenario.object.pose.GetDeterministicValue(), object_files.metadata)
    return PlantContents(robot_base_pose=scenario.robot.base_pose, obstacles=[support] if support else [])


class EnvironmentCollisionChecker:
    def __init__(self, scenario: Scenario, object_files: ObjectFiles | None):
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=0.0), builder)
        AddPlantContents(plant, planning_contents(scenario, object_files))
        plant.Finalize()
        FilterRobotSelfCollisions(plant, scene_graph)
        self._diagram = builder.Build()
        self._context = self._diagram.CreateDefaultContext()
        self._plant = plant
        self._plant_context = plant.GetMyMutableContextFromRoot(self._context)
        self._scene_graph = scene_graph
        self._sg_context = scene_graph.GetMyContextFromRoot(self._context)
        self._panda = plant.GetModelInstanceByName(PANDA)

    def in_collision(self, q: np.ndarray) -> bool:
        self._plant.SetPositions(self._plant_context, self._panda, np.asarray(q, float))
        return self._scene_graph.get_query_output_port().Eval(self._sg_context).HasCollisions()

    def path_in_collision(self, q_from: np.ndarray, q_to: np.ndarray, max_step: float = EDGE_STEP) -> bool:
        """Collision anywhere on the straight joint-space segment, sampled so that no joint moves
        more than `max_step` (rad) between samples (ends included)."""
        q_from, q_to = np.asarray(q_from, float), np.asarray(q_to, float)
        samples = max(2, int(np.ceil(np.max(np.abs(q_to - q_from)) / max_step)) + 1)
        return any(self.in_collision(q_from + s * (q_to - q_from)) for s in np.linspace(0.0, 1.0, samples))
