"""The planner's collision world: the robot, the static scene it knows, and what the camera saw.

A planning-only model built by `pydrake.planning.RobotDiagramBuilder` and filled by the same
`plant_assembly.AddPlantContents` as the station (robot, mounted gripper, floor, the object's
support), checked by Drake's `SceneGraphCollisionChecker` (config and dense edge checks,
padding, parallel contexts). The perceived scene enters as boxes on two bodies welded to the
world (`set_obstacle_voxels`, e.g. from `perception.occupied_voxels`), replaced per view.

The finger bodies may touch the voxels (all of them, or those near a given grasp point): the
pads are meant to touch the part being grasped, and the voxels of that part lie exactly where
they close. Inside `fingers_kept_clear` they may not (the move to the pre-grasp, which should
touch nothing). The palm (`robotiq_base`) and every arm link must stay clear of every voxel.
Configurations are the arm's 7 joint angles; the fingers stay at `finger_travel` (0 = fully
open, the posture the arm moves and approaches in).
"""

from __future__ import annotations

import contextlib
import logging

import numpy as np
from pydrake.geometry import Box, ProximityProperties
from pydrake.math import RigidTransform
from pydrake.multibody.tree import SpatialInertia
from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker

from aograsp_drake import gripper_model
from aograsp_drake.collision_check import planning_contents
from aograsp_drake.objects import ObjectFiles
from aograsp_drake.perception.occupancy import merge_voxels
from aograsp_drake.plant_assembly import GRIPPER, PANDA, AddPlantContents, FilterRobotSelfCollisions
from aograsp_drake.scenario import Scenario

VOXEL_BODY = "obstacle_voxels"
# The voxels the fingers may touch (all of them, or those near the grasp point).
TOUCHABLE_VOXEL_BODY = "touchable_voxels"
NUM_ARM_JOINTS = 7


