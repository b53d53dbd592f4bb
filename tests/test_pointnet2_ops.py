"""The sampling/grouping operators against brute-force NumPy transcriptions of the kernels' rules."""

from unittest import mock

import numpy as np
import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aograsp_drake.learning import pointnet2_kernels as kernels
from aograsp_drake.learning import pointnet2_ops as ops

# The implementation fixture only flips a flag, so reusing it across hypothesis examples is safe.
SETTINGS = settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)


pytestmark = pytest.mark.usefixtures("single_torch_thread", "implementation")


@pytest.fixture(params=["compiled", "numpy"], autouse=True)
def implementation(request):
    """Every test runs on both implementations of the rules: the compiled loops and NumPy."""
    if request.param == "compiled" and not kernels.AVAILABLE:
        pytest.skip("Numba is not installed: only the NumPy implementation runs")
    with mock.patch.object(kernels, "AVAILABLE", request.param == "compiled"):
        yield request.param


def squared_distances_reference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """float32 ((dx·dx + dy·dy) + dz·dz), a (m, 3), b (n, 3) -> (m, n)."""
    diff = a[:, None, :] - b[None, :, :]
    return diff[..., 0] * diff[..., 0] + diff[..., 1] * diff[..., 1] + diff[..., 2] * diff[..., 2]


def fps_reference(points: np.ndarray, npoint: int) -> np.ndarray:
    """The CUDA kernel's loop, one step at a time."""
    temp = np.full(len(points), 1e10, dtype=np.float32)
    chosen = [0]
    for _ in range(1, npoint):
        temp = np.minimum(temp, squared_distances_reference(points[chosen[-1]][None], points)[0])
        chosen.append(int(np.argmax(temp)))
    return np.array(chosen[:npoint], dtype=np.int64)


def ball_query_reference(points: np.ndarray, centres: np.ndarray, radius: float, nsample: int) -> np.ndarray:
    radius_sq = np.float32(radius) * np.float32(radius)
    result = np.zeros((len(centres), nsample), dtype=np.int64)
    for i, row in enumerate(squared_distances_reference(centres, points)):
        hits = np.flatnonzero(row < radius_sq)[:nsample]
        if len(hits):
            result[i] = hits[0]
            result[i, : len(hits)] = hits
    return result


