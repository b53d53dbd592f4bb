"""Robot-vs-environment collision checks for planning: the arm and the open gripper against the
known, static scene (floor, the object's support). The object itself is not in it: the robot
knows it only through the point cloud, and grasp orientations already keep the fingers clear of
that cloud.
"""

import numpy as np
from pydrake.multibody.parsing import ModelDirectives, ProcessModelDirectives
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.scenario import Scenario
from aograsp_drake.station import (
    PANDA,
    ObjectModel,
    add_floor,
    add_object_support,
    filter_self_collisions,
    make_parser,
    robot_directives,
)


class EnvironmentCollisionChecker:
    def __init__(self, scenario: Scenario, object_model: ObjectModel | None):
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=0.0), builder)
        ProcessModelDirectives(
            ModelDirectives(directives=robot_directives(scenario.robot)), plant, make_parser(plant)
        )
        add_floor(plant)
        if object_model is not None:
            add_object_support(plant, scenario.object.pose.GetDeterministicValue(), object_model.metadata)
        plant.Finalize()
        filter_self_collisions(plant, scene_graph)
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

    def path_in_collision(self, q_from: np.ndarray, q_to: np.ndarray, samples: int = 5) -> bool:
        """Collision anywhere on the straight joint-space segment (sampled, ends included)."""
        return any(self.in_collision(q_from + s * (q_to - q_from)) for s in np.linspace(0.0, 1.0, samples))