class PlanningWorld:
    """Collision checks of the Panda + Robotiq against the floor, the support and voxels."""

    def __init__(
        self,
        scenario: Scenario,
        object_files: ObjectFiles | None,
        edge_step_size: float = 0.02,
        env_padding: float = 0.005,
        finger_travel: float = 0.0,
    ):
        if not edge_step_size > 0:
            raise ValueError(f"edge_step_size must be positive, got {edge_step_size}")
        if not env_padding >= 0:
            raise ValueError(f"env_padding must be >= 0, got {env_padding}")
        self._contents = planning_contents(scenario, object_files)
        self._edge_step_size = float(edge_step_size)
        self._env_padding = float(env_padding)
        self._finger_travel = float(finger_travel)
        self._num_voxels = 0
        self._build({})

    def _build(self, boxes: dict[str, tuple[np.ndarray, np.ndarray]]) -> None:
        """The model and its checker, the obstacle boxes registered on the voxel body.

        Rebuilt per set of voxels rather than edited with the checker's
        AddCollisionShapeToBody / RemoveAllAddedCollisionShapes: measured on a rendered view of
        the default scene (11035 voxels -> 214 boxes), adding the boxes to a built checker took
        1.2 s, rebuilding the model with them 0.18 s.
        """
        builder = RobotDiagramBuilder(time_step=0.0)
        plant = builder.plant()
        instances = AddPlantContents(plant, self._contents)
        # Their own model instance keeps the voxels out of the robot's instances: environment.
        voxel_instance = plant.AddModelInstance(VOXEL_BODY)
        properties = ProximityProperties()
        voxel_bodies = {}
        for name in (VOXEL_BODY, TOUCHABLE_VOXEL_BODY):
            body = plant.AddRigidBody(name, voxel_instance, SpatialInertia.Zero())
            plant.WeldFrames(plant.world_frame(), body.body_frame(), RigidTransform())
            centres_W, sizes = boxes.get(name, (np.zeros((0, 3)), np.zeros((0, 3))))
            for i, (p_WB, size) in enumerate(zip(centres_W, sizes)):
                plant.RegisterCollisionGeometry(
                    body, RigidTransform(p_WB), Box(*size), f"{name}_{i}", properties
                )
            voxel_bodies[name] = body
        plant.Finalize()
        # The same self-collision filters as every other plant: overlapping arm spheres,
        # the gripper with itself (closed fingers), the coupling inside link7's sphere.
        FilterRobotSelfCollisions(plant, builder.scene_graph())
        self._diagram = builder.Build()
        self._plant = plant
        panda, gripper = instances[PANDA], instances[GRIPPER]
        # Drake logs its context allocation at INFO on every build: once per view here.
        drake_logger = logging.getLogger("drake")
        level = drake_logger.level
        drake_logger.setLevel(max(level, logging.WARNING))
        try:
            self._checker = SceneGraphCollisionChecker(
                model=self._diagram,
                robot_model_instances=[panda, gripper],
                edge_step_size=self._edge_step_size,
                env_collision_padding=self._env_padding,
                self_collision_padding=0.0,
            )
        finally:
            drake_logger.setLevel(level)
        self._finger_bodies = [plant.GetBodyByName(name, gripper) for name in gripper_model.FINGER_BODIES]
        self._touchable_body = voxel_bodies[TOUCHABLE_VOXEL_BODY]
        self._set_fingers_may_touch(True)
        self._num_boxes = sum(len(centres) for centres, _ in boxes.values())
        # Full plant positions are the arm's 7 angles then the two finger travels.
        lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        arm_start = plant.GetJointByName("panda_joint1", panda).position_start()
        if arm_start != 0 or plant.num_positions() != NUM_ARM_JOINTS + 2:
            raise RuntimeError(f"unexpected planning plant layout: {plant.num_positions()} positions")
        self._q_lower = lower[:NUM_ARM_JOINTS].copy()
        self._q_upper = upper[:NUM_ARM_JOINTS].copy()
        self._q_fingers = np.zeros(plant.num_positions() - NUM_ARM_JOINTS)
        for name in (gripper_model.LEFT_FINGER_JOINT, gripper_model.RIGHT_FINGER_JOINT):
            joint = plant.GetJointByName(name, gripper)
            self._q_fingers[joint.position_start() - NUM_ARM_JOINTS] = self._finger_travel

    @property
    def q_lower(self) -> np.ndarray:
        return self._q_lower.copy()

    @property
    def q_upper(self) -> np.ndarray:
        return self._q_upper.copy()

    @property
    def edge_step_size(self) -> float:
        return self._checker.edge_step_size()

    @property
    def num_voxels(self) -> int:
        return self._num_voxels

    @property
    def num_boxes(self) -> int:
        """How many boxes the voxels became in the checker."""
        return self._num_boxes

    @property
    def plant(self):
        """The planning plant (for forward kinematics in the checker's frames)."""
        return self._plant

    @property
    def checker(self) -> SceneGraphCollisionChecker:
        return self._checker

    def full_positions(self, q: np.ndarray) -> np.ndarray:
        """The plant's positions for arm angles `q`, the fingers at their planning travel."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (NUM_ARM_JOINTS,):
            raise ValueError(f"q must have {NUM_ARM_JOINTS} arm joint angles, got shape {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"q must be finite, got {q}")
        return np.concatenate([q, self._q_fingers])

    def set_obstacle_voxels(
        self,
        voxels_W: np.ndarray,
        voxel_size: float,
        p_WGrasp: np.ndarray | None = None,
        touch_radius: float = 0.05,
    ) -> None:
        """Replaces the obstacles by the cubes of `voxel_size` centred at `voxels_W` (M, 3),
        cells of the grid with a corner at the world origin (as `occupied_voxels` gives them;
        other centres snap to the nearest cell).

        The fingers may touch every voxel, or with `p_WGrasp` only those whose centre lies
        within `touch_radius` of it (the part being grasped); the palm and the arm touch none.

        The cubes enter the model merged into fewer boxes of exactly the same volume
        (`perception.merge_voxels`): Drake's cost grows faster than linearly in the number of
        shapes (measured: 2000 cubes take 7 s to build, and config checks run 15x slower than
        with 400), while a wall of cubes is one box. The model and checker are rebuilt (see
        `_build`), so `plant` and `checker` are new objects afterwards.
        """
        voxels_W = np.asarray(voxels_W, dtype=float).reshape(-1, 3)
        if voxels_W.size and not (voxel_size > 0 and np.isfinite(voxel_size)):
            raise ValueError(f"voxel_size must be positive, got {voxel_size}")
        if not np.all(np.isfinite(voxels_W)):
            raise ValueError("voxels_W must be finite")
        if voxels_W.size:
            cells = np.unique(np.round(voxels_W / voxel_size - 0.5).astype(np.int64), axis=0)
            voxels_W = (cells + 0.5) * voxel_size
        touchable = np.ones(len(voxels_W), dtype=bool)
        if p_WGrasp is not None:
            p_WGrasp = np.asarray(p_WGrasp, dtype=float).reshape(3)
            if not np.all(np.isfinite(p_WGrasp)):
                raise ValueError(f"p_WGrasp must be finite, got {p_WGrasp}")
            touchable = np.linalg.norm(voxels_W - p_WGrasp, axis=1) <= touch_radius
        boxes = {
            name: merge_voxels(voxels_W[mask], voxel_size)
            for name, mask in ((TOUCHABLE_VOXEL_BODY, touchable), (VOXEL_BODY, ~touchable))
            if mask.any()
        }
        self._build(boxes)
        self._num_voxels = len(voxels_W)

    def _set_fingers_may_touch(self, may_touch: bool) -> None:
        for finger in self._finger_bodies:
            self._checker.SetCollisionFilteredBetween(finger, self._touchable_body, may_touch)

    @contextlib.contextmanager
    def fingers_kept_clear(self):
        """Checks inside it keep the fingers, too, clear of every voxel: the checker's filter,
        not a rebuild (the grasp point differs per candidate, the model is built once per view)."""
        self._set_fingers_may_touch(False)
        try:
            yield self
        finally:
            self._set_fingers_may_touch(True)

    def config_free(self, q: np.ndarray) -> bool:
        return bool(self._checker.CheckConfigCollisionFree(self.full_positions(q)))

    def configs_free(self, qs) -> list[bool]:
        full = [self.full_positions(q) for q in qs]
        return [bool(free) for free in self._checker.CheckConfigsCollisionFree(full)]

    def edge_free(self, q0: np.ndarray, q1: np.ndarray) -> bool:
        """The straight joint-space segment, checked every `edge_step_size` (ends included)."""
        return bool(self._checker.CheckEdgeCollisionFree(self.full_positions(q0), self.full_positions(q1)))

    def within_limits(self, q: np.ndarray) -> bool:
        q = np.asarray(q, dtype=float)
        return bool(np.all(q >= self._q_lower) and np.all(q <= self._q_upper))