def three_nn_reference(unknown: np.ndarray, known: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    sq = squared_distances_reference(unknown, known)
    idx = np.argsort(sq, axis=1, kind="stable")[:, :3]
    return np.sqrt(np.take_along_axis(sq, idx, axis=1)), idx


@st.composite
def clouds(draw, min_points=1, max_points=120):
    """float32 clouds; half of them on a coarse grid, so exact ties and duplicates are common."""
    n = draw(st.integers(min_points, max_points))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    if draw(st.booleans()):
        return (rng.integers(-3, 4, size=(n, 3)) * 0.1).astype(np.float32)
    return rng.uniform(-1.0, 1.0, size=(n, 3)).astype(np.float32)


@SETTINGS
@given(points=clouds(), npoint=st.integers(1, 80), candidates=st.sampled_from([2, 3, 7, 256]))
def test_fps_matches_reference(points, npoint, candidates):
    # Few candidates force many refreshes and boundary ties in the candidate logic.
    with mock.patch.object(ops, "_FPS_CANDIDATES", candidates):
        chosen = ops.farthest_point_sample(torch.from_numpy(points)[None], npoint)
    assert chosen.dtype == torch.int64 and chosen.shape == (1, npoint)
    np.testing.assert_array_equal(chosen[0].numpy(), fps_reference(points, npoint))


def test_fps_full_size_cloud_and_batch():
    rng = np.random.default_rng(7)
    batch = rng.normal(scale=0.3, size=(2, 4096, 3)).astype(np.float32)
    chosen = ops.farthest_point_sample(torch.from_numpy(batch), 1024).numpy()
    for cloud, indices in zip(batch, chosen):
        np.testing.assert_array_equal(indices, fps_reference(cloud, 1024))
    assert chosen[0, 0] == 0 and len(set(chosen[0])) == 1024


def test_fps_full_size_grid_cloud_with_ties_and_duplicates():
    # 1331 distinct grid positions for 4096 points: exact ties at every step across the spatial
    # buckets of the compiled sampler, and picks beyond the distinct points (all repeats).
    points = (np.random.default_rng(8).integers(-5, 6, size=(4096, 3)) * 0.1).astype(np.float32)
    chosen = ops.farthest_point_sample(torch.from_numpy(points)[None], 1500)[0].numpy()
    np.testing.assert_array_equal(chosen, fps_reference(points, 1500))


@SETTINGS
@given(
    points=clouds(),
    centres=clouds(max_points=30),
    radius=st.sampled_from([0.05, 0.1, 0.2, 0.35, 3.0]),
    nsample=st.integers(1, 12),
    chunk=st.sampled_from([16, 1 << 18]),
)
def test_ball_query_matches_reference(points, centres, radius, nsample, chunk):
    # Grid clouds put many points exactly on the sphere (d² == r² in float32): they must be out.
    with mock.patch.object(ops, "_CHUNK_ELEMENTS", chunk):
        idx = ops.ball_query(torch.from_numpy(points)[None], torch.from_numpy(centres)[None], radius, nsample)
    np.testing.assert_array_equal(idx[0].numpy(), ball_query_reference(points, centres, radius, nsample))


def test_ball_query_batched_and_centre_without_hits():
    rng = np.random.default_rng(3)
    points = rng.uniform(-0.5, 0.5, size=(2, 300, 3)).astype(np.float32)
    centres = np.concatenate([points[:, :20], np.full((2, 1, 3), 10.0, np.float32)], axis=1)
    idx = ops.ball_query(torch.from_numpy(points), torch.from_numpy(centres), 0.2, 16).numpy()
    for b in range(2):
        np.testing.assert_array_equal(idx[b], ball_query_reference(points[b], centres[b], 0.2, 16))
    assert (idx[:, -1] == 0).all()  # the kernel's zero fill


@SETTINGS
@given(unknown=clouds(), known=clouds(min_points=3, max_points=60), chunk=st.sampled_from([16, 1 << 18]))
def test_three_nn_and_interpolation_match_brute_force(unknown, known, chunk):
    with mock.patch.object(ops, "_CHUNK_ELEMENTS", chunk):
        dist, idx = ops.three_nn(torch.from_numpy(unknown)[None], torch.from_numpy(known)[None])
    expected_dist, expected_idx = three_nn_reference(unknown, known)
    np.testing.assert_allclose(dist[0].numpy(), expected_dist, rtol=1e-6, atol=1e-7)
    # Equal distances are interchangeable; otherwise the neighbours must be exactly the same.
    np.testing.assert_allclose(
        np.sqrt(squared_distances_reference(unknown, known))[
            np.arange(len(unknown))[:, None], idx[0].numpy()
        ],
        expected_dist,
        rtol=1e-6,
        atol=1e-7,
    )

    features = np.random.default_rng(0).normal(size=(len(known), 5)).astype(np.float32)
    weight = ops.inverse_distance_weights(dist)
    interpolated = ops.three_interpolate(torch.from_numpy(features)[None], idx, weight)[0].numpy()
    inverse = 1.0 / (expected_dist.astype(np.float64) + 1e-8)
    weights = inverse / inverse.sum(1, keepdims=True)
    expected = np.einsum("nk,nkc->nc", weights, features[expected_idx].astype(np.float64))
    np.testing.assert_allclose(interpolated, expected, rtol=1e-4, atol=1e-5)


def test_three_nn_exact_ties_keep_lowest_index():
    known = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], np.float32)
    _, idx = ops.three_nn(torch.zeros(1, 1, 3), torch.from_numpy(known)[None])
    assert idx[0, 0].tolist() == [0, 1, 2]


def test_three_nn_exact_ties_across_buckets():
    # Enough known points for the compiled search's several spatial buckets, all on a coarse
    # grid: many equidistant neighbours in different buckets, where the lowest index must win.
    rng = np.random.default_rng(12)
    known = (rng.integers(-4, 5, size=(700, 3)) * 0.1).astype(np.float32)
    unknown = (rng.integers(-9, 10, size=(2000, 3)) * 0.05).astype(np.float32)
    dist, idx = ops.three_nn(torch.from_numpy(unknown)[None], torch.from_numpy(known)[None])
    expected_dist, expected_idx = three_nn_reference(unknown, known)
    np.testing.assert_array_equal(idx[0].numpy(), expected_idx)
    # The ties are decided on the indices; a distance may differ in its last bit between CPUs
    # (fused multiply-add or not in the compiled kernel: 1.5e-8 on one 2-core VM).
    np.testing.assert_allclose(dist[0].numpy(), expected_dist, rtol=2e-7, atol=0.0)


