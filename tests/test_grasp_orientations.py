"""Geometric grasp orientations on synthetic partial clouds (numpy only, no pydrake)."""

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from aograsp_drake import gripper_geometry as gg
from aograsp_drake.grasping import synthetic
from aograsp_drake.grasping.orientations import (
    APPROACH_NORMAL,
    OrientationParams,
    compute_grasp_orientations,
)

BAR_LENGTH = 0.14  # synthetic.door_with_bar_handle's default


def _angle_to_axis_deg(directions, axis):
    """Unsigned angle (deg) between each row of directions and axis."""
    cosine = np.abs(directions @ axis) / np.linalg.norm(directions, axis=1)
    return np.degrees(np.arccos(np.clip(cosine, 0.0, 1.0)))


def _perturbed_normals(rng, normals, sigma_deg):
    noisy = normals + rng.normal(0.0, np.deg2rad(sigma_deg) / np.sqrt(2.0), normals.shape)
    return noisy / np.linalg.norm(noisy, axis=1, keepdims=True)


def _bar_candidates(cloud, end_clearance=0.01):
    along = (cloud.points_C - cloud.truth["bar_center_C"]) @ cloud.truth["bar_axis_C"]
    return np.flatnonzero((cloud.labels == synthetic.BAR) & (np.abs(along) < BAR_LENGTH / 2 - end_clearance))


def _points_O(cloud):
    X_OC = np.linalg.inv(cloud.truth["X_CO"])
    return cloud.points_C @ X_OC[:3, :3].T + X_OC[:3, 3]


def _edge_candidates(cloud, face, corner_clearance=0.03, face_height=0.4):
    """Side-face points, or front-face points within 6 mm of the edge, away from the corners."""
    p_O = _points_O(cloud)
    away_from_corners = np.abs(p_O[:, 1]) < face_height / 2 - corner_clearance
    if face == "side":
        chosen = cloud.labels == synthetic.SIDE_FACE
    else:
        chosen = (cloud.labels == synthetic.FRONT_FACE) & (p_O[:, 0] > -0.006)
    return np.flatnonzero(chosen & away_from_corners)


@pytest.fixture(scope="module", params=[False, True], ids=["horizontal_bar", "vertical_bar"])
def bar_scene(request):
    return synthetic.door_with_bar_handle(np.random.default_rng(1), vertical=request.param)


@pytest.fixture(scope="module")
def edge_scene():
    return synthetic.door_edge_slab(np.random.default_rng(2))


def test_bar_closing_axis_is_across_the_bar(bar_scene):
    candidates = _bar_candidates(bar_scene)
    assert len(candidates) > 40
    grasps = compute_grasp_orientations(bar_scene.points_C, bar_scene.normals_C, candidates)
    # Across the bar = perpendicular to its axis.
    off_perpendicular = 90.0 - _angle_to_axis_deg(grasps.closing_axis_C, bar_scene.truth["bar_axis_C"])
    assert off_perpendicular.max() < 10.0
    assert np.median(off_perpendicular) < 4.0
    # The bar is 24 mm thick: that is the width the fingers close on.
    assert np.median(grasps.width) == pytest.approx(2 * 0.012, abs=0.004)
    assert grasps.quality.min() > 0.5


@pytest.mark.parametrize("vertical", [False, True])
def test_bar_closing_axis_with_sensor_noise(vertical):
    rng = np.random.default_rng(3)
    noisy = synthetic.door_with_bar_handle(rng, vertical=vertical, position_noise=0.001)
    normals_C = _perturbed_normals(rng, noisy.normals_C, sigma_deg=8.0)
    grasps = compute_grasp_orientations(noisy.points_C, normals_C, _bar_candidates(noisy))
    off_perpendicular = 90.0 - _angle_to_axis_deg(grasps.closing_axis_C, noisy.truth["bar_axis_C"])
    assert np.mean(off_perpendicular < 10.0) > 0.9
    assert np.median(off_perpendicular) < 4.0


@pytest.mark.parametrize("face", ["side", "front"])
def test_door_edge_closing_axis_is_across_the_thickness(edge_scene, face):
    candidates = _edge_candidates(edge_scene, face)
    assert len(candidates) > 20
    grasps = compute_grasp_orientations(edge_scene.points_C, edge_scene.normals_C, candidates)
    off_thickness = _angle_to_axis_deg(grasps.closing_axis_C, edge_scene.truth["thickness_axis_C"])
    assert off_thickness.max() < 10.0
    # Along the door plane, into the edge: the approach is perpendicular to the thickness.
    assert np.all(_angle_to_axis_deg(grasps.approach_C, edge_scene.truth["thickness_axis_C"]) > 80.0)
    assert np.median(grasps.width) == pytest.approx(0.02, abs=0.004)
    assert grasps.quality.min() > 0.5


