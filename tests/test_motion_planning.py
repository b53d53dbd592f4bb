"""Joint paths around voxel obstacles (OMPL RRT-Connect over Drake's checker) and their timing."""

import time

import numpy as np
import pytest

from aograsp_drake.motion_planning import (
    DEFAULT_SEARCH_BUDGET,
    GOAL_IN_COLLISION,
    PLANNING_TIMEOUT,
    START_IN_COLLISION,
    JointPath,
    plan_joint_path,
    time_parameterize,
)
from aograsp_drake.planning_world import PlanningWorld
from aograsp_drake.robot_models import PANDA_ACCELERATION_LIMITS, PANDA_VELOCITY_LIMITS
from aograsp_drake.scenario import Scenario
from aograsp_drake.station import resolve_scenario_object

VOXEL = 0.015
# The gripper hanging down 0.31 m to either side of the robot's centre plane (y = -/+0.31):
# the straight joint path swings it through y = 0.
Q_START = np.array([0.5, 0.3, 0.0, -1.5, 0.0, 1.8, 0.785])
Q_GOAL = np.array([-0.5, 0.3, 0.0, -1.5, 0.0, 1.8, 0.785])


def _block(i_range, j_range, k_range):
    i, j, k = np.meshgrid(np.arange(*i_range), np.arange(*j_range), np.arange(*k_range), indexing="ij")
    return (np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1) + 0.5) * VOXEL


# x 0.30-0.45 m, y -0.09-0.09 m, z 0.255-0.66 m: where the straight path's hand passes.
BLOCK = _block((20, 30), (-6, 6), (17, 44))
# The hand inside the block: the voxels cover the palm at this posture.
Q_IN_BLOCK = np.array([0.0, 0.2, 0.0, -1.6, 0.0, 1.8, 0.785])


@pytest.fixture(scope="module")
def world():
    scenario = Scenario()
    world = PlanningWorld(scenario, resolve_scenario_object(scenario), edge_step_size=0.02)
    world.set_obstacle_voxels(BLOCK, VOXEL)
    return world


def test_path_goes_around_a_block_on_the_straight_path(world):
    assert world.config_free(Q_START) and world.config_free(Q_GOAL)
    assert not world.edge_free(Q_START, Q_GOAL)
    path = plan_joint_path(world, Q_START, Q_GOAL, timeout_s=5.0, seed=0)
    assert isinstance(path, JointPath), path
    assert path.method == "rrt_connect" and len(path.waypoints) >= 3
    np.testing.assert_array_equal(path.waypoints[0], Q_START)
    np.testing.assert_array_equal(path.waypoints[-1], Q_GOAL)
    assert all(world.edge_free(a, b) for a, b in zip(path.waypoints[:-1], path.waypoints[1:]))
    assert path.planning_time_s < 5.0


def test_a_query_gives_the_same_path_whatever_was_planned_before(world):
    """An evaluation worker plans scene after scene: a scene's path must not depend on them."""
    first = plan_joint_path(world, Q_START, Q_GOAL, timeout_s=5.0, seed=0)
    plan_joint_path(world, Q_GOAL, Q_START, timeout_s=5.0, seed=3)  # an unrelated query between
    again = plan_joint_path(world, Q_START, Q_GOAL, timeout_s=5.0, seed=0)
    other_seed = plan_joint_path(world, Q_START, Q_GOAL, timeout_s=5.0, seed=1)
    assert all(isinstance(path, JointPath) for path in (first, again, other_seed))
    np.testing.assert_array_equal(first.waypoints, again.waypoints)
    assert first.raw_waypoints == again.raw_waypoints
    assert not np.array_equal(first.waypoints, other_seed.waypoints)


class _LoadedWorld:
    """The test world with every check slowed down, as on a machine busy with other work."""

    def __init__(self, world, delay_s):
        self._world, self._delay_s = world, delay_s

    def __getattr__(self, name):
        return getattr(self._world, name)

    def config_free(self, q):
        time.sleep(self._delay_s)
        return self._world.config_free(q)

    def edge_free(self, q_a, q_b):
        time.sleep(self._delay_s)
        return self._world.edge_free(q_a, q_b)


def test_the_search_stops_on_its_work_not_on_the_clock(world):
    """A rerun on a loaded machine plans the same path: the searches are bounded by checked
    postures, and the clock only caps them."""
    fast = plan_joint_path(world, Q_START, Q_GOAL, timeout_s=60.0, seed=0)
    loaded = plan_joint_path(_LoadedWorld(world, 2e-4), Q_START, Q_GOAL, timeout_s=60.0, seed=0)
    assert isinstance(fast, JointPath) and isinstance(loaded, JointPath)
    assert 0 < fast.search_checks == loaded.search_checks <= DEFAULT_SEARCH_BUDGET
    np.testing.assert_array_equal(fast.waypoints, loaded.waypoints)
    assert loaded.planning_time_s > fast.planning_time_s
    # Too small a budget for one connection is a time-out, however long the clock allows.
    assert plan_joint_path(world, Q_START, Q_GOAL, timeout_s=60.0, search_budget=20) == PLANNING_TIMEOUT
    with pytest.raises(ValueError, match="search_budget must be positive"):
        plan_joint_path(world, Q_START, Q_GOAL, search_budget=0)


