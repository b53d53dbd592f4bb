"""The planning world: Drake's SceneGraphCollisionChecker over the robot, floor, support and voxels."""

import numpy as np
import pytest

from aograsp_drake.collision_check import EDGE_STEP, EnvironmentCollisionChecker
from aograsp_drake.perception.occupancy import merge_voxels
from aograsp_drake.planning_world import PlanningWorld
from aograsp_drake.robot_models import PANDA_TUCKED_POSITIONS
from aograsp_drake.scenario import Scenario
from aograsp_drake.station import resolve_scenario_object

# Reaches toward the object: the palm 0.33 m in front of the tucked posture's 0.72 m (x, world).
Q_REACH = np.array([0.0, 0.2, 0.0, -1.6, 0.0, 1.8, 0.785])
Q_TUCKED = np.array(PANDA_TUCKED_POSITIONS)
VOXEL = 0.015


@pytest.fixture(scope="module")
def scene():
    scenario = Scenario()
    object_files = resolve_scenario_object(scenario)
    return scenario, object_files, PlanningWorld(scenario, object_files, env_padding=0.005)


def _body_point_W(world, q, body, p_BQ=(0.0, 0.0, 0.0)):
    plant = world.plant
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, world.full_positions(q))
    return plant.EvalBodyPoseInWorld(context, plant.GetBodyByName(body)) @ np.asarray(p_BQ, float)


def _wall(x0, thickness=2):
    """Voxel centres (on the world grid, as `occupied_voxels` gives) of a wall x0 deep in -x."""
    i0 = int(np.floor(x0 / VOXEL))
    i, j, k = np.meshgrid(
        np.arange(i0 - thickness + 1, i0 + 1), np.arange(-20, 20), np.arange(3, 66), indexing="ij"
    )
    return (np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1) + 0.5) * VOXEL


def test_agrees_with_environment_checker_on_floor_and_support():
    scenario = Scenario()
    object_files = resolve_scenario_object(scenario)
    world = PlanningWorld(scenario, object_files, env_padding=0.0)
    reference = EnvironmentCollisionChecker(scenario, object_files)
    rng = np.random.default_rng(0)
    qs = rng.uniform(world.q_lower, world.q_upper, size=(150, 7))
    free = np.array(world.configs_free(qs))
    expected = np.array([not reference.in_collision(q) for q in qs])
    # Both outcomes occur, so agreement is not trivial.
    assert 0 < free.sum() < len(free)
    np.testing.assert_array_equal(free, expected)


def test_voxel_wall_blocks_a_reach_into_it_and_leaves_the_tucked_posture_free(scene):
    _, _, world = scene
    world.set_obstacle_voxels(np.zeros((0, 3)), VOXEL)
    assert world.config_free(Q_REACH) and world.config_free(Q_TUCKED)
    # The wall stands between the tucked palm (x 0.72) and the reaching palm (x 0.33).
    assert _body_point_W(world, Q_REACH, "robotiq_base")[0] < 0.45 < _body_point_W(world, Q_TUCKED, "tcp")[0]
    world.set_obstacle_voxels(_wall(0.5), VOXEL)
    assert world.num_voxels == len(_wall(0.5)) and world.num_boxes < 5
    assert not world.config_free(Q_REACH)
    assert world.config_free(Q_TUCKED)
    assert not world.edge_free(Q_TUCKED, Q_REACH)
    # Replacing the voxels removes the old ones.
    world.set_obstacle_voxels(_wall(0.1), VOXEL)
    assert world.config_free(Q_REACH)
    assert world.configs_free([Q_REACH, Q_TUCKED]) == [True, True]


def test_fingers_may_touch_voxels_but_not_the_palm(scene):
    _, _, world = scene
    pad_W = _body_point_W(world, Q_REACH, "left_finger", (0.0, 0.004, 0.0))
    world.set_obstacle_voxels(pad_W[None], VOXEL)
    assert world.config_free(Q_REACH)
    palm_W = _body_point_W(world, Q_REACH, "robotiq_base", (0.0, 0.0, 0.0635))
    world.set_obstacle_voxels(palm_W[None], VOXEL)
    assert not world.config_free(Q_REACH)
    link_W = _body_point_W(world, Q_REACH, "panda_link5")
    world.set_obstacle_voxels(link_W[None], VOXEL)
    assert not world.config_free(Q_REACH)


