"""Pure-numpy parts of the dataset generator: heatmap formula, labels, correspondences,
deterministic storage, splits (no pydrake, no simulation)."""

import functools
import hashlib
import zipfile

import numpy as np
import pytest

from aograsp_drake.datagen.heatmap import (
    binary_labels,
    mutual_correspondences,
    pseudo_gt_heatmap,
    visible_grasps,
)
from aograsp_drake.datagen.splits import SPLIT_SEED_START, check_categories, instance_seeds, split_of_seed
from aograsp_drake.datagen.storage import npz_bytes, pack_ragged, read_shard, write_npz_atomic


def test_heatmap_matches_hand_computed_example_of_the_printed_formula():
    # One cloud point at the origin; labels on the x axis at known distances.
    point = np.zeros((1, 3))
    grasps = np.array([[0.0, 0, 0], [0.01, 0, 0], [0.02, 0, 0], [0.03, 0, 0], [0.005, 0, 0]])
    success = np.array([True, True, True, False, False])
    heatmap = functools.partial(pseudo_gt_heatmap, normalization="k")
    # k = 15 > 5 labels: all five are neighbours, the sum is still divided by k.
    # positives: 2 * (1 - 0/0.04) + 2 * (1 - 0.01/0.04) + 2 * (1 - 0.02/0.04) = 2 + 1.5 + 1 = 4.5
    # negatives: lambda_- = 0 -> 0.  h = min(1, 4.5 / 15) = 0.3
    assert heatmap(point, grasps, success)[0] == pytest.approx(0.3, abs=1e-6)
    # With k = 3 only the 3 nearest (0, 0.005 negative, 0.01) count: (2 + 0 + 1.5) / 3 -> capped at 1.
    assert heatmap(point, grasps, success, k=3)[0] == pytest.approx(1.0)
    # k = 4: nearest 0, 0.005(neg), 0.01, 0.02 -> (2 + 0 + 1.5 + 1) / 4 = 1.125 -> 1
    # k = 5 with lambda_pos = 1: (1 + 0.75 + 0.5) / 5 = 0.45
    assert heatmap(point, grasps, success, k=5, lambda_pos=1.0)[0] == pytest.approx(0.45, abs=1e-6)


def test_heatmap_normalised_by_the_labels_within_r_is_a_local_success_rate():
    point = np.zeros((1, 3))
    # within r = 4 cm: a positive at 3 cm and three negatives; one positive far outside r.
    grasps = np.array([[0.03, 0, 0], [0.0, 0.01, 0], [0.0, -0.01, 0], [0.0, 0, 0.02], [0.2, 0, 0]])
    success = np.array([True, False, False, False, True])
    # 2 * (1 - 0.03/0.04) = 0.5 over the 4 labels within r (the far one is among the k = 15
    # nearest but weighs 0 and is not counted): 0.125. The printed formula: 0.5 / 15.
    assert pseudo_gt_heatmap(point, grasps, success)[0] == pytest.approx(0.125, abs=1e-6)
    assert pseudo_gt_heatmap(point, grasps, success, normalization="k")[0] == pytest.approx(
        0.5 / 15, abs=1e-6
    )
    # Only the near positive within r: 0.5 / 1.
    assert pseudo_gt_heatmap(point, grasps[[0, 4]], success[[0, 4]])[0] == pytest.approx(0.5, abs=1e-6)
    with pytest.raises(ValueError, match="normalization"):
        pseudo_gt_heatmap(point, grasps, success, normalization="mean")


def test_heatmap_is_vectorised_over_points_and_float32():
    points = np.array([[0.0, 0, 0], [0.0, 0.02, 0], [1.0, 1.0, 1.0]])
    grasps = np.array([[0.0, 0, 0]])
    h = pseudo_gt_heatmap(points, grasps, [True], k=1)
    assert h.dtype == np.float32 and h.shape == (3,)
    np.testing.assert_allclose(h, [1.0, 2 * (1 - 0.5), 0.0], atol=1e-6)


def test_heatmap_without_positives_is_zero():
    rng = np.random.default_rng(0)
    points = rng.uniform(-0.05, 0.05, size=(100, 3))
    grasps = rng.uniform(-0.05, 0.05, size=(30, 3))
    assert not pseudo_gt_heatmap(points, grasps, np.zeros(30, bool)).any()
    assert not pseudo_gt_heatmap(points, np.zeros((0, 3)), np.zeros(0, bool)).any()


def test_point_exactly_at_radius_and_beyond():
    r = 0.04
    points = np.array([[r, 0.0, 0.0], [r + 1e-4, 0.0, 0.0], [0.5 * r, 0.0, 0.0]])
    grasps = np.array([[0.0, 0.0, 0.0]])
    h = pseudo_gt_heatmap(points, grasps, [True], k=1, lambda_pos=2.0, radius=r)
    # At r the weight is 2 * (1 - 1) = 0; beyond r the nearest positive is too far: 0; at r/2: 1.
    np.testing.assert_allclose(h, [0.0, 0.0, 1.0], atol=1e-6)


def test_nearest_positive_farther_than_r_gives_zero_even_with_negatives_near():
    points = np.zeros((1, 3))
    grasps = np.array([[0.001, 0, 0], [0.05, 0, 0]])
    # lambda_neg > 0 would give weight to the near negative; the radius rule still zeroes it.
    assert pseudo_gt_heatmap(points, grasps, [False, True], lambda_neg=1.0)[0] == 0.0


