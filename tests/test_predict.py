"""`python -m aograsp_drake.predict`: scores in the input's order, clear errors on bad input."""

import numpy as np
import pytest
import torch
from conftest import run_cli

from aograsp_drake.grasping.synthetic import door_with_bar_handle
from aograsp_drake.learning.checkpoint import save_pointscore_checkpoint
from aograsp_drake.learning.pointscore_net import PointScoreNet
from aograsp_drake.learning.scorer import AOGraspNetworkScorer
from aograsp_drake.predict import predict


@pytest.fixture(scope="module")
def checkpoint(tmp_path_factory):
    torch.manual_seed(0)
    path = tmp_path_factory.mktemp("ckpt") / "random.pt"
    save_pointscore_checkpoint(PointScoreNet(), path, {"note": "random init, for tests"})
    return path


def _cloud(n: int) -> np.ndarray:
    return door_with_bar_handle(np.random.default_rng(1), n_points=n).points_C


def test_a_4096_point_cloud_is_scored_as_is_in_its_order(checkpoint):
    scorer = AOGraspNetworkScorer.from_checkpoint(checkpoint)
    points = _cloud(4096)
    result = predict(points, scorer)
    np.testing.assert_array_equal(result["points"], points.astype(np.float32))
    # Used as is: the scores are exactly the network's on the input, in the input's order.
    from aograsp_drake.learning.preprocess import score_cloud

    np.testing.assert_allclose(result["scores"], score_cloud(scorer.model, points), rtol=0, atol=1e-6)
    again = predict(points, scorer)
    np.testing.assert_array_equal(again["scores"], result["scores"])


def test_other_sizes_map_back_to_input_order(checkpoint):
    scorer = AOGraspNetworkScorer.from_checkpoint(checkpoint)
    points = _cloud(5000)[:3000]
    result = predict(points, scorer, top_k=5)
    assert result["scores"].shape == (3000,)
    assert np.all((result["scores"] > 0) & (result["scores"] < 1))
    assert result["proposal_X_CG"].shape[1:] == (4, 4) and len(result["proposal_X_CG"]) <= 5


def test_cli_writes_npz_and_png(tmp_path, checkpoint):
    cloud = tmp_path / "cloud.npy"
    np.save(cloud, _cloud(4096))
    out, png = tmp_path / "result.npz", tmp_path / "heatmap.png"
    result = run_cli(
        "aograsp_drake.predict",
        str(cloud),
        "--checkpoint",
        str(checkpoint),
        "--out",
        str(out),
        "--png",
        str(png),
    )
    assert result.returncode == 0, result.stderr
    with np.load(out) as data:
        assert data["scores"].shape == (4096,)
        np.testing.assert_array_equal(data["points"], np.load(cloud).astype(np.float32))
    assert png.stat().st_size > 10_000


@pytest.mark.parametrize(
    "make, expected",
    [
        (lambda p: np.save(p, np.zeros((5, 3))), "only 5 finite points"),
        (lambda p: np.save(p, np.full((100, 3), np.nan)), "only 0 finite points"),
        (lambda p: np.save(p, np.zeros((10,))), "expected an (N, 3) array"),
    ],
)
def test_cli_bad_clouds_fail_clearly(tmp_path, checkpoint, make, expected):
    cloud = tmp_path / "cloud.npy"
    make(cloud)
    result = run_cli(
        "aograsp_drake.predict", str(cloud), "--checkpoint", str(checkpoint), "--out", str(tmp_path / "r.npz")
    )
    assert result.returncode == 2
    assert expected in result.stderr and "Traceback" not in result.stderr


def test_cli_bad_checkpoint_fails_clearly(tmp_path):
    cloud = tmp_path / "cloud.npy"
    np.save(cloud, _cloud(4096))
    bad = tmp_path / "bad.pt"
    bad.write_text("not a checkpoint")
    result = run_cli(
        "aograsp_drake.predict", str(cloud), "--checkpoint", str(bad), "--out", str(tmp_path / "r.npz")
    )
    assert result.returncode == 2
    assert "bad.pt" in result.stderr and "Traceback" not in result.stderr
