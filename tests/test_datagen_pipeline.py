"""The dataset generator end to end on a small run: labels, clouds, shards, manifest, resume,
Dataset interface (simulates and renders: ~1-2 min on 2 cores)."""

import dataclasses as dc
import hashlib
import json

import numpy as np
import pytest
from scipy.spatial import cKDTree

from aograsp_drake.datagen.run import build_manifest, generate, plan_units
from aograsp_drake.datagen.splits import TRAIN_CATEGORIES
from aograsp_drake.datagen.storage import MANIFEST_NAME, read_shard, shard_info, shard_path, write_json_atomic
from aograsp_drake.datagen.work import run_work_unit

NUM_POINTS = 4096


def _run_config(units):
    return dict(
        split=units[0].split,
        categories=sorted({u.category for u in units}),
        seed=units[0].seed,
        views=dc.asdict(units[0].views),
        trials_per_state=units[0].num_trials,
    )


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    """1 instance per train category, closed + 1 open state, 2 views, 150 trials per state."""
    out = tmp_path_factory.mktemp("small_run")
    units = plan_units(out, "train", TRAIN_CATEGORIES, 1, num_states=2, num_views=2, num_trials=150, seed=0)
    manifest = generate(units, _run_config(units), workers=2, show_progress=False)
    return out, units, manifest


def test_every_category_has_open_state_positives(small_run):
    _, units, manifest = small_run
    assert len(manifest["shards"]) == len(units) == 10
    assert manifest["splits"]["train"]["complete"]
    for category in TRAIN_CATEGORIES:
        open_positives = sum(
            s["positives"] for s in manifest["shards"] if s["category"] == category and s["state"] == "open"
        )
        assert open_positives >= 1, category


def test_shard_contents_are_consistent(small_run):
    out, units, manifest = small_run
    for entry in manifest["shards"]:
        shard = read_shard(out / entry["file"])
        info = shard_info(shard)
        clouds, trials = entry["clouds"], entry["trials"]
        assert info["shard"] == entry["shard"] and clouds == 2 and trials == 150
        assert shard["points_C"].shape == (clouds, NUM_POINTS, 3) and shard["points_C"].dtype == np.float32
        assert shard["X_WC"].shape == (clouds, 4, 4)
        assert (
            shard["trial_X_OG"].shape == (trials, 4, 4) and shard["trial_success"].sum() == entry["positives"]
        )
        assert set(shard["trial_outcome"]) <= {
            "success",
            "collision",
            "missed",
            "slipped",
            "not_actuated",
            "error",
        }
        assert (shard["trial_part_link"][shard["trial_success"]] != "").all()  # a success always holds a part
        # Heatmaps in [0, 1]; binary positives are points near a positive grasp point, so the
        # heatmap is positive there.
        assert (shard["heatmap"] >= 0).all() and (shard["heatmap"] <= 1).all()
        binary = shard["binary"].astype(bool)
        if binary.any():
            assert (shard["heatmap"][binary] > 0).mean() > 0.9
        # Visible grasps lie within 1 cm of their cloud.
        for v in range(clouds):
            X_WC = shard["X_WC"][v]
            points_W = shard["points_C"][v] @ X_WC[:3, :3].T + X_WC[:3, 3]
            visible = shard["visible_trials"][shard["visible_offsets"][v] : shard["visible_offsets"][v + 1]]
            if len(visible):
                nearest, _ = cKDTree(points_W).query(shard["trial_point_O"][visible])
                assert nearest.max() <= 0.01 + 1e-6
            hidden = np.setdiff1d(np.arange(trials), visible)
            if len(hidden):
                assert cKDTree(points_W).query(shard["trial_point_O"][hidden])[0].min() > 0.01 - 1e-6


def test_correspondences_are_the_same_world_points(small_run):
    out, _, manifest = small_run
    checked = 0
    for entry in manifest["shards"]:
        shard = read_shard(out / entry["file"])
        for j, (a, b) in enumerate(shard["pairs"]):
            matches = shard["matches"][shard["match_offsets"][j] : shard["match_offsets"][j + 1]].astype(int)
            X_a, X_b = shard["X_WC"][a], shard["X_WC"][b]
            p_a = shard["points_C"][a][matches[:, 0]] @ X_a[:3, :3].T + X_a[:3, 3]
            p_b = shard["points_C"][b][matches[:, 1]] @ X_b[:3, :3].T + X_b[:3, 3]
            assert np.linalg.norm(p_a - p_b, axis=1).max() <= 0.005 + 1e-6
            # The two views really differ: the same points have different camera coordinates.
            assert (
                np.linalg.norm(
                    shard["points_C"][a][matches[:, 0]] - shard["points_C"][b][matches[:, 1]], axis=1
                ).mean()
                > 0.02
            )
            checked += len(matches)
    assert checked > 1000


