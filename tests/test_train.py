"""Training loop, metrics, augmentation and CLI of the AO-Grasp point predictor.

Every run here uses a tiny in-memory dataset with AOGraspDataset's item format (synthetic
door-like planes with a "handle" blob whose heatmap is 1), so nothing depends on the dataset
generator. Clouds are small (256 points) and batches 2: a training step on this machine costs
~1-3 s whatever the point count (the first set-abstraction level always has 1024 centres).
"""

import collections
import csv
import dataclasses
import math
import typing

import numpy as np
import pytest
import torch

from aograsp_drake.learning.augment import (
    AugmentationConfig,
    augment_cloud,
    first_position,
    remap_matches,
    self_matches,
)
from aograsp_drake.learning.checkpoint import METADATA_KEY, load_pointscore_checkpoint
from aograsp_drake.learning.metrics import PointScoreMetrics, point_score_metrics
from aograsp_drake.learning.train import TrainConfig, TrainingError, epoch_batches, sampling_weights, train
from tests.conftest import run_cli

NUM_POINTS = 256


def handle_cloud(rng: np.random.Generator, num_points: int = NUM_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """A door plane 1 m in front of the camera with a handle blob sticking out towards it."""
    num_handle = num_points // 8
    door = np.column_stack(
        [
            rng.uniform(-0.2, 0.2, num_points - num_handle),
            rng.uniform(-0.25, 0.25, num_points - num_handle),
            np.full(num_points - num_handle, 1.0),
        ]
    )
    handle_centre = np.array([rng.uniform(0.1, 0.15), rng.uniform(-0.05, 0.05), 0.96])
    handle = handle_centre + rng.normal(0.0, 0.012, size=(num_handle, 3))
    points = np.concatenate([door, handle]).astype(np.float32)
    heatmap = np.concatenate([np.zeros(num_points - num_handle), np.ones(num_handle)]).astype(np.float32)
    order = rng.permutation(num_points)
    return points[order], heatmap[order]


class HandleBlobDataset(torch.utils.data.Dataset):
    """In-memory stand-in for AOGraspDataset(root, split, mode) with the same item format."""

    def __init__(self, count: int, mode: str, seed: int = 0):
        rng = np.random.default_rng(seed)
        self.mode = mode
        self.items = []
        for index in range(count):
            points, heatmap = handle_cloud(rng)
            if mode == "finetune":
                self.items.append(
                    {
                        "points": points,
                        "heatmap": heatmap,
                        "binary": (heatmap > 0.5).astype(np.float32),
                        "instance": f"synthetic_{index}",
                        "category": "Box",
                        "state": "closed" if index % 2 else "open",
                    }
                )
            else:  # a second "view": the same points shifted and re-ordered, matched by index
                order = rng.permutation(len(points))
                points_b = points[order] + np.array([0.02, -0.01, 0.05], dtype=np.float32)
                matches = np.stack([order, np.arange(len(points))], axis=1).astype(np.int64)
                self.items.append(
                    {"points_a": points, "points_b": points_b, "matches": matches[: len(points) // 2]}
                )

    def __len__(self):
        return len(self.items)

    def __getitem__(self, index):
        return self.items[index]


def small_config(tmp_path, mode="finetune", **overrides) -> TrainConfig:
    settings = dict(
        mode=mode,
        data=str(tmp_path / "no_data"),
        out=str(tmp_path / "run"),
        batch_size=2,
        num_points=NUM_POINTS,
        lr=1e-3,
        log_every=1,
        progress=False,
        threads=2,
        checkpoint_minutes=60.0,
        val_max_clouds=2,
        contrastive=False,
    )
    settings.update(overrides)
    return TrainConfig(**settings)


def quiet(_message):
    pass


# ---------------------------------------------------------------------------------------------
# Metrics


def test_fscore_accuracy_and_top1_by_hand():
    # Cloud 1: scores >= 0.5 at points 0, 1; heatmap > 0 at points 0, 2. Top point 0 (positive).
    # Cloud 2: nothing predicted; heatmap > 0 at point 3 (0.01 > 0 counts). Top point 1 (negative).
    scores = torch.tensor([[0.9, 0.5, 0.2, 0.1], [0.3, 0.49, 0.0, 0.1]])
    heatmap = torch.tensor([[0.7, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 0.01]])
    metrics = point_score_metrics(scores, heatmap)
    # TP = 1 (c1 p0), FP = 1 (c1 p1: 0.5 counts as predicted), FN = 2 (c1 p2, c2 p3), TN = 4.
    assert metrics["precision"] == pytest.approx(1 / 2)
    assert metrics["recall"] == pytest.approx(1 / 3)
    assert metrics["fscore"] == pytest.approx(2 * 0.5 * (1 / 3) / (0.5 + 1 / 3))  # = 0.4
    assert metrics["accuracy"] == pytest.approx(5 / 8)
    assert metrics["top1_positive_rate"] == pytest.approx(1 / 2)
    assert metrics["positive_fraction"] == pytest.approx(3 / 8)
    # Accumulating cloud by cloud pools the counts (micro average): same numbers.
    accumulator = PointScoreMetrics()
    for row in range(2):
        accumulator.update(scores[row], heatmap[row])
    assert accumulator.compute() == metrics
    # Ranking, scores descending: 0.9+ 0.5- 0.49- 0.3- 0.2+ {0.1+ 0.1-} 0.0-. The positives come
    # in at precision 1/1, 2/5 and 3/7 (the tie at 0.1 counts as one threshold): AP is their mean.
    assert metrics["average_precision"] == pytest.approx((1 + 2 / 5 + 3 / 7) / 3)
    # Best F: 0.5 at >= 0.9 and at >= 0.2, 0.6 at >= 0.1 (P 3/7, R 1).
    assert metrics["best_fscore"] == pytest.approx(0.6)
    assert metrics["best_threshold"] == pytest.approx(0.1, abs=1 / 4096)
    # At a threshold from elsewhere, from the same histograms: >= 0.25 flags 0.9+ 0.5- 0.49- 0.3-
    # (TP 1, FP 3, FN 2, TN 2): F = 2 (1/4)(1/3) / (1/4 + 1/3) = 2/7, accuracy 3/8.
    calibrated = accumulator.compute(calibrated_threshold=0.25)
    assert calibrated["calibrated_fscore"] == pytest.approx(2 / 7)
    assert calibrated["calibrated_accuracy"] == pytest.approx(3 / 8)
    assert calibrated["calibrated_threshold"] == 0.25
    # At the 0.5 threshold it is the plain F-score and accuracy; at the best one, the best F.
    at_half = accumulator.compute(calibrated_threshold=0.5)
    assert at_half["calibrated_fscore"] == pytest.approx(metrics["fscore"])
    assert at_half["calibrated_accuracy"] == pytest.approx(metrics["accuracy"])
    at_best = accumulator.compute(calibrated_threshold=metrics["best_threshold"])
    assert at_best["calibrated_fscore"] == pytest.approx(metrics["best_fscore"])
    assert math.isnan(accumulator.compute(calibrated_threshold=float("nan"))["calibrated_fscore"])


def test_metrics_of_a_random_half_classifier_match_the_papers_worst_row():
    # The paper's "no pre-training, binary labels" row (F 2.8 / accuracy 50.5) is what flagging
    # half the points at random gives with ~1.4 % positives: the metric definition reproduces it.
    generator = torch.Generator().manual_seed(0)
    heatmap = (torch.rand(200, 4096, generator=generator) < 0.0142).float()
    scores = torch.rand(200, 4096, generator=generator)
    metrics = point_score_metrics(scores, heatmap)
    assert metrics["fscore"] == pytest.approx(0.028, abs=0.002)
    assert metrics["accuracy"] == pytest.approx(0.50, abs=0.005)


def test_metrics_with_nothing_predicted_or_positive():
    metrics = point_score_metrics(torch.zeros(1, 5), torch.zeros(1, 5))
    assert metrics["fscore"] == 0.0 and metrics["accuracy"] == 1.0 and metrics["top1_positive_rate"] == 0.0
    assert math.isnan(PointScoreMetrics().compute()["fscore"])
    assert math.isnan(metrics["average_precision"]) and math.isnan(
        metrics["best_fscore"]
    )  # no positive point
    perfect = point_score_metrics(torch.tensor([[0.2, 0.1, 0.0]]), torch.tensor([[1.0, 0.0, 0.0]]))
    assert perfect["average_precision"] == 1.0 and perfect["best_fscore"] == 1.0 and perfect["fscore"] == 0.0


# ---------------------------------------------------------------------------------------------
# Augmentation


def test_augmentation_keeps_labels_and_correspondences_attached():
    rng = np.random.default_rng(1)
    points, heatmap = handle_cloud(rng, 300)
    config = AugmentationConfig(num_points=400, max_dropout=0.5)
    augmented, source = augment_cloud(points, np.random.default_rng(2), config)
    assert augmented.shape == (400, 3) and augmented.dtype == np.float32
    assert np.abs(augmented.mean(axis=0)).max() < 0.03  # centred up to the small random offset
    # Roll about z and centring keep pairwise distances up to the mm-scale depth noise.
    i, j = np.arange(0, 300, 7), np.arange(3, 303, 7) % 300
    ki, kj = first_position(source, 300)[i], first_position(source, 300)[j]
    kept = (ki >= 0) & (kj >= 0)
    original = np.linalg.norm(points[i[kept]] - points[j[kept]], axis=1)
    moved = np.linalg.norm(augmented[ki[kept]] - augmented[kj[kept]], axis=1)
    assert np.abs(original - moved).max() < 0.02
    # Two augmentations of one cloud: self_matches pairs outputs with the same source point.
    _, source_b = augment_cloud(points, np.random.default_rng(3), config)
    matches = self_matches(source, source_b, 300)
    assert len(matches) > 100 and np.array_equal(source[matches[:, 0]], source_b[matches[:, 1]])
    # remap_matches keeps only correspondences whose points survived in both views.
    source_matches = np.array([[5, 7], [8, 9], [10, 11]])
    remapped = remap_matches(source_matches, source, 300, source_b, 300)
    for a, b in remapped:
        assert [source[a], source_b[b]] in source_matches.tolist()
    unaugmented, identity = augment_cloud(points, rng, AugmentationConfig(num_points=300, enabled=False))
    assert np.array_equal(identity, np.arange(300))
    np.testing.assert_allclose(unaugmented, points - points.astype(np.float64).mean(axis=0), atol=1e-6)


def test_epoch_batches_are_a_seeded_partition():
    batches = epoch_batches(7, 3, seed=0, epoch=2)
    assert [len(b) for b in batches] == [3, 3, 1] and sorted(sum(batches, [])) == list(range(7))
    assert batches == epoch_batches(7, 3, seed=0, epoch=2) and batches != epoch_batches(7, 3, seed=0, epoch=3)


def test_best_checkpoint_is_chosen_by_average_precision_not_by_a_few_confident_points():
    from aograsp_drake.learning.train import _finetune_selection_value

    ranks_well = {"fscore": 0.005, "average_precision": 0.38, "top1_positive_rate": 0.477}
    crosses_threshold = {"fscore": 0.021, "average_precision": 0.26, "top1_positive_rate": 0.328}
    assert _finetune_selection_value(ranks_well) > _finetune_selection_value(crosses_threshold)
    no_positives = {"fscore": 0.0, "average_precision": float("nan"), "top1_positive_rate": 0.0}
    assert _finetune_selection_value(no_positives) == 0.0


def test_weighted_epoch_batches_oversample_closed_states():
    items = HandleBlobDataset(6, "finetune")  # odd indices closed
    config = TrainConfig(mode="finetune", data="", out="", closed_weight=5.0)
    weights = sampling_weights(items, config)
    assert weights == [1.0, 5.0, 1.0, 5.0, 1.0, 5.0]
    assert sampling_weights(items, dataclasses.replace(config, closed_weight=1.0)) is None
    counts = collections.Counter()
    for epoch in range(200):
        batches = epoch_batches(6, 4, seed=0, epoch=epoch, weights=weights)
        assert [len(b) for b in batches] == [4, 2]  # an epoch keeps its length
        counts.update(index % 2 for index in sum(batches, []))
    assert counts[1] / counts[0] == pytest.approx(5.0, rel=0.15)
    assert epoch_batches(6, 4, 0, 3, weights) == epoch_batches(6, 4, 0, 3, weights)  # seeded
    only_closed = epoch_batches(6, 3, 0, 0, weights=[0, 1, 0, 1, 0, 1])
    assert {index % 2 for index in sum(only_closed, [])} == {1}
    with pytest.raises(TrainingError, match="non-negative"):
        epoch_batches(3, 1, 0, 0, weights=[0, 0, 0])
    with pytest.raises(TrainingError, match="closed_weight"):
        sampling_weights(items, dataclasses.replace(config, closed_weight=-1.0))


def test_states_with_too_few_successful_trials_are_never_drawn():
    items = HandleBlobDataset(6, "finetune")  # odd indices closed
    for index, item in enumerate(items.items):
        item["positives"] = [40, 0, 12, 3, 9, 50][index]
    config = TrainConfig(mode="finetune", data="", out="", closed_weight=4.0, min_state_positives=10)
    assert sampling_weights(items, config) == [1.0, 0.0, 1.0, 0.0, 0.0, 4.0]
    drawn = set(sum(epoch_batches(6, 2, seed=0, epoch=0, weights=sampling_weights(items, config)), []))
    assert drawn <= {0, 2, 5}
    with pytest.raises(TrainingError, match="min_state_positives=51"):
        sampling_weights(items, dataclasses.replace(config, min_state_positives=51))


def test_balanced_categories_are_drawn_equally_often():
    items = HandleBlobDataset(8, "finetune")  # odd indices closed
    for index, item in enumerate(items.items):
        item["category"] = "Box" if index < 6 else "Safe"
    config = TrainConfig(mode="finetune", data="", out="", balance_categories=True)
    weights = np.array(sampling_weights(items, config))
    # 6 Box items and 2 Safe items: each Safe item is drawn 3x as often, the mean weight stays 1.
    np.testing.assert_allclose(weights, [2 / 3] * 6 + [2.0] * 2)
    # With closed_weight 3 as well: within a category closed items weigh 3x, categories stay equal.
    weights = np.array(sampling_weights(items, dataclasses.replace(config, closed_weight=3.0)))
    assert weights[1] == pytest.approx(3 * weights[0]) and weights[7] == pytest.approx(3 * weights[6])
    assert weights[:6].sum() == pytest.approx(weights[6:].sum()) and weights.mean() == pytest.approx(1.0)


# ---------------------------------------------------------------------------------------------
# Training


def test_a_run_ending_at_its_step_limit_validates_its_final_weights(tmp_path):
    config = small_config(tmp_path, epochs=50, max_steps=3)  # 8 items, batch 2: no epoch ends
    summary = train(
        config, HandleBlobDataset(8, "finetune"), {"val": HandleBlobDataset(1, "finetune", seed=5)}, log=quiet
    )
    assert summary["step"] == 3 and summary["epoch"] == 0
    with (tmp_path / "run" / "metrics.csv").open(newline="") as stream:
        assert [int(r["step"]) for r in csv.DictReader(stream) if r["val_fscore"]] == [3]
    assert load_pointscore_checkpoint(tmp_path / "run" / "best.pt")[1]["user"]["best"]["step"] == 3


def test_finetune_smoke_training_reduces_the_loss_and_writes_loadable_checkpoints(tmp_path):
    losses = []
    config = small_config(tmp_path, epochs=2)  # 4 items, batch 2: 4 steps (contrastive: see pretrain test)
    summary = train(
        config,
        HandleBlobDataset(4, "finetune"),
        {"val": HandleBlobDataset(1, "finetune", seed=5)},
        log=quiet,
        step_callback=lambda step, values: losses.append(values),
    )
    assert summary["step"] == 4 and summary["epoch"] == 2
    assert all(set(values) == {"loss", "mse"} for values in losses)
    first, last = np.mean([v["loss"] for v in losses[:2]]), np.mean([v["loss"] for v in losses[-2:]])
    assert last < 0.9 * first, [v["loss"] for v in losses]
    assert losses[-1]["mse"] < losses[0]["mse"]
    run = tmp_path / "run"
    for name in ("best.pt", "last.pt"):
        model, metadata = load_pointscore_checkpoint(run / name)
        assert metadata["checkpoint_format"] == "aograsp_drake"
        assert metadata["user"]["config"]["mode"] == "finetune"
        assert "git_commit" in metadata["user"] and "data_manifest_sha256" in metadata["user"]
    assert load_pointscore_checkpoint(run / "best.pt")[1]["user"]["best"]["metrics"]["val"]["clouds"] == 1
    # Every validation's weights stay, with their metrics (best.pt is one of them).
    validated = sorted((run / "validated").glob("step_*.pt"))
    assert [path.name for path in validated] == ["step_000002.pt", "step_000004.pt"]
    best_step = load_pointscore_checkpoint(run / "best.pt")[1]["user"]["best"]["step"]
    best_weights = torch.load(run / "best.pt", weights_only=True)
    same = torch.load(run / "validated" / f"step_{best_step:06d}.pt", weights_only=True)
    assert all(torch.equal(best_weights[k], same[k]) for k in best_weights if k != METADATA_KEY)
    metrics = load_pointscore_checkpoint(validated[0])[1]["user"]["validation"]["val"]
    assert 0.0 <= metrics["average_precision"] <= 1.0
    with (run / "metrics.csv").open(newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert [int(r["step"]) for r in rows if r["train_loss"]] == list(range(1, 5))
    assert sum(1 for r in rows if r["val_fscore"]) == 2  # one validation per epoch
    assert (run / "curves.png").stat().st_size > 1000 and (run / "train_state.pt").is_file()


def test_resume_continues_from_the_saved_step_exactly(tmp_path):
    # 3 items, batch 1: the interruption after step 2 falls in the middle of epoch 0.
    items = HandleBlobDataset(3, "finetune")
    uninterrupted = small_config(tmp_path, out=str(tmp_path / "straight"), max_steps=3, batch_size=1)
    train(uninterrupted, items, {}, log=quiet)
    first_part = small_config(tmp_path, out=str(tmp_path / "split"), max_steps=2, batch_size=1)
    assert train(first_part, items, {}, log=quiet)["step"] == 2
    steps_after_resume = []
    resumed = small_config(
        tmp_path, out=str(tmp_path / "split"), max_steps=3, resume=True, lr=5.0, batch_size=1
    )  # lr is a training setting: the saved one is kept
    summary = train(
        resumed, items, {}, log=quiet, step_callback=lambda step, values: steps_after_resume.append(step)
    )
    assert steps_after_resume == [3] and summary["step"] == 3 and summary["epoch"] == 1
    assert torch.load(tmp_path / "split" / "train_state.pt", weights_only=False)["batch_in_epoch"] == 0
    straight = torch.load(tmp_path / "straight" / "train_state.pt", weights_only=False)
    split = torch.load(tmp_path / "split" / "train_state.pt", weights_only=False)
    assert split["config"]["lr"] == 1e-3  # a resumed run keeps its training hyperparameters
    for key, value in straight["model"].items():
        assert torch.equal(value, split["model"][key]), key
    assert straight["optimizer"]["state"][0]["step"] == split["optimizer"]["state"][0]["step"] == 3
    with (tmp_path / "split" / "metrics.csv").open(newline="") as stream:
        assert [int(row["step"]) for row in csv.DictReader(stream)] == [1, 2, 3]


def test_resume_of_a_run_saved_before_a_setting_existed_uses_its_default(tmp_path):
    items = HandleBlobDataset(4, "finetune")
    train(small_config(tmp_path, max_steps=1, batch_size=1), items, {}, log=quiet)
    state_path = tmp_path / "run" / "train_state.pt"
    state = torch.load(state_path, weights_only=False)
    del state["config"]["closed_weight"]  # as in runs saved before the setting was added
    torch.save(state, state_path)
    messages = []
    summary = train(
        small_config(tmp_path, max_steps=2, batch_size=1, resume=True, closed_weight=3.0),
        items,
        {},
        log=messages.append,
    )
    assert summary["step"] == 2
    assert torch.load(state_path, weights_only=False)["config"]["closed_weight"] == 1.0
    assert any("keeping the saved closed_weight" in message for message in messages)


def test_pretrain_siamese_runs_and_init_feeds_finetuning(tmp_path):
    pretrain_values = []
    config = small_config(tmp_path, mode="pretrain", out=str(tmp_path / "pre"), max_steps=2, batch_size=1)
    summary = train(
        config,
        HandleBlobDataset(2, "pretrain"),
        {"val": HandleBlobDataset(1, "pretrain", seed=3)},
        log=quiet,
        step_callback=lambda step, values: pretrain_values.append(values),
    )
    assert summary["step"] == 2 and all(set(v) == {"loss", "hc"} and v["loss"] > 0 for v in pretrain_values)
    pretrained, _ = load_pointscore_checkpoint(tmp_path / "pre" / "best.pt")
    finetune_values = []
    finetune = small_config(
        tmp_path,
        out=str(tmp_path / "fine"),
        init=str(tmp_path / "pre"),
        max_steps=1,
        lr=0.0,
        weight_decay=0.0,
        batch_size=1,
        contrastive=True,
    )
    train(
        finetune,
        HandleBlobDataset(1, "finetune"),
        {},
        log=quiet,
        step_callback=lambda step, values: finetune_values.append(values),
    )
    # Contrastive fine-tuning: 3 L_HC + 1 L_MSE on two augmented copies of the cloud.
    (values,) = finetune_values
    assert values["loss"] == pytest.approx(3 * values["hc"] + values["mse"], rel=1e-5) and values["hc"] > 0
    finetuned, _ = load_pointscore_checkpoint(tmp_path / "fine" / "last.pt")
    # lr 0: the weights are the pre-trained ones (only BatchNorm running statistics move).
    for (name, a), b in zip(pretrained.named_parameters(), finetuned.parameters()):
        assert torch.equal(a, b), name
    # The loss weights are settings of the run.
    weighted_values = []
    weighted = dataclasses.replace(finetune, out=str(tmp_path / "weighted"), hc_weight=0.5, mse_weight=40.0)
    train(
        weighted,
        HandleBlobDataset(1, "finetune"),
        {},
        log=quiet,
        step_callback=lambda step, values: weighted_values.append(values),
    )
    (values,) = weighted_values
    assert values["loss"] == pytest.approx(0.5 * values["hc"] + 40.0 * values["mse"], rel=1e-5)


def test_cli_reports_a_missing_dataset_clearly(tmp_path):
    result = run_cli(
        "aograsp_drake.train",
        "finetune",
        "--data",
        str(tmp_path / "absent"),
        "--out",
        str(tmp_path / "run"),
        timeout=120,
    )
    assert result.returncode == 2
    assert "error:" in result.stderr and (
        "not a directory" in result.stderr or "AOGraspDataset" in result.stderr
    )
    with pytest.raises(TrainingError, match="no train_state.pt"):
        train(small_config(tmp_path, resume=True), HandleBlobDataset(1, "finetune"), {}, log=quiet)
    (tmp_path / "not_a_dataset").mkdir()  # a folder, but no generated dataset in it
    result = run_cli(
        "aograsp_drake.train",
        "finetune",
        "--data",
        str(tmp_path / "not_a_dataset"),
        "--out",
        str(tmp_path / "run2"),
        timeout=120,
    )
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "not a generated dataset (no manifest.json" in result.stderr


def test_every_numeric_setting_is_range_checked(tmp_path):
    """Each number of a run's config set to -2 stops the run with one line naming the field
    before any data is read; the defaults pass."""
    config = TrainConfig(mode="finetune", data=str(tmp_path), out=str(tmp_path / "run"))
    numeric = [  # int, float, and their `| None` (unset) forms
        f.name for f in dataclasses.fields(config) if {int, float} & {f.type, *typing.get_args(f.type)}
    ]
    assert "epochs" in numeric and "max_minutes" in numeric
    for name in numeric:
        with pytest.raises(TrainingError, match=f"^{name}: must be"):
            train(dataclasses.replace(config, **{name: -2}), HandleBlobDataset(1, "finetune"), {}, log=quiet)
