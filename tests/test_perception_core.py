"""Tests of the pure numpy perception core (aograsp_drake.perception)."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from aograsp_drake.perception import (
    DepthNoiseConfig,
    PinholeIntrinsics,
    apply_depth_noise,
    depth_to_cloud,
    downsample_to_count,
    estimate_normals,
    extract_segmented_cloud,
    farthest_point_indices,
    flying_pixel_mask,
)
from aograsp_drake.perception.downsample import repetition_indices

HEIGHT, WIDTH = 120, 160
INTRINSICS = PinholeIntrinsics(fx=150.0, fy=140.0, cx=79.5, cy=59.5)
TARGET = 7
BACKGROUND = 32766  # Drake's "empty" label


def box_face_images(rows=slice(30, 90), cols=slice(40, 120), z=0.8, background_depth=np.inf):
    """A fronto-parallel face at depth z with label TARGET, on a background."""
    depth = np.full((HEIGHT, WIDTH), background_depth, dtype=np.float32)
    label = np.full((HEIGHT, WIDTH), BACKGROUND, dtype=np.int16)
    depth[rows, cols] = z
    label[rows, cols] = TARGET
    return depth, label


def brute_force_fps(points, num_samples, start_index=0):
    """Textbook O(n m) farthest-point sampling."""
    selected = [start_index]
    distance = np.linalg.norm(points - points[start_index], axis=1)
    for _ in range(num_samples - 1):
        selected.append(int(np.argmax(distance)))
        distance = np.minimum(distance, np.linalg.norm(points - points[selected[-1]], axis=1))
    return np.array(selected)


# ---------------------------------------------------------------- back-projection


def test_box_face_back_projects_to_the_mask_through_the_intrinsics():
    depth, label = box_face_images(z=0.8)
    cloud = depth_to_cloud(depth, label, INTRINSICS, [TARGET])
    assert cloud.num_target_pixels == 60 * 80
    assert cloud.num_valid_pixels == 60 * 80  # background is inf: no flying pixels
    assert cloud.points_C.dtype == np.float32
    np.testing.assert_allclose(cloud.points_C[:, 2], 0.8, atol=1e-3)
    x, y = cloud.points_C[:, 0], cloud.points_C[:, 1]
    assert x.min() == pytest.approx((40 - 79.5) * 0.8 / 150.0, abs=1e-5)
    assert x.max() == pytest.approx((119 - 79.5) * 0.8 / 150.0, abs=1e-5)
    assert y.min() == pytest.approx((30 - 59.5) * 0.8 / 140.0, abs=1e-5)
    assert y.max() == pytest.approx((89 - 59.5) * 0.8 / 140.0, abs=1e-5)
    # pixel_uv is (column, row) and reproduces each point through the pinhole model.
    u, v = cloud.pixel_uv[:, 0], cloud.pixel_uv[:, 1]
    np.testing.assert_allclose(x, (u - 79.5) * 0.8 / 150.0, atol=1e-6)
    np.testing.assert_allclose(y, (v - 59.5) * 0.8 / 140.0, atol=1e-6)
    assert np.all(label[v, u] == TARGET)


def test_invalid_depth_pixels_are_ignored():
    depth, label = box_face_images(z=0.8)
    depth[40, 50] = np.nan
    depth[41, 60] = np.inf
    depth[42, 70] = -np.inf
    depth[43, 80] = 0.0
    depth[44, 90] = 25.0  # beyond max_depth
    cloud = depth_to_cloud(depth, label, INTRINSICS, [TARGET], max_depth=10.0)
    assert np.all(np.isfinite(cloud.points_C))
    np.testing.assert_allclose(cloud.points_C[:, 2], 0.8, atol=1e-6)
    kept = {tuple(uv) for uv in cloud.pixel_uv.tolist()}
    for u, v in [(50, 40), (60, 41), (70, 42), (80, 43), (90, 44)]:
        assert (u, v) not in kept
    # The invalid pixels' neighbours are no flying pixels: invalid ones are ignored.
    assert cloud.num_valid_pixels == 60 * 80 - 5


def test_labels_select_the_union_of_target_bodies():
    depth, label = box_face_images()
    label[30:60, 40:120] = 9  # upper half belongs to a second body
    only_nine = depth_to_cloud(depth, label, INTRINSICS, [9])
    both = depth_to_cloud(depth, label, INTRINSICS, [TARGET, 9])
    assert only_nine.num_valid_pixels == 30 * 80
    assert both.num_valid_pixels == 60 * 80


def test_flying_pixel_between_two_surfaces_is_removed_and_a_slanted_plane_kept():
    depth = np.full((20, 20), 2.0, dtype=np.float32)
    depth[:, :10] = 1.0
    depth[5, 10] = 1.5  # a mixed pixel half way between foreground and background
    flying = flying_pixel_mask(depth, relative_threshold=0.03)
    assert flying[5, 10]
    # Both sides of the jump lose their one-pixel rim, and the mixed pixel's
    # background neighbours go too (they jump 1.5 -> 2.0); nothing else.
    expected = np.zeros_like(flying)
    expected[:, 9:11] = True
    expected[4:7, 11] = True
    np.testing.assert_array_equal(flying, expected)

    # A plane at 60 deg to the view axis changes depth smoothly: nothing is flying.
    v, u = np.mgrid[0:HEIGHT, 0:WIDTH]
    slanted = (1.0 + 0.003 * u).astype(np.float32)
    assert not flying_pixel_mask(slanted, relative_threshold=0.03).any()


def test_flying_pixel_filter_trims_the_rim_against_a_finite_background():
    depth, label = box_face_images(z=0.8, background_depth=2.0)
    cloud = depth_to_cloud(depth, label, INTRINSICS, [TARGET])
    assert cloud.num_valid_pixels == 58 * 78
    unfiltered = depth_to_cloud(depth, label, INTRINSICS, [TARGET], flying_pixel_threshold=None)
    assert unfiltered.num_valid_pixels == 60 * 80


def test_four_connectivity_keeps_diagonal_only_jumps():
    depth = np.full((5, 5), 1.0, dtype=np.float32)
    depth[0, 0] = 2.0
    assert flying_pixel_mask(depth, connectivity=8)[1, 1]
    assert not flying_pixel_mask(depth, connectivity=4)[1, 1]


# ---------------------------------------------------------------- downsampling


@settings(max_examples=15, deadline=None, derandomize=True)
@given(
    seed=st.integers(0, 2**31 - 1),
    num_points=st.integers(50, 400),
    fraction=st.floats(0.05, 0.9),
)
def test_fps_matches_brute_force(seed, num_points, fraction):
    points = np.random.default_rng(seed).random((num_points, 3)).astype(np.float32)
    num_samples = max(2, int(fraction * num_points))
    indices = farthest_point_indices(points, num_samples)
    # fpsample picks its (deterministic) start itself; from there it must be FPS.
    expected = brute_force_fps(points.astype(np.float64), num_samples, int(indices[0]))
    np.testing.assert_array_equal(indices, expected)
    np.testing.assert_array_equal(farthest_point_indices(points, num_samples), indices)


def test_downsample_gives_exactly_num_points_with_fps_when_there_are_more():
    points = np.random.default_rng(3).random((10000, 3)).astype(np.float32)
    sampled, indices = downsample_to_count(points, 4096)
    assert sampled.shape == (4096, 3)
    assert len(np.unique(indices)) == 4096
    np.testing.assert_array_equal(sampled, points[indices])
    np.testing.assert_array_equal(downsample_to_count(points, 4096)[1], indices)


def test_upsampling_repeats_every_point_evenly_and_deterministically():
    points = np.random.default_rng(4).random((1000, 3))
    sampled, indices = downsample_to_count(points, 4096, np.random.default_rng(11))
    assert sampled.shape == (4096, 3)
    counts = np.bincount(indices, minlength=1000)
    assert set(np.unique(counts)) == {4, 5}  # 4096 = 4 * 1000 + 96
    assert np.count_nonzero(counts == 5) == 96
    same = repetition_indices(1000, 4096, np.random.default_rng(11))
    other = repetition_indices(1000, 4096, np.random.default_rng(12))
    np.testing.assert_array_equal(same, indices)
    assert not np.array_equal(other, indices)


def test_downsample_of_an_empty_cloud_is_empty():
    sampled, indices = downsample_to_count(np.zeros((0, 3)), 4096)
    assert sampled.shape == (0, 3) and indices.shape == (0,)


# ---------------------------------------------------------------- normals


def test_normals_of_a_tilted_plane_match_and_face_the_camera():
    rng = np.random.default_rng(5)
    xy = rng.uniform(-0.2, 0.2, (3000, 2))
    # The plane z = 1 + 0.5 x has normal +-(0.5, 0, -1)/|.|; the camera side is -z.
    points = np.column_stack([xy, 1.0 + 0.5 * xy[:, 0]])
    normals = estimate_normals(points, 20)
    expected = np.array([0.5, 0.0, -1.0]) / np.linalg.norm([0.5, 0.0, -1.0])
    np.testing.assert_allclose(normals @ expected, 1.0, atol=1e-6)
    assert np.all(np.einsum("ij,ij->i", normals, -points) > 0)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)


def test_normals_of_a_sphere_seen_from_outside_point_to_the_camera_side():
    rng = np.random.default_rng(6)
    directions = rng.normal(size=(4000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    front = directions[directions[:, 2] < -0.3]  # the half the camera sees
    center = np.array([0.0, 0.0, 1.5])
    points = center + 0.2 * front
    normals = estimate_normals(points, 20)
    # Outward normals of the visible cap, i.e. the radial direction.
    assert np.median(np.einsum("ij,ij->i", normals, front)) > 0.999


# ---------------------------------------------------------------- noise


def flat_images(z, size=200):
    return np.full((size, size), z, np.float32), np.zeros((size, size), np.int16)


def test_noise_is_deterministic_given_the_seed():
    depth, label = box_face_images(z=1.0, background_depth=3.0)
    config = DepthNoiseConfig.realsense_d435()
    first = apply_depth_noise(depth, label, config, np.random.default_rng(42), 150.0)
    again = apply_depth_noise(depth, label, config, np.random.default_rng(42), 150.0)
    other = apply_depth_noise(depth, label, config, np.random.default_rng(43), 150.0)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    assert not np.array_equal(first, depth)


def test_noise_sigma_grows_with_depth_as_configured():
    config = DepthNoiseConfig(
        enabled=True,
        sigma_base_m=0.002,
        sigma_quadratic_per_m=0.004,
        quantization="none",
        edge_dropout_probability=0.0,
        random_dropout_probability=0.0,
    )
    measured = []
    for z in (0.5, 1.0, 2.0):
        depth, label = flat_images(z)
        noisy = apply_depth_noise(depth, label, config, np.random.default_rng(1), 150.0)
        residual = noisy.astype(np.float64) - z
        assert abs(residual.mean()) < 0.1 * config.sigma(z)  # unbiased
        assert residual.std() == pytest.approx(0.002 + 0.004 * z * z, rel=0.03)
        measured.append(residual.std())
    assert measured[0] < measured[1] < measured[2]


def test_disparity_quantisation_puts_depth_on_the_disparity_lattice():
    config = DepthNoiseConfig(enabled=True, edge_dropout_probability=0.0, random_dropout_probability=0.0)
    depth, label = flat_images(1.5, size=50)
    focal = 600.0
    noisy = apply_depth_noise(depth, label, config, np.random.default_rng(2), focal)
    steps = focal * config.stereo_baseline_m / noisy / config.disparity_step_px
    np.testing.assert_allclose(steps, np.round(steps), atol=1e-3)
    fixed = dataclasses.replace(config, quantization="fixed", fixed_step_m=0.005)
    noisy = apply_depth_noise(depth, label, fixed, np.random.default_rng(2), focal)
    np.testing.assert_allclose(noisy / 0.005, np.round(noisy / 0.005), atol=1e-3)


def test_edge_dropout_only_hits_edges_and_invalid_pixels_stay_invalid():
    depth, label = box_face_images(z=1.0, background_depth=np.inf)
    config = DepthNoiseConfig(
        enabled=True,
        quantization="none",
        sigma_base_m=0.0,
        sigma_quadratic_per_m=0.0,
        edge_dropout_probability=1.0,
        random_dropout_probability=0.0,
    )
    noisy = apply_depth_noise(depth, label, config, np.random.default_rng(0), 150.0)
    dropped = noisy == 0.0
    ring = np.zeros_like(dropped)
    ring[30:90, 40:120] = True
    ring[31:89, 41:119] = False
    np.testing.assert_array_equal(dropped, ring)  # exactly the face's outer ring
    assert np.all(np.isinf(noisy[label == BACKGROUND]))


def test_random_dropout_rate_and_disabled_noise():
    depth, label = flat_images(1.0)
    config = DepthNoiseConfig(
        enabled=True,
        quantization="none",
        random_dropout_probability=0.1,
        edge_dropout_probability=0.0,
    )
    noisy = apply_depth_noise(depth, label, config, np.random.default_rng(0), 150.0)
    assert np.mean(noisy == 0.0) == pytest.approx(0.1, abs=0.01)
    off = apply_depth_noise(depth, label, DepthNoiseConfig(), np.random.default_rng(0), 150.0)
    np.testing.assert_array_equal(off, depth)


def test_bad_noise_config_is_rejected_with_the_field_name():
    with pytest.raises(ValueError, match="quantization"):
        DepthNoiseConfig(enabled=True, quantization="bogus").validate()
    with pytest.raises(ValueError, match="edge_dropout_probability"):
        DepthNoiseConfig(edge_dropout_probability=1.5).validate()


def test_noise_config_nests_in_a_drake_yaml_schema():
    from pydrake.common.yaml import yaml_load_typed

    @dataclasses.dataclass
    class Scenario:
        depth_noise: DepthNoiseConfig = dataclasses.field(default_factory=DepthNoiseConfig)

    scenario = yaml_load_typed(
        schema=Scenario,
        data="depth_noise: {enabled: true, sigma_base_m: 0.003, quantization: fixed}",
    )
    assert scenario.depth_noise == DepthNoiseConfig(enabled=True, sigma_base_m=0.003, quantization="fixed")


# ---------------------------------------------------------------- extract_segmented_cloud


def test_extract_returns_num_points_in_both_frames():
    depth, label = box_face_images(z=0.8)
    R_WC = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    X_WC = np.eye(4)
    X_WC[:3, :3] = R_WC
    X_WC[:3, 3] = [0.3, -0.2, 1.1]
    cloud = extract_segmented_cloud(depth, label, INTRINSICS, [TARGET], X_WC)
    assert cloud.warning is None
    assert cloud.points_C.shape == cloud.normals_W.shape == (4096, 3)
    assert cloud.num_valid_pixels == 60 * 80
    np.testing.assert_allclose(cloud.points_W, cloud.points_C @ R_WC.T + X_WC[:3, 3], atol=1e-6)
    np.testing.assert_allclose(cloud.normals_W, cloud.normals_C @ R_WC.T, atol=1e-6)
    np.testing.assert_allclose(cloud.normals_C, np.tile([0, 0, -1.0], (4096, 1)), atol=1e-5)
    u, v = cloud.pixel_uv.T
    np.testing.assert_allclose(cloud.points_C[:, 0], (u - 79.5) * 0.8 / 150.0, atol=1e-6)


@pytest.mark.parametrize(
    "make_label, message",
    [
        (lambda label: label.fill(BACKGROUND), "no pixels carry the target labels"),
        (
            lambda label: (
                label.__setitem__((slice(30, 90), slice(40, 120)), BACKGROUND)
                or label.__setitem__((slice(50, 52), slice(60, 65)), TARGET)
            ),
            "only 10 valid points",
        ),
    ],
)
def test_empty_or_tiny_segmentation_gives_an_empty_cloud_and_a_warning(make_label, message):
    depth, label = box_face_images()
    make_label(label)
    cloud = extract_segmented_cloud(depth, label, INTRINSICS, [TARGET], np.eye(4))
    assert cloud.is_empty and cloud.points_W.shape == (0, 3) and cloud.pixel_uv.shape == (0, 2)
    assert message in cloud.warning


def test_target_without_valid_depth_gives_an_empty_cloud_and_a_warning():
    depth, label = box_face_images()
    depth[label == TARGET] = np.nan
    cloud = extract_segmented_cloud(depth, label, INTRINSICS, [TARGET], np.eye(4))
    assert cloud.is_empty
    assert cloud.num_target_pixels == 60 * 80
    assert "only 0 valid points" in cloud.warning


def test_extract_with_noise_is_deterministic_and_stays_near_the_face():
    depth, label = box_face_images(z=0.8)
    noise = DepthNoiseConfig.zed2()
    first = extract_segmented_cloud(
        depth, label, INTRINSICS, [TARGET], np.eye(4), noise=noise, rng=np.random.default_rng(8)
    )
    again = extract_segmented_cloud(
        depth, label, INTRINSICS, [TARGET], np.eye(4), noise=noise, rng=np.random.default_rng(8)
    )
    np.testing.assert_array_equal(first.points_C, again.points_C)
    assert first.size == 4096 and first.num_valid_pixels < 60 * 80  # some dropped
    assert np.abs(first.points_C[:, 2] - 0.8).max() < 6 * noise.sigma(0.8) + 0.01


def test_the_core_does_not_import_pydrake():
    import subprocess
    import sys

    code = (
        "import sys, aograsp_drake.perception; sys.exit('pydrake' in sys.modules or 'torch' in sys.modules)"
    )
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0