def test_dataset_items_have_the_documented_shapes(small_run):
    from aograsp_drake.datagen.dataset import AOGraspDataset

    out, _, _ = small_run
    finetune = AOGraspDataset(out, split="train", mode="finetune")
    assert len(finetune) == 20
    categories = set()
    labels = {key: finetune.item_labels(key) for key in ("state", "category", "instance")}  # no shard read
    for i in range(len(finetune)):
        item = finetune[i]
        assert all(item[key] == labels[key][i] for key in labels)
        assert item["points"].shape == (NUM_POINTS, 3) and item["points"].dtype == np.float32
        assert item["heatmap"].shape == (NUM_POINTS,) and item["heatmap"].dtype == np.float32
        assert item["binary"].shape == (NUM_POINTS,) and item["binary"].dtype == np.float32
        assert set(np.unique(item["binary"])) <= {0.0, 1.0}
        assert item["state"] in ("closed", "open")
        assert item["instance"].startswith(item["category"] + ":")
        categories.add(item["category"])
        # Camera frame: the object is in front of the camera.
        assert np.median(item["points"][:, 2]) > 0.5
    assert categories == set(TRAIN_CATEGORIES)
    # "positives": the successful grasp trials of the item's object state (items run shard by shard).
    successes = []
    for shard in finetune.shards:
        with np.load(out / shard["file"]) as data:
            successes += [int(data["trial_success"].sum())] * shard["clouds"]
    assert finetune.item_labels("positives") == successes
    pretrain = AOGraspDataset(out, split="train", mode="pretrain")
    assert len(pretrain) == 10  # one pair per state with 2 views
    item = pretrain[0]
    assert item["points_a"].shape == item["points_b"].shape == (NUM_POINTS, 3)
    assert item["matches"].dtype == np.int64 and item["matches"].ndim == 2 and item["matches"].shape[1] == 2
    assert 0 < len(item["matches"]) <= 512 and item["matches"].max() < NUM_POINTS
    assert len(AOGraspDataset(out, split="val")) == 0
    import torch

    tensors = AOGraspDataset(out, split="train", as_tensors=True)[0]
    assert isinstance(tensors["points"], torch.Tensor)


def _hashes(out, units):
    return {
        u.shard_name: hashlib.sha256(shard_path(out, u.shard_name).read_bytes()).hexdigest() for u in units
    }


def test_interrupted_run_resumes_to_identical_files(tmp_path):
    """Uninterrupted vs. killed after half of the shards (with a half-written temp file and a
    partial manifest left behind) and re-run: same shard bytes, same manifest."""

    def units_in(out):
        return plan_units(out, "train", ["Box", "Safe"], 1, num_states=2, num_views=2, num_trials=40, seed=3)

    full, resumed = tmp_path / "full", tmp_path / "resumed"
    full_units = units_in(full)
    generate(full_units, _run_config(full_units), workers=0, show_progress=False)

    resumed_units = units_in(resumed)
    for unit in resumed_units[:2]:
        run_work_unit(unit)
    write_json_atomic(
        resumed / MANIFEST_NAME, build_manifest(resumed, resumed_units, _run_config(resumed_units))
    )
    assert not json.loads((resumed / MANIFEST_NAME).read_text())["splits"]["train"]["complete"]
    (resumed / "shards" / "Safe_0_s00.npz.tmp-killed").write_bytes(b"half a shard")
    manifest = generate(resumed_units, _run_config(resumed_units), workers=0, show_progress=False)

    assert _hashes(full, full_units) == _hashes(resumed, resumed_units)
    assert (full / MANIFEST_NAME).read_bytes() == (resumed / MANIFEST_NAME).read_bytes()
    assert manifest["splits"]["train"]["complete"] and not list((resumed / "shards").glob("*.tmp-*"))
    # A third run has nothing to do and changes nothing.
    before = (resumed / MANIFEST_NAME).read_bytes()
    generate(resumed_units, _run_config(resumed_units), workers=0, show_progress=False)
    assert (resumed / MANIFEST_NAME).read_bytes() == before


def test_generating_a_split_category_by_category_keeps_every_shard_listed(tmp_path):
    def units(categories):
        return plan_units(tmp_path, "train", categories, 1, num_states=1, num_views=2, num_trials=20, seed=4)

    generate(units(["Box"]), _run_config(units(["Box"])), workers=0, show_progress=False)
    manifest = generate(units(["Safe"]), _run_config(units(["Safe"])), workers=0, show_progress=False)
    assert [s["shard"] for s in manifest["shards"]] == ["Box_0_s00", "Safe_0_s00"]
    assert manifest["splits"]["train"]["instances"] == ["Box:0", "Safe:0"]


@pytest.mark.slow  # Ray's start-up: ~1-2 min on a busy 2-core machine
def test_ray_backend_runs_the_same_work_function(tmp_path):
    ray = pytest.importorskip("ray")
    units = plan_units(
        tmp_path / "ray", "train", ["Safe"], 1, num_states=1, num_views=2, num_trials=20, seed=5
    )
    local_units = plan_units(
        tmp_path / "local", "train", ["Safe"], 1, num_states=1, num_views=2, num_trials=20, seed=5
    )
    try:
        generate(units, _run_config(units), workers=2, backend="ray", show_progress=False)
    finally:
        ray.shutdown()
    generate(local_units, _run_config(local_units), workers=0, show_progress=False)
    assert list(_hashes(tmp_path / "ray", units).values()) == list(
        _hashes(tmp_path / "local", local_units).values()
    )