def test_bad_configuration_is_a_one_line_error(scene):
    _, _, world = scene
    with pytest.raises(ValueError, match="finite"):
        world.config_free(np.full(7, np.nan))
    with pytest.raises(ValueError, match="7 arm joint"):
        world.config_free(np.zeros(6))


def test_merged_boxes_cover_exactly_the_voxels():
    rng = np.random.default_rng(1)
    cells = np.unique(rng.integers(0, 8, size=(300, 3)), axis=0)
    centres, sizes = merge_voxels((cells + 0.5) * VOXEL, VOXEL)
    assert len(centres) < len(cells)
    lo = np.round((centres - sizes / 2) / VOXEL).astype(int)
    hi = np.round((centres + sizes / 2) / VOXEL).astype(int)
    covered = np.concatenate(
        [
            np.stack(
                np.meshgrid(*[np.arange(lo_i[a], hi_i[a]) for a in range(3)], indexing="ij"), -1
            ).reshape(-1, 3)
            for lo_i, hi_i in zip(lo, hi)
        ]
    )
    # No cell twice (boxes do not overlap) and exactly the input cells.
    assert len(covered) == len(cells)
    np.testing.assert_array_equal(np.unique(covered, axis=0), cells)


def test_closed_fingers_are_not_a_self_collision():
    from aograsp_drake.gripper_model import MAX_TRAVEL

    scenario = Scenario()
    closed = PlanningWorld(scenario, resolve_scenario_object(scenario), finger_travel=MAX_TRAVEL)
    assert closed.config_free(Q_TUCKED) and closed.config_free(Q_REACH)
    # The fingers really are closed: the pads 1 mm apart.
    left = _body_point_W(closed, Q_REACH, "left_finger")
    right = _body_point_W(closed, Q_REACH, "right_finger")
    assert np.linalg.norm(left - right) < 0.01


def test_fingers_touch_only_voxels_near_the_given_grasp_point(scene):
    _, _, world = scene
    pad_W = _body_point_W(world, Q_REACH, "left_finger", (0.0, 0.004, 0.0))
    world.set_obstacle_voxels(pad_W[None], VOXEL, p_WGrasp=pad_W + [0.0, 0.0, 0.03])
    assert world.config_free(Q_REACH)
    world.set_obstacle_voxels(pad_W[None], VOXEL, p_WGrasp=pad_W + [0.0, 0.0, 0.2])
    assert not world.config_free(Q_REACH)


def test_fingers_kept_clear_makes_every_voxel_an_obstacle_for_the_fingers_too(scene):
    _, _, world = scene
    pad_W = _body_point_W(world, Q_REACH, "left_finger", (0.0, 0.004, 0.0))
    world.set_obstacle_voxels(pad_W[None], VOXEL)
    assert world.config_free(Q_REACH)
    with world.fingers_kept_clear():
        assert not world.config_free(Q_REACH)
        assert world.config_free(Q_TUCKED)
    assert world.config_free(Q_REACH), "leaving it lets the fingers touch again"
    with pytest.raises(RuntimeError), world.fingers_kept_clear():
        raise RuntimeError("a failed check inside")
    assert world.config_free(Q_REACH)


def test_environment_checker_samples_a_segment_densely(monkeypatch):
    """Five samples of a long joint move skipped whatever lay between them (an arm swinging
    through the support); every joint must move at most EDGE_STEP between checked samples."""
    scenario = Scenario()
    checker = EnvironmentCollisionChecker(scenario, resolve_scenario_object(scenario))
    checked = []
    monkeypatch.setattr(checker, "in_collision", lambda q: checked.append(np.array(q)) or False)
    q_from = np.zeros(7)
    q_to = np.array([1.5, -0.5, 0.3, -2.0, 0.2, 1.0, -0.4])
    assert not checker.path_in_collision(q_from, q_to)
    checked = np.array(checked)
    np.testing.assert_allclose(checked[0], q_from)
    np.testing.assert_allclose(checked[-1], q_to)
    assert np.abs(np.diff(checked, axis=0)).max() <= EDGE_STEP + 1e-12
    assert len(checked) >= 2.0 / EDGE_STEP