def test_door_edge_with_sensor_noise():
    rng = np.random.default_rng(4)
    cloud = synthetic.door_edge_slab(rng, position_noise=0.001)
    normals_C = _perturbed_normals(rng, cloud.normals_C, sigma_deg=8.0)
    grasps = compute_grasp_orientations(cloud.points_C, normals_C, _edge_candidates(cloud, "side"))
    off_thickness = _angle_to_axis_deg(grasps.closing_axis_C, cloud.truth["thickness_axis_C"])
    assert np.mean(off_thickness < 10.0) > 0.85
    assert np.median(off_thickness) < 6.0


def test_rotations_are_proper_and_approach_goes_into_the_surface(bar_scene):
    grasps = compute_grasp_orientations(
        bar_scene.points_C, bar_scene.normals_C, np.arange(0, len(bar_scene.points_C), 11)
    )
    R = grasps.R_CG
    np.testing.assert_allclose(
        np.einsum("kji,kjl->kil", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-9
    )
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-9)
    normals_C = bar_scene.normals_C[grasps.candidate_indices]
    # Never out of the surface (the 90-degree edge approach runs along it).
    assert np.all(np.einsum("kd,kd->k", grasps.approach_C, normals_C) < 1e-6)
    # On the bar's front (seen head-on) the plain normal approach pushes straight in.
    bar_front = (
        (bar_scene.labels[grasps.candidate_indices] == synthetic.BAR)
        & (normals_C[:, 2] < -0.9)
        & (grasps.approach_kind == APPROACH_NORMAL)
    )
    assert bar_front.sum() >= 3
    assert np.all(np.einsum("kd,kd->k", grasps.approach_C[bar_front], normals_C[bar_front]) < -0.8)


def test_chosen_grasps_leave_the_fingers_and_palm_clear(bar_scene):
    """Independent check in G: no cloud point inside a finger or the palm housing."""
    candidates = _bar_candidates(bar_scene)
    grasps = compute_grasp_orientations(bar_scene.points_C, bar_scene.normals_C, candidates)
    points_G = np.einsum(
        "kji,knj->kni", grasps.R_CG, bar_scene.points_C[None, :, :] - grasps.p_CG[:, None, :]
    )
    x, y, z = np.abs(points_G[..., 0]), np.abs(points_G[..., 1]), points_G[..., 2]
    finger_half_width = max(gg.PAD_SIZE[0], gg.FINGER_SIZE[0]) / 2
    pad_face = gg.MAX_OPENING / 2
    finger_outer = pad_face + gg.PAD_SIZE[1] + gg.FINGER_SIZE[1]
    fingertip = gg.FINGER_Z_CENTER + gg.FINGER_SIZE[2] / 2
    in_finger = (
        (x <= finger_half_width)
        & (y >= pad_face)
        & (y <= finger_outer)
        & (z >= gg.PALM_FACE_Z)
        & (z <= fingertip)
    )
    in_housing = (
        (x <= gg.HOUSING_SIZE[0] / 2)
        & (y <= gg.HOUSING_SIZE[1] / 2)
        & (z < gg.PALM_FACE_Z)
        & (z >= gg.PALM_FACE_Z - gg.HOUSING_SIZE[2])
    )
    assert not in_finger.any()
    assert not in_housing.any()
    assert np.all(grasps.collisions == 0)
    # Something to hold: bar points between the pads at pad depth.
    between_pads = (x <= gg.PAD_SIZE[0] / 2) & (y < pad_face) & (np.abs(z) <= gg.PAD_SIZE[2] / 2)
    assert np.all(between_pads.sum(axis=1) >= 2)


def test_flat_middle_of_a_door_has_no_clear_grasp(bar_scene):
    offset = bar_scene.points_C[:, :2] - bar_scene.truth["bar_center_C"][:2]
    # Door points at least 8 cm from the handle and from the plate's free border.
    door_middle = np.flatnonzero(
        (bar_scene.labels == synthetic.DOOR)
        & (np.abs(offset).max(axis=1) > 0.08)
        & (np.abs(offset).max(axis=1) < 0.12)
    )[::3]
    assert len(door_middle) > 50
    grasps = compute_grasp_orientations(bar_scene.points_C, bar_scene.normals_C, door_middle)
    assert np.mean(grasps.quality < 0.05) > 0.95