def test_free_straight_segment_is_taken_as_is(world):
    q_goal = Q_START + np.array([0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3])
    path = plan_joint_path(world, Q_START, q_goal)
    assert isinstance(path, JointPath) and path.method == "straight"
    np.testing.assert_array_equal(path.waypoints, [Q_START, q_goal])


def test_impossible_queries_return_their_reason(world):
    assert not world.config_free(Q_IN_BLOCK)
    assert plan_joint_path(world, Q_START, Q_IN_BLOCK, timeout_s=0.01) == GOAL_IN_COLLISION
    assert plan_joint_path(world, Q_IN_BLOCK, Q_GOAL, timeout_s=0.01) == START_IN_COLLISION
    # A query that needs the search, given far too little time for even one connection.
    assert plan_joint_path(world, Q_START, Q_GOAL, timeout_s=1e-4) == PLANNING_TIMEOUT


def test_a_start_that_grazes_the_voxels_is_left_by_the_nearest_free_posture(world):
    """The arm at home under an open door's voxels: the camera's scene, not the arm, is wrong."""
    along = [Q_START + s * (Q_GOAL - Q_START) for s in np.linspace(0.0, 0.5, 51)]
    q_grazing = along[int(np.argmin(world.configs_free(along)))]  # the first posture that touches
    assert not world.config_free(q_grazing)
    assert plan_joint_path(world, q_grazing, Q_GOAL, timeout_s=5.0) == START_IN_COLLISION
    path = plan_joint_path(world, q_grazing, Q_GOAL, timeout_s=5.0, start_escape_radius=0.2)
    assert isinstance(path, JointPath), path
    np.testing.assert_array_equal(path.waypoints[0], q_grazing)
    np.testing.assert_array_equal(path.waypoints[-1], Q_GOAL)
    q_escaped = path.waypoints[1]
    assert world.config_free(q_escaped) and np.max(np.abs(q_escaped - q_grazing)) <= 0.2
    assert all(world.edge_free(a, b) for a, b in zip(path.waypoints[1:-1], path.waypoints[2:]))
    # The hand deep inside the block is no graze: no free posture that near.
    assert (
        plan_joint_path(world, Q_IN_BLOCK, Q_GOAL, timeout_s=0.01, start_escape_radius=0.2)
        == START_IN_COLLISION
    )


def test_bad_input_is_a_one_line_error(world):
    with pytest.raises(ValueError, match="q_goal must be finite"):
        plan_joint_path(world, Q_START, np.full(7, np.inf))
    with pytest.raises(ValueError, match=r"q_start\[3\].*outside the joint limits"):
        plan_joint_path(world, np.zeros(7), Q_GOAL)


def test_time_parameterization_respects_limits_and_passes_through_the_waypoints():
    # The last segment is short enough for a triangular profile (never at cruise speed).
    q_last = Q_GOAL + [0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    waypoints = np.array([Q_START, Q_START + [0.4, -0.3, 0.2, 0.5, -1.0, 0.2, 1.5], Q_GOAL, q_last])
    trajectory = time_parameterize(waypoints)
    v_max, a_max = np.array(PANDA_VELOCITY_LIMITS), np.array(PANDA_ACCELERATION_LIMITS)
    t = np.linspace(trajectory.start_time(), trajectory.end_time(), 2001)
    q = np.hstack([trajectory.value(ti) for ti in t])
    qd = np.hstack([trajectory.EvalDerivative(ti, 1) for ti in t])
    qdd = np.hstack([trajectory.EvalDerivative(ti, 2) for ti in t])
    np.testing.assert_allclose(q[:, 0], Q_START, atol=1e-12)
    np.testing.assert_allclose(q[:, -1], q_last, atol=1e-12)
    np.testing.assert_allclose(qd[:, [0, -1]], 0.0, atol=1e-12)
    assert np.all(np.abs(qd) <= v_max[:, None] * (1 + 1e-9))
    assert np.all(np.abs(qdd) <= a_max[:, None] * (1 + 1e-6))
    # Some joint reaches its velocity limit: the profile is not needlessly slow.
    assert np.max(np.abs(qd) / v_max[:, None]) > 0.99
    # Each segment stays on its straight line (the checked edge): q - q0 parallel to q1 - q0.
    for ti, qi in zip(t, q.T):
        distances = [_distance_to_segment(qi, a, b) for a, b in zip(waypoints[:-1], waypoints[1:])]
        assert min(distances) < 1e-9, ti


def _distance_to_segment(q, a, b):
    s = np.clip(np.dot(q - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return np.linalg.norm(q - (a + s * (b - a)))