def test_gather_rows_batched():
    values = torch.arange(2 * 5 * 3, dtype=torch.float32).view(2, 5, 3)
    idx = torch.tensor([[[4, 0], [1, 1]], [[2, 3], [0, 4]]])
    gathered = ops.gather_rows(values, idx)
    assert gathered.shape == (2, 2, 2, 3)
    for b in range(2):
        torch.testing.assert_close(gathered[b], values[b][idx[b]])


def test_squared_distances_are_exactly_the_reference_formula():
    rng = np.random.default_rng(11)
    a, b = rng.normal(size=(2, 40, 3)).astype(np.float32)
    got = ops.squared_distances(torch.from_numpy(a)[None], torch.from_numpy(b)[None])[0].numpy()
    np.testing.assert_array_equal(got, squared_distances_reference(a, b))


def test_fps_rejects_bad_shape():
    with pytest.raises(ValueError, match="B, N, 3"):
        ops.farthest_point_sample(torch.zeros(10, 3), 4)


@SETTINGS
@given(
    points=clouds(min_points=3, max_points=150),
    centres=clouds(min_points=3, max_points=120),
    radius=st.sampled_from([0.05, 0.3, 0.45, 3.0]),
    chunk=st.sampled_from([64, 1 << 18]),
)
def test_combined_queries_match_brute_force(points, centres, radius, chunk):
    # Small radii take the three-NN from each point's ball hits (sparse path), with the topk
    # fallback for points that have fewer than 3; large radii take the dense path.
    with mock.patch.object(ops, "_CHUNK_ELEMENTS", chunk):
        idx, dist, nn_idx = ops.ball_query_and_three_nn(
            torch.from_numpy(points)[None], torch.from_numpy(centres)[None], radius, 8
        )
    np.testing.assert_array_equal(idx[0].numpy(), ball_query_reference(points, centres, radius, 8))
    expected_dist, expected_idx = three_nn_reference(points, centres)
    np.testing.assert_array_equal(nn_idx[0].numpy(), expected_idx)
    np.testing.assert_allclose(dist[0].numpy(), expected_dist, rtol=1e-6, atol=1e-7)


def test_combined_queries_on_a_level0_like_cloud():
    # The real regime: ~4 % of the pairs within the radius, every point with >= 3 hits.
    rng = np.random.default_rng(5)
    face = np.stack(
        [rng.uniform(-0.3, 0.3, 3000), rng.uniform(-0.4, 0.4, 3000), rng.normal(0, 0.002, 3000)], 1
    )
    points = face.astype(np.float32)
    centres = points[fps_reference(points, 512)]
    idx, dist, nn_idx = ops.ball_query_and_three_nn(
        torch.from_numpy(points)[None], torch.from_numpy(centres)[None], 0.1, 32
    )
    np.testing.assert_array_equal(idx[0].numpy(), ball_query_reference(points, centres, 0.1, 32))
    expected_dist, expected_idx = three_nn_reference(points, centres)
    np.testing.assert_array_equal(nn_idx[0].numpy(), expected_idx)
    np.testing.assert_allclose(dist[0].numpy(), expected_dist, rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("threads", [1, 2])
def test_level_geometries_match_references_per_cloud(threads):
    # With 2 threads the compiled path splits the batch over a thread pool; the rules are per cloud.
    rng = np.random.default_rng(9)
    clouds = rng.normal(scale=0.2, size=(3, 600, 3)).astype(np.float32)
    previous = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        levels = ops.level_geometries(torch.from_numpy(clouds), (128, 32), (0.1, 0.2), (16, 8))
    finally:
        torch.set_num_threads(previous)
    for b, cloud in enumerate(clouds):
        points = cloud
        for (level_points, centres, neighbour_idx, nn_dist, nn_idx), npoint, radius, nsample in zip(
            levels, (128, 32), (0.1, 0.2), (16, 8)
        ):
            np.testing.assert_array_equal(level_points[b].numpy(), points)
            expected_centres = points[fps_reference(points, npoint)]
            np.testing.assert_array_equal(centres[b].numpy(), expected_centres)
            np.testing.assert_array_equal(
                neighbour_idx[b].numpy(), ball_query_reference(points, expected_centres, radius, nsample)
            )
            expected_dist, expected_idx = three_nn_reference(points, expected_centres)
            np.testing.assert_array_equal(nn_idx[b].numpy(), expected_idx)
            np.testing.assert_allclose(nn_dist[b].numpy(), expected_dist, rtol=1e-6, atol=1e-7)
            points = expected_centres