def test_tcp_sits_at_the_grasp_point_pushed_in_by_the_depth(bar_scene):
    candidates = _bar_candidates(bar_scene)[:20]
    params = OrientationParams(grasp_depth=0.01, center_between_pads=False)
    grasps = compute_grasp_orientations(bar_scene.points_C, bar_scene.normals_C, candidates, params)
    np.testing.assert_allclose(
        grasps.p_CG, bar_scene.points_C[candidates] + 0.01 * grasps.approach_C, atol=1e-12
    )
    # Centring moves the TCP only along the closing axis, by at most max_center_shift.
    centred = compute_grasp_orientations(
        bar_scene.points_C, bar_scene.normals_C, candidates, OrientationParams(grasp_depth=0.01)
    )
    shift_C = centred.p_CG - (bar_scene.points_C[candidates] + 0.01 * centred.approach_C)
    shift_along_y = np.einsum("kd,kd->k", shift_C, centred.closing_axis_C)
    np.testing.assert_allclose(shift_C, shift_along_y[:, None] * centred.closing_axis_C, atol=1e-9)
    assert np.all(np.abs(shift_along_y) <= OrientationParams().max_center_shift + 1e-9)


def test_empty_and_tiny_clouds_do_not_raise():
    empty = compute_grasp_orientations(np.zeros((0, 3)), np.zeros((0, 3)))
    assert len(empty) == 0 and empty.R_CG.shape == (0, 3, 3)
    no_candidates = compute_grasp_orientations(np.ones((5, 3)), -np.ones((5, 3)), [])
    assert len(no_candidates) == 0
    for n in (1, 2, 3):
        points_C = np.column_stack([0.01 * np.arange(n), np.zeros(n), np.full(n, 0.8)])
        grasps = compute_grasp_orientations(points_C, np.tile([0.0, 0.0, -1.0], (n, 1)))
        assert len(grasps) == n
        assert np.all(np.isfinite(grasps.R_CG)) and np.all(np.isfinite(grasps.p_CG))
        np.testing.assert_allclose(np.linalg.det(grasps.R_CG), 1.0, atol=1e-9)
        assert np.all((grasps.quality >= 0.0) & (grasps.quality <= 1.0))


def test_bad_inputs_are_rejected_or_contained():
    points_C = np.array([[0.0, 0.0, 0.8], [np.nan, 0.0, 0.8], [0.01, 0.0, 0.8]])
    normals_C = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 0.0]])
    grasps = compute_grasp_orientations(points_C, normals_C)
    assert grasps.quality[1] == 0.0  # no grasp at a NaN point
    assert np.all(np.isfinite(grasps.R_CG))
    # The first normal points away from the camera: it is flipped, so the approach is +z_C.
    assert grasps.approach_C[0] @ np.array([0.0, 0.0, 1.0]) > 0.0
    with pytest.raises(ValueError):
        compute_grasp_orientations(points_C, normals_C[:2])
    with pytest.raises(IndexError):
        compute_grasp_orientations(points_C, normals_C, [3])
    with pytest.raises(ValueError):
        OrientationParams(approach_tilts_deg=[], approach_tilt_priors=[], camera_approach_prior=0.0)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), n_points=st.integers(1, 60), spread=st.floats(0.005, 0.3))
@example(seed=2343, n_points=60, spread=0.0625)  # once gave columns of norm 1 - 1e-7 (float32 basis)
def test_random_clouds_give_proper_frames(seed, n_points, spread):
    rng = np.random.default_rng(seed)
    points_C = rng.normal(0.0, spread, (n_points, 3)) + np.array([0.0, 0.0, 0.9])
    normals_C = rng.normal(size=(n_points, 3))
    grasps = compute_grasp_orientations(points_C, normals_C)
    R = grasps.R_CG
    np.testing.assert_allclose(
        np.einsum("kji,kjl->kil", R, R), np.broadcast_to(np.eye(3), R.shape), atol=1e-9
    )
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-9)
    assert np.all((grasps.quality >= 0.0) & (grasps.quality <= 1.0))
    assert np.all((grasps.width >= 0.0) & (grasps.width < gg.MAX_OPENING))