def test_binary_labels_and_visible_grasps():
    points = np.array([[0.0, 0, 0], [0.1, 0, 0], [0.2, 0, 0]])
    grasps = np.array([[0.005, 0, 0], [0.1, 0.009, 0], [0.5, 0, 0]])
    np.testing.assert_array_equal(binary_labels(points, grasps, [True, False, True]), [1, 0, 0])
    np.testing.assert_array_equal(visible_grasps(points, grasps), [0, 1])


def test_mutual_correspondences_are_mutual_and_within_tolerance():
    rng = np.random.default_rng(1)
    points_a = rng.uniform(size=(2000, 3))
    # b: a shuffled, jittered half of a plus unrelated points.
    order = rng.permutation(2000)[:1000]
    points_b = np.vstack([points_a[order] + rng.normal(0, 0.0005, (1000, 3)), rng.uniform(2, 3, (500, 3))])
    matches = mutual_correspondences(points_a, points_b, tolerance=0.005, max_matches=10_000)
    assert matches.dtype == np.int64 and matches.shape[1] == 2
    distances = np.linalg.norm(points_a[matches[:, 0]] - points_b[matches[:, 1]], axis=1)
    assert distances.max() <= 0.005
    assert len(np.unique(matches[:, 0])) == len(matches) and len(np.unique(matches[:, 1])) == len(matches)
    assert len(matches) > 900  # nearly every shared point is found
    capped = mutual_correspondences(points_a, points_b, tolerance=0.005, max_matches=100)
    assert len(capped) == 100 and set(map(tuple, capped)) <= set(map(tuple, matches))


def test_npz_is_byte_identical_and_round_trips(tmp_path):
    arrays = dict(
        b=np.arange(12, dtype=np.float32).reshape(3, 4),
        a=np.array("json text"),
        s=np.array(["x", "yz"]),
        e=np.zeros((0, 2), np.int16),
    )
    first = npz_bytes(arrays)
    assert first == npz_bytes(dict(reversed(list(arrays.items()))))
    (tmp_path / "x.npz").write_bytes(first)
    assert all(
        info.date_time == (1980, 1, 1, 0, 0, 0) for info in zipfile.ZipFile(tmp_path / "x.npz").infolist()
    )
    loaded = read_shard(tmp_path / "x.npz")
    assert loaded["a"].shape == () and str(loaded["a"]) == "json text"
    np.testing.assert_array_equal(loaded["b"], arrays["b"])
    write_npz_atomic(tmp_path / "y.npz", arrays)
    assert hashlib.sha256((tmp_path / "y.npz").read_bytes()).digest() == hashlib.sha256(first).digest()
    assert not list(tmp_path.glob("*.tmp-*"))


def test_pack_ragged():
    offsets, values = pack_ragged([np.array([1, 2]), np.array([], int), np.array([3])], np.int32)
    np.testing.assert_array_equal(offsets, [0, 2, 2, 3])
    np.testing.assert_array_equal(values, [1, 2, 3])


def test_split_seeds_are_disjoint_and_categories_checked():
    train, val, test = (set(instance_seeds(s, 1000)) for s in ("train", "val", "test"))
    assert not (train & val) and not (train & test) and not (val & test)
    assert all(split_of_seed(s) == "val" for s in val)
    assert instance_seeds("val", 2, first=3) == [SPLIT_SEED_START["val"] + 3, SPLIT_SEED_START["val"] + 4]
    with pytest.raises(ValueError):
        check_categories("train", ["Oven"])
    with pytest.raises(ValueError):
        check_categories("test", ["Box"])


def test_relabel_rewrites_old_heatmaps_from_the_shard_and_then_skips(tmp_path):
    import json

    from aograsp_drake.datagen import DATAGEN_VERSION
    from aograsp_drake.datagen.heatmap import heatmap_parameters
    from aograsp_drake.datagen.relabel import relabel
    from aograsp_drake.datagen.storage import shard_info, write_json_atomic

    rng = np.random.default_rng(0)
    X_WC = np.tile(np.eye(4), (2, 1, 1))
    X_WC[1, :3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # 90 degrees about z
    X_WC[:, :3, 3] = [0.1, 0.2, 0.3]
    points_C = rng.uniform(-0.05, 0.05, (2, 64, 3)).astype(np.float32)
    grasps = rng.uniform(-0.1, 0.4, (40, 3))
    success = rng.random(40) < 0.5
    old_info = dict(shard="s", datagen_version="1", heatmap=dict(k=15, normalization="k"))
    arrays = dict(
        info=np.array(json.dumps(old_info)),
        X_WC=X_WC,
        points_C=points_C,
        heatmap=np.zeros((2, 64), np.float32),
        trial_point_O=grasps,
        trial_success=success,
    )
    (tmp_path / "shards").mkdir()
    write_npz_atomic(tmp_path / "shards" / "s.npz", arrays)
    write_json_atomic(
        tmp_path / "manifest.json", dict(datagen_version="1", shards=[dict(shard="s", file="shards/s.npz")])
    )

    assert relabel(tmp_path, show_progress=False) == 1
    shard = read_shard(tmp_path / "shards" / "s.npz")
    points_W = np.einsum("vij,vnj->vni", X_WC[:, :3, :3], points_C.astype(np.float64)) + X_WC[:, None, :3, 3]
    for view in range(2):
        np.testing.assert_allclose(
            shard["heatmap"][view], pseudo_gt_heatmap(points_W[view], grasps, success), atol=1e-6
        )
    np.testing.assert_array_equal(shard["points_C"], points_C)
    assert (
        shard_info(shard)["heatmap"] == heatmap_parameters()
        and shard_info(shard)["datagen_version"] == DATAGEN_VERSION
    )
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["datagen_version"] == DATAGEN_VERSION and manifest["heatmap"] == heatmap_parameters()
    assert relabel(tmp_path, show_progress=False) == 0  # resumable: nothing left to do
