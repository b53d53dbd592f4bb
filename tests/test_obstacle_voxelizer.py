"""ObstacleVoxelizer alone with FixValue images, and occupied_voxels on its own (no pydrake)."""

import subprocess
import sys

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I

from aograsp_drake.perception import occupied_voxels
from aograsp_drake.systems.obstacle_voxelizer import ObstacleVoxelizer

WIDTH, HEIGHT = 160, 120
CAMERA_INFO = CameraInfo(width=WIDTH, height=HEIGHT, fov_y=np.pi / 4)
ROBOT, OBJECT = 5, 9
VOXEL, DEPTH, MIN_Z = 0.015, 0.05, 0.01
WALL_X = 1.0
# The camera 0.3 m up, looking along +x at a wall at x = 1: x_C = -y_W, y_C = -z_W, z_C = +x_W.
R_WC = RotationMatrix(np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]))
X_WB = RigidTransform(R_WC, [0.0, 0.0, 0.3])
# Robot pixels: a block in the upper middle of the image.
ROBOT_ROWS, ROBOT_COLS = slice(20, 60), slice(60, 100)


def _images():
    depth = ImageDepth32F(WIDTH, HEIGHT)
    depth.mutable_data[:, :, 0] = WALL_X  # a fronto-parallel wall: constant z-depth
    label = ImageLabel16I(WIDTH, HEIGHT)
    label.mutable_data[:, :, 0] = OBJECT
    label.mutable_data[ROBOT_ROWS, ROBOT_COLS, 0] = ROBOT
    return depth, label


def _pixel_to_world(u, v, z=WALL_X):
    p_C = np.array(
        [
            (u - CAMERA_INFO.center_x()) * z / CAMERA_INFO.focal_x(),
            (v - CAMERA_INFO.center_y()) * z / CAMERA_INFO.focal_y(),
            z,
        ]
    )
    return X_WB @ p_C


@pytest.fixture(scope="module")
def voxels_W():
    system = ObstacleVoxelizer(CAMERA_INFO, [ROBOT], VOXEL, DEPTH, MIN_Z, pixel_stride=2)
    context = system.CreateDefaultContext()
    depth, label = _images()
    system.GetInputPort("depth_image").FixValue(context, depth)
    system.GetInputPort("label_image").FixValue(context, label)
    system.GetInputPort("camera_pose").FixValue(context, X_WB)
    return system.GetOutputPort("voxels_W").Eval(context)


def test_voxels_lie_on_the_wall_and_behind_it_to_the_occupied_depth(voxels_W):
    assert voxels_W.shape[1] == 3 and len(voxels_W) > 100
    # None in front of the surface: every voxel reaches the wall or lies behind it.
    assert np.all(voxels_W[:, 0] + VOXEL / 2 >= WALL_X - 1e-9)
    # None deeper than the occupied depth (plus the voxel the depth ends in).
    assert np.all(voxels_W[:, 0] - VOXEL / 2 <= WALL_X + DEPTH + 1e-9)
    # Along the ray of the pixel at the image centre (within 0.2 deg of +x, so it stays in one
    # cell column) every cell from the wall to wall + depth is occupied.
    p_W = _pixel_to_world(80, 60)
    cells = {tuple(c) for c in np.floor(voxels_W / VOXEL).astype(int)}
    j, k = np.floor(p_W[1:] / VOXEL).astype(int)
    for i in range(int(np.floor(WALL_X / VOXEL)), int(np.floor((WALL_X + 0.99 * DEPTH) / VOXEL)) + 1):
        assert (i, j, k) in cells, i


def test_robot_pixels_give_no_voxels(voxels_W):
    # The robot block's world rectangle on the wall, 2 voxels in from its edges.
    corner_a = _pixel_to_world(ROBOT_COLS.start, ROBOT_ROWS.start)
    corner_b = _pixel_to_world(ROBOT_COLS.stop - 1, ROBOT_ROWS.stop - 1)
    y_lo, y_hi = sorted([corner_a[1], corner_b[1]])
    z_lo, z_hi = sorted([corner_a[2], corner_b[2]])
    margin = 2 * VOXEL
    on_wall = voxels_W[voxels_W[:, 0] < WALL_X + VOXEL]
    inside = (
        (on_wall[:, 1] > y_lo + margin)
        & (on_wall[:, 1] < y_hi - margin)
        & (on_wall[:, 2] > z_lo + margin)
        & (on_wall[:, 2] < z_hi - margin)
    )
    assert z_hi - z_lo > 4 * margin and y_hi - y_lo > 4 * margin
    assert not np.any(inside)
    # ...while the wall around the block is there.
    assert np.any(on_wall[:, 2] > z_hi + margin)


def test_nothing_below_min_z(voxels_W):
    # The wall itself reaches below the floor in this image...
    assert _pixel_to_world(80, HEIGHT - 1)[2] < 0.0
    # ...but no voxel lies wholly below min_z.
    assert np.all(voxels_W[:, 2] + VOXEL / 2 > MIN_Z)


def test_occupied_voxels_drops_non_finite_points_and_duplicates():
    points = np.array([[1.0, 0.0, 0.5], [1.001, 0.0, 0.5], [np.nan, 0.0, 0.5], [np.inf, 1.0, 1.0]])
    voxels = occupied_voxels(points, np.zeros(3), voxel_size=0.1, occupied_depth=0.0, min_z=0.0)
    np.testing.assert_allclose(voxels, [[1.05, 0.05, 0.55]])
    deep = occupied_voxels(points[:1], np.array([0.0, 0.0, 0.5]), voxel_size=0.1, occupied_depth=0.25)
    np.testing.assert_allclose(deep[:, 0], [1.05, 1.15, 1.25])
    with pytest.raises(ValueError, match="voxel_size"):
        occupied_voxels(points, np.zeros(3), voxel_size=0.0)


def test_occupancy_module_does_not_import_pydrake():
    code = "import sys, aograsp_drake.perception.occupancy; sys.exit('pydrake' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_empty_or_all_robot_image_gives_no_voxels():
    system = ObstacleVoxelizer(CAMERA_INFO, [ROBOT], VOXEL, DEPTH, MIN_Z)
    context = system.CreateDefaultContext()
    depth, label = _images()
    system.GetInputPort("camera_pose").FixValue(context, X_WB)
    system.GetInputPort("label_image").FixValue(context, label)
    empty = ImageDepth32F(WIDTH, HEIGHT)
    empty.mutable_data[:] = np.inf  # nothing within range
    system.GetInputPort("depth_image").FixValue(context, empty)
    assert system.GetOutputPort("voxels_W").Eval(context).shape == (0, 3)
    label.mutable_data[:] = ROBOT
    system.GetInputPort("depth_image").FixValue(context, depth)
    system.GetInputPort("label_image").FixValue(context, label)
    assert system.GetOutputPort("voxels_W").Eval(context).shape == (0, 3)
