"""Training of the AO-Grasp point predictor: Siamese pre-training and heatmap fine-tuning.

- pretrain: the backbone (PointScoreNet.point_features) on pairs of views of one object state,
  shared weights (both views go through the same network in one batch), loss L_HC only.
- finetune: backbone + head on per-point targets (dense heatmaps, or binary labels for the
  ablation) with 3·L_HC + 1·L_MSE. The dataset's fine-tuning items are single clouds, so the
  pair for L_HC is two independently augmented copies of the same cloud, matched through the
  source point each output point came from; an item that carries its own second view
  ("points_b", "matches") uses that instead. `contrastive=False` trains with MSE alone.

Interruptible by design (a background run may be killed at any moment):
- RUN_DIR/train_state.pt holds everything needed to continue (model, optimizer, scheduler,
  RNG states, step, epoch, position in the epoch, best metric, config), written atomically
  (temporary file + os.replace) every epoch, every `checkpoint_minutes`, at the end, and on
  SIGINT/SIGTERM. `resume=True` continues from the saved step exactly: the batch order of an
  epoch comes from a generator seeded by (seed, epoch), each sample's augmentation from
  (seed, epoch, sample index), and dropout and the loss's pair sampling from (seed, step), so a
  resumed run sees the same batches, augmentations and draws as an uninterrupted one.
- RUN_DIR/last.pt and RUN_DIR/best.pt are published-format checkpoints
  (checkpoint.save_pointscore_checkpoint) with metadata: config, data manifest hash, git commit,
  step, and the validation metrics that made them best.
- RUN_DIR/metrics.csv (one row per log interval and per validation) and RUN_DIR/curves.png.
"""

import contextlib
import csv
import dataclasses
import hashlib
import json
import math
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import torch

from aograsp_drake.atomic_io import atomic_output
from aograsp_drake.learning.augment import (
    AugmentationConfig,
    augment_cloud,
    centre,
    remap_matches,
    self_matches,
)
from aograsp_drake.learning.checkpoint import load_pointscore_checkpoint, save_pointscore_checkpoint
from aograsp_drake.learning.losses import (
    DEFAULT_MARGIN_NEG,
    DEFAULT_MARGIN_POS,
    DEFAULT_NUM_NEGATIVES,
    DEFAULT_NUM_PAIRS,
    HC_WEIGHT,
    MSE_WEIGHT,
    finetune_loss,
    hardest_contrastive_loss,
    heatmap_mse_loss,
)
from aograsp_drake.learning.metrics import PointScoreMetrics
from aograsp_drake.learning.pointscore_net import PointScoreNet
from aograsp_drake.settings_checks import range_problems

MODES = ("pretrain", "finetune")
EVAL_SPLITS = ("val", "test")
LR_SCHEDULES = ("constant", "cosine")
STATE_NAME = "train_state.pt"
LAST_NAME = "last.pt"
BEST_NAME = "best.pt"
VALIDATED_DIR = "validated"  # the weights of every validation, validated/step_000123.pt
METRICS_NAME = "metrics.csv"
CURVES_NAME = "curves.png"
STATE_FORMAT_VERSION = 1
REPO_ROOT = Path(__file__).resolve().parents[2]
# Exponential-average weight of the training loss used to pick best.pt when nothing is held out.
_LOSS_EMA = 0.9
_SPEED_WARMUP_STEPS = 1  # the first step pays one-off allocation costs; not timed
_SPEED_TIMED_STEPS = 2


@dataclasses.dataclass
class TrainConfig:
    """Every setting of a run (saved in train_state.pt and in the checkpoints' metadata)."""

    mode: str
    data: str
    out: str
    resume: bool = False
    init: str | None = None
    epochs: int = 100
    batch_size: int = 16
    lr: float = 1e-4
    weight_decay: float = 1e-5
    warmup_steps: int = 0
    # "constant" (after the warm-up) or "cosine": from lr down to lr_final_fraction·lr at
    # max_steps, so that a fixed step budget ends on small updates rather than mid-swing.
    lr_schedule: str = "constant"
    lr_final_fraction: float = 0.05
    max_minutes: float | None = None
    max_steps: int | None = None
    checkpoint_minutes: float = 5.0
    val_minutes: float = 30.0
    # Validate every this many steps instead of every val_minutes: the steps validated, and so
    # the checkpoint that best.pt keeps, then do not depend on the machine's speed.
    val_every_steps: int | None = None
    val_max_clouds: int = 256
    # The held-out splits validated (and so seen) during training; best.pt is chosen on "val".
    # ("val",) keeps the test categories out of every training-time decision.
    eval_splits: tuple[str, ...] = EVAL_SPLITS
    log_every: int = 10
    labels: str = "dense"
    contrastive: bool = True
    hc_weight: float = HC_WEIGHT  # fine-tuning loss hc_weight·L_HC + mse_weight·L_MSE (paper: 3, 1)
    mse_weight: float = MSE_WEIGHT
    # Fine-tuning draws (default: every item once per epoch). closed_weight: sampling weight of
    # closed-state clouds relative to open ones (closed states are a tenth of the clouds and
    # their only positives are handles); balance_categories: every category drawn equally often.
    closed_weight: float = 1.0
    balance_categories: bool = False
    # States with fewer successful grasp trials than this are not drawn at all: a closed state
    # whose handle is recessed or absent has an (almost) empty heatmap, and drawing it often
    # (closed_weight) teaches "score nothing on closed objects" louder than any handle.
    min_state_positives: int = 0
    num_points: int = 4096
    num_pairs: int = DEFAULT_NUM_PAIRS
    num_negatives: int = DEFAULT_NUM_NEGATIVES
    margin_pos: float = DEFAULT_MARGIN_POS
    margin_neg: float = DEFAULT_MARGIN_NEG
    augment: bool = True
    depth_noise_std: float = 0.002
    max_dropout: float = 0.2
    max_roll_deg: float = 10.0
    centre_offset_std: float = 0.005
    seed: int = 0
    device: str = "auto"
    threads: int | None = None
    progress: bool = True

    # Settings a resumed run may change; everything else comes from the saved state.
    RUN_LIMITS = (
        "epochs",
        "max_minutes",
        "max_steps",
        "checkpoint_minutes",
        "val_minutes",
        "val_every_steps",
        "val_max_clouds",
        "log_every",
        "device",
        "threads",
        "progress",
        "resume",
        "data",
        "out",
    )

    def augmentation(self) -> AugmentationConfig:
        return AugmentationConfig(
            num_points=self.num_points,
            depth_noise_std=self.depth_noise_std,
            max_dropout=self.max_dropout,
            max_roll_deg=self.max_roll_deg,
            centre_offset_std=self.centre_offset_std,
            enabled=self.augment,
        )

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


class TrainingError(RuntimeError):
    """A run that cannot start (bad data directory, missing generator, inconsistent resume)."""


# ---------------------------------------------------------------------------------------------
# Data


# What `open_generated_dataset` raises for a folder that holds no usable split.
NOT_A_DATASET_ERRORS = (FileNotFoundError, KeyError, ValueError)


def open_generated_dataset(root: str | os.PathLike, split: str, mode: str):
    """`aograsp_drake.datagen.dataset.AOGraspDataset(root, split, mode)`, imported lazily so
    that the learning code does not depend on the generator being installed."""
    try:
        from aograsp_drake.datagen.dataset import AOGraspDataset
    except ImportError as error:
        raise TrainingError(
            "training on a generated dataset needs aograsp_drake.datagen.dataset.AOGraspDataset, "
            f"which cannot be imported ({error}); generate/install the dataset code first"
        ) from error
    return AOGraspDataset(root, split, mode)


def _sample_rng(seed: int, epoch: int, index: int) -> np.random.Generator:
    return np.random.default_rng([seed, epoch, index])


def _as_points(value) -> np.ndarray:
    return np.asarray(value.numpy() if isinstance(value, torch.Tensor) else value, dtype=np.float32)


class TrainingSamples(torch.utils.data.Dataset):
    """A dataset's items turned into augmented network inputs, reproducibly per (epoch, index).

    finetune items -> {"points", "target", "heatmap"} (+ "points_b", "matches", and "target_b"
    when the second view is a copy of the same cloud, for contrastive fine-tuning);
    pretrain items -> {"points", "points_b", "matches"}. Points are centred, num_points long.
    """

    def __init__(self, items: torch.utils.data.Dataset, config: TrainConfig, train: bool):
        self.items = items
        self.mode = config.mode
        self.seed = config.seed
        self.label_key = "binary" if config.labels == "binary" else "heatmap"
        self.contrastive = config.contrastive and train  # held-out metrics need single clouds
        self.augmentation = (
            config.augmentation() if train else dataclasses.replace(config.augmentation(), enabled=False)
        )
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, index: int) -> dict:
        item = self.items[index]
        rng = _sample_rng(self.seed, self.epoch, index)
        if self.mode == "pretrain" or "points_a" in item:
            return self._view_pair(item, rng)
        points_source = _as_points(item["points"])
        points, source = augment_cloud(points_source, rng, self.augmentation)
        heatmap = _as_points(item["heatmap"])
        sample = {
            "points": torch.from_numpy(points),
            "target": torch.from_numpy(_as_points(item[self.label_key])[source]),
            "heatmap": torch.from_numpy(heatmap[source]),
        }
        if self.contrastive:
            if "points_b" in item and "matches" in item:
                points_b, source_b = augment_cloud(_as_points(item["points_b"]), rng, self.augmentation)
                matches = remap_matches(
                    np.asarray(item["matches"]), source, len(points_source), source_b, len(item["points_b"])
                )
            else:
                points_b, source_b = augment_cloud(points_source, rng, self.augmentation)
                matches = self_matches(source, source_b, len(points_source))
                sample["target_b"] = torch.from_numpy(_as_points(item[self.label_key])[source_b])
            sample["points_b"] = torch.from_numpy(points_b)
            sample["matches"] = torch.from_numpy(matches)
        return sample

    def _view_pair(self, item: dict, rng: np.random.Generator) -> dict:
        source_a, source_b = _as_points(item["points_a"]), _as_points(item["points_b"])
        points_a, index_a = augment_cloud(source_a, rng, self.augmentation)
        points_b, index_b = augment_cloud(source_b, rng, self.augmentation)
        matches = remap_matches(np.asarray(item["matches"]), index_a, len(source_a), index_b, len(source_b))
        return {
            "points": torch.from_numpy(points_a),
            "points_b": torch.from_numpy(points_b),
            "matches": torch.from_numpy(matches),
        }


def collate_samples(samples: Sequence[dict]) -> dict:
    """Stack per-point tensors; matches stay a list (their count differs per item)."""
    batch = {}
    for key in samples[0]:
        values = [sample[key] for sample in samples]
        batch[key] = values if key == "matches" else torch.stack(values)
    return batch


def epoch_batches(
    num_items: int, batch_size: int, seed: int, epoch: int, weights: Sequence[float] | None = None
) -> list[list[int]]:
    """The batches of one epoch: a permutation seeded by (seed, epoch), cut into batch_size
    chunks (the last may be smaller, so that tiny datasets still train). With per-item
    `weights`, the epoch is num_items draws with replacement in proportion to them instead."""
    generator = torch.Generator().manual_seed(seed * 1_000_003 + epoch)
    if weights is None:
        order = torch.randperm(num_items, generator=generator).tolist()
    else:
        weights = torch.as_tensor(weights, dtype=torch.float64)
        if weights.shape != (num_items,) or not bool(torch.all(weights >= 0)) or not bool(weights.sum() > 0):
            raise TrainingError(f"epoch weights must be {num_items} non-negative numbers, not all 0")
        order = torch.multinomial(weights, num_items, replacement=True, generator=generator).tolist()
    return [order[start : start + batch_size] for start in range(0, num_items, batch_size)]


def item_labels(items: torch.utils.data.Dataset, key: str) -> list:
    """A label ("state", "category", "positives") of every item, from the index when the dataset has one
    (AOGraspDataset.item_labels, no shard read) or else from the items themselves."""
    if hasattr(items, "item_labels"):
        return list(items.item_labels(key))
    return [items[index][key] for index in range(len(items))]


def sampling_weights(items: torch.utils.data.Dataset, config: TrainConfig) -> list[float] | None:
    """Per-item epoch weights for config.closed_weight, config.min_state_positives and
    config.balance_categories, or None (a plain permutation). With balancing, each category's
    weights sum to the same total."""
    if config.mode != "finetune" or (
        config.closed_weight == 1.0 and not config.balance_categories and config.min_state_positives <= 0
    ):
        return None
    if config.closed_weight < 0:
        raise TrainingError(f"closed_weight must be >= 0, got {config.closed_weight}")
    states = item_labels(items, "state")
    weights = np.array([config.closed_weight if state == "closed" else 1.0 for state in states])
    if config.min_state_positives > 0:
        weights[np.array(item_labels(items, "positives")) < config.min_state_positives] = 0.0
        if not weights.any():
            raise TrainingError(
                f"no training state has min_state_positives={config.min_state_positives} "
                "successful grasp trials"
            )
    if config.balance_categories:
        categories = np.array(item_labels(items, "category"))
        for category in np.unique(categories):
            members = categories == category
            total = weights[members].sum()
            weights[members] = weights[members] / total if total > 0 else 0.0
        weights *= len(weights) / weights.sum()
    return weights.tolist()


def _step_seed(seed: int, step: int) -> int:
    return (seed * 2_654_435_761 + step * 40_503 + 1) % (2**63)


# ---------------------------------------------------------------------------------------------
# Steps


def training_losses(
    model: PointScoreNet,
    batch: dict,
    config: TrainConfig,
    generator: torch.Generator | None,
    device: torch.device,
) -> dict[str, torch.Tensor]:
    """{"loss", and its parts "hc" / "mse" where used} for one batch (model in train mode)."""
    points = batch["points"].to(device)
    has_pair = "points_b" in batch
    if has_pair:
        # Siamese with shared weights: both views in one pass (BatchNorm sees both).
        both = torch.cat([points, batch["points_b"].to(device)])
        features = model.point_features(both)
        features_a, features_b = features[: len(points)], features[len(points) :]
        hc = hardest_contrastive_loss(
            features_a,
            features_b,
            batch["matches"],
            config.num_pairs,
            config.num_negatives,
            config.margin_pos,
            config.margin_neg,
            generator=generator,
        )
    else:
        features_a = model.point_features(points)
        hc = None
    if config.mode == "pretrain":
        return {"loss": hc, "hc": hc}
    target = batch["target"].to(device)
    if "target_b" in batch:
        # The second view is an augmented copy of the same labelled cloud: both feed the MSE.
        scores = model.scores_from_features(features)
        mse = heatmap_mse_loss(scores, torch.cat([target, batch["target_b"].to(device)]))
    else:
        mse = heatmap_mse_loss(model.scores_from_features(features_a), target)
    losses = {"loss": finetune_loss(mse, hc, config.hc_weight, config.mse_weight), "mse": mse}
    if hc is not None:
        losses["hc"] = hc
    return losses


def synthetic_clouds(batch: int, num_points: int, seed: int = 0) -> torch.Tensor:
    """Centred clouds (batch, num_points, 3) on box-like surfaces ~0.5 m across, for timing."""
    rng = np.random.default_rng(seed)
    faces = rng.integers(0, 3, size=(batch, num_points))
    points = rng.uniform(-0.25, 0.25, size=(batch, num_points, 3))
    np.put_along_axis(points, faces[..., None], -0.25, axis=2)  # points on three visible faces
    return torch.from_numpy(centre(points.reshape(-1, 3)).reshape(batch, num_points, 3))


def measure_training_speed(
    batch_size: int = 16,
    num_points: int = 4096,
    steps: int = _SPEED_TIMED_STEPS,
    device: str | torch.device = "cpu",
    pairs: bool = False,
) -> dict[str, float]:
    """Speed of finetune-style training steps (forward, MSE backward, Adam step) on synthetic
    clouds; with pairs=True each sample is a view pair through the Siamese network (the cost of
    pretraining and of contrastive fine-tuning). One untimed warm-up step first.

    Returns {"samples_per_s": wall-clock rate, "samples_per_cpu_s": samples per second of this
    process's CPU time (all threads summed; steadier than wall time on a shared machine),
    "seconds_per_step": wall seconds per step}.
    """
    device = torch.device(device)
    model = PointScoreNet().to(device).train()
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-4)
    views = 2 if pairs else 1
    clouds = synthetic_clouds(batch_size * views, num_points).to(device)
    target = torch.zeros(clouds.shape[:2], device=device)
    wall = cpu = 0.0
    for step in range(_SPEED_WARMUP_STEPS + steps):
        if device.type == "cuda":
            torch.cuda.synchronize(device)
        start, start_cpu = time.perf_counter(), time.process_time()
        loss = heatmap_mse_loss(model(clouds), target)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        if device.type == "cuda":
            torch.cuda.synchronize(device)
        if step >= _SPEED_WARMUP_STEPS:
            wall += time.perf_counter() - start
            cpu += time.process_time() - start_cpu
    return {
        "samples_per_s": batch_size * steps / wall,
        "samples_per_cpu_s": batch_size * steps / cpu,
        "seconds_per_step": wall / steps,
    }


def _finite_or_none(value):
    """value with every NaN/inf float replaced by None (checkpoint metadata is strict JSON; a
    split without positive points has no average precision)."""
    if isinstance(value, dict):
        return {key: _finite_or_none(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_none(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _finetune_selection_value(metrics: dict) -> float:
    """best.pt's criterion in fine-tuning: the val average precision of the point scores, ties
    broken by the top-1 rate (both in [0, 1]). Not the F-score at 0.5: while the scores stay
    under-confident a handful of points crossing 0.5 decides F; a run of ours went from
    F 0.005 / AP 0.38 / top-1 47.7 % at one validation to F 0.021 / AP 0.26 / top-1 32.8 % at
    the next, and F kept the worse weights."""
    value = metrics.get("average_precision", float("nan"))
    if not math.isfinite(value):
        value = 0.0
    return value + 1e-3 * metrics["top1_positive_rate"]


@torch.no_grad()
def evaluate(
    model: PointScoreNet,
    samples: TrainingSamples,
    config: TrainConfig,
    device: torch.device,
    groups: Sequence[str] | None = None,
    calibrated_threshold: float | str | None = None,
) -> dict:
    """Validation of one held-out split, in eval mode, on at most val_max_clouds clouds spread
    evenly over the split. finetune: point-score metrics against heatmap > 0 (whatever the
    training labels, so the ablations are scored alike); pretrain: the mean L_HC with fixed draws.
    `groups` (finetune; a label per item, e.g. its joint state): the same clouds' metrics also
    per label, under "groups" {label: metrics}. `calibrated_threshold` (finetune): metrics at
    that score threshold too (`PointScoreMetrics.compute`); "own" takes this split's best-F
    threshold over all its clouds, for the groups as well."""
    was_training = model.training
    model.eval()
    count = len(samples)
    chosen = (
        np.unique(np.linspace(0, count - 1, min(count, config.val_max_clouds)).round().astype(int))
        if count
        else []
    )
    try:
        metrics = PointScoreMetrics()
        by_group: dict[str, PointScoreMetrics] = {}
        hc_values = []
        generator = torch.Generator().manual_seed(config.seed)
        for start in range(0, len(chosen), config.batch_size):
            indices = [int(i) for i in chosen[start : start + config.batch_size]]
            batch = collate_samples([samples[i] for i in indices])
            points = batch["points"].to(device)
            if config.mode == "pretrain":
                features = model.point_features(torch.cat([points, batch["points_b"].to(device)]))
                hc = hardest_contrastive_loss(
                    features[: len(points)],
                    features[len(points) :],
                    batch["matches"],
                    config.num_pairs,
                    config.num_negatives,
                    config.margin_pos,
                    config.margin_neg,
                    generator=generator,
                )
                hc_values.append(float(hc) * len(points))
            else:
                scores, heatmap = model(points), batch["heatmap"].to(device)
                metrics.update(scores, heatmap)
                for row, index in enumerate(indices if groups is not None else ()):
                    by_group.setdefault(groups[index], PointScoreMetrics()).update(scores[row], heatmap[row])
    finally:
        model.train(was_training)
    if config.mode == "pretrain":
        return {"hc": sum(hc_values) / len(chosen) if len(chosen) else float("nan"), "clouds": len(chosen)}
    if calibrated_threshold == "own":
        calibrated_threshold = metrics.compute()["best_threshold"]
    result = metrics.compute(calibrated_threshold)
    if groups is not None:
        result["groups"] = {
            label: by_group[label].compute(calibrated_threshold) for label in sorted(by_group)
        }
    return result


# ---------------------------------------------------------------------------------------------
# Files


def _atomic_torch_save(obj, path: Path) -> None:
    with atomic_output(path) as stream:
        torch.save(obj, stream)


def manifest_sha256(data_dir: str | os.PathLike) -> str | None:
    """sha256 of DATA/manifest.json, or None when the dataset has none."""
    manifest = Path(data_dir) / "manifest.json"
    if not manifest.is_file():
        return None
    return hashlib.sha256(manifest.read_bytes()).hexdigest()


def git_commit() -> str | None:
    """HEAD of the repository this code runs from (+ "-dirty" with uncommitted changes), or None."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, timeout=10
        )
        if head.returncode != 0:
            return None
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            timeout=10,
        )
        return head.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return None


def metric_columns() -> list[str]:
    columns = ["step", "epoch", "wall_minutes", "lr", "train_loss", "train_hc", "train_mse", "samples_per_s"]
    for split in EVAL_SPLITS:
        columns += [f"{split}_{name}" for name in ("fscore", "accuracy", "precision", "recall", "top1", "hc")]
    return columns


class MetricsLog:
    """RUN_DIR/metrics.csv: rows appended and flushed as they come; on resume, rows logged after
    the restored step (written before the interruption, never checkpointed) are dropped."""

    def __init__(self, path: Path, resume_step: int | None):
        self.path = path
        self.columns = metric_columns()
        rows = []
        if resume_step is not None and path.is_file():
            with path.open(newline="") as stream:
                rows = [row for row in csv.DictReader(stream) if int(row["step"]) <= resume_step]
        with path.open("w", newline="") as stream:
            writer = csv.DictWriter(stream, fieldnames=self.columns)
            writer.writeheader()
            writer.writerows({key: row.get(key, "") for key in self.columns} for row in rows)

    def append(self, row: dict) -> None:
        with self.path.open("a", newline="") as stream:
            csv.DictWriter(stream, fieldnames=self.columns).writerow(
                {key: ("" if row.get(key) is None else row[key]) for key in self.columns}
            )

    def rows(self) -> list[dict]:
        with self.path.open(newline="") as stream:
            return list(csv.DictReader(stream))


def plot_curves(metrics_csv: Path, out_png: Path) -> None:
    """Training loss (and its parts) and held-out F-score (or L_HC for pretrain) against step."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    with metrics_csv.open(newline="") as stream:
        rows = list(csv.DictReader(stream))

    def series(column):
        pairs = [(int(row["step"]), float(row[column])) for row in rows if row.get(column) not in (None, "")]
        return ([p[0] for p in pairs], [p[1] for p in pairs])

    figure, (loss_axes, eval_axes) = plt.subplots(1, 2, figsize=(11, 4))
    for column, label in (("train_loss", "loss"), ("train_hc", "L_HC"), ("train_mse", "L_MSE")):
        steps, values = series(column)
        if steps:
            loss_axes.plot(steps, values, label=label)
    loss_axes.set(xlabel="step", ylabel="training loss", yscale="log", title="training loss")
    for split in EVAL_SPLITS:
        for column, label in (
            (f"{split}_fscore", f"{split} F-score"),
            (f"{split}_top1", f"{split} top-1 on positive"),
            (f"{split}_hc", f"{split} L_HC"),
        ):
            steps, values = series(column)
            if steps:
                eval_axes.plot(steps, values, marker="o", label=label)
    eval_axes.set(xlabel="step", title="held-out")
    for axes in (loss_axes, eval_axes):
        if axes.get_legend_handles_labels()[0]:
            axes.legend()
        axes.grid(alpha=0.3)
    figure.tight_layout()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    tmp = out_png.with_name(f".{out_png.name}.tmp.png")
    figure.savefig(tmp, dpi=100)
    plt.close(figure)
    os.replace(tmp, out_png)


# ---------------------------------------------------------------------------------------------
# The run


def _resolve_device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise TrainingError("--device cuda was asked for but torch sees no CUDA device")
    return torch.device(name)


def _default_threads() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


def _rng_state(device: torch.device) -> dict:
    state = {"torch": torch.get_rng_state(), "numpy": np.random.get_state(), "python": random.getstate()}
    if device.type == "cuda":
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def _restore_rng_state(state: dict, device: torch.device) -> None:
    torch.set_rng_state(state["torch"])
    np.random.set_state(state["numpy"])
    random.setstate(state["python"])
    if device.type == "cuda" and "cuda" in state:
        torch.cuda.set_rng_state_all(state["cuda"])


def _lr_factor(config: TrainConfig) -> Callable[[int], float]:
    """The learning-rate multiplier of each step: a linear warm-up, then constant or cosine."""
    warmup, schedule = config.warmup_steps, config.lr_schedule
    final, total = config.lr_final_fraction, config.max_steps

    def factor(step: int) -> float:
        if warmup > 0 and step < warmup:
            return (step + 1) / warmup
        if schedule != "cosine":
            return 1.0
        progress = min(1.0, (step - warmup) / max(1, total - warmup))
        return final + (1.0 - final) * 0.5 * (1.0 + math.cos(math.pi * progress))

    return factor


def _resolve_init(path: str) -> Path:
    """--init accepts a checkpoint file or a run directory (its best.pt, else last.pt)."""
    init = Path(path)
    if init.is_dir():
        for name in (BEST_NAME, LAST_NAME):
            if (init / name).is_file():
                return init / name
        raise TrainingError(f"--init {init}: a directory without {BEST_NAME} or {LAST_NAME}")
    return init


class _StopRequest:
    """SIGINT/SIGTERM set a flag; the loop saves a checkpoint after the current step and stops."""

    def __init__(self):
        self.signal_name = None
        self._previous = {}

    def __enter__(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            # Not the main thread: no signal handling, the run still works.
            with contextlib.suppress(ValueError):
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        if self.signal_name is not None:  # a second signal: stop now
            raise KeyboardInterrupt
        self.signal_name = signal.Signals(signum).name

    def __exit__(self, *exc):
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        return False


def _load_train_state(run_dir: Path) -> dict:
    path = run_dir / STATE_NAME
    if not path.is_file():
        raise TrainingError(f"--resume: no {STATE_NAME} in {run_dir}")
    state = torch.load(path, map_location="cpu", weights_only=False)  # our own file: RNG states need pickling
    if state.get("format_version") != STATE_FORMAT_VERSION:
        raise TrainingError(f"{path}: unsupported train-state format {state.get('format_version')!r}")
    return state


def _merged_resume_config(saved: dict, requested: TrainConfig, log: Callable[[str], None]) -> TrainConfig:
    # A setting newer than the saved run takes its default: the behaviour the run was trained with.
    defaults = {field.name: field.default for field in dataclasses.fields(TrainConfig)}
    merged = {**defaults, **saved}
    for name in TrainConfig.RUN_LIMITS:
        merged[name] = getattr(requested, name)
    requested_values = requested.to_dict()
    changed = [
        name
        for name, value in requested_values.items()
        if name not in TrainConfig.RUN_LIMITS and name != "init" and value != merged[name]
    ]
    if changed:
        log(f"resume: keeping the saved {', '.join(changed)} (only run limits can change on resume)")
    return TrainConfig(**{key: merged[key] for key in requested_values})


def _range_problems(config: TrainConfig) -> list[str]:
    """The numbers of `config` outside their range, each naming its field (None: unset)."""
    return range_problems(
        config,
        positive=("checkpoint_minutes", "val_minutes", "num_points", "max_minutes"),
        # lr 0: the weights stay as they are (a run that only validates).
        non_negative=(
            "lr",
            "weight_decay",
            "warmup_steps",
            "val_max_clouds",
            "hc_weight",
            "mse_weight",
            "min_state_positives",
            "margin_pos",
            "margin_neg",
            "depth_noise_std",
            "max_roll_deg",
            "centre_offset_std",
            "closed_weight",
            "seed",
        ),
        at_least=dict.fromkeys(
            (
                "epochs",
                "batch_size",
                "log_every",
                "num_pairs",
                "num_negatives",
                "max_steps",
                "val_every_steps",
                "threads",
            ),
            1,
        ),
        within={"lr_final_fraction": (0.0, 1.0), "max_dropout": (0.0, 1.0)},
    )


def _config_for_run(config: TrainConfig, log: Callable[[str], None]) -> tuple[TrainConfig, dict | None]:
    """The checked config the run goes on with and, when resuming, its saved train state (whose
    training settings win over the requested ones)."""
    if config.mode not in MODES:
        raise TrainingError(f"mode must be one of {MODES}, got {config.mode!r}")
    if config.labels not in ("dense", "binary"):
        raise TrainingError(f"labels must be 'dense' or 'binary', got {config.labels!r}")
    if config.lr_schedule not in LR_SCHEDULES:
        raise TrainingError(f"lr_schedule must be one of {LR_SCHEDULES}, got {config.lr_schedule!r}")
    if config.lr_schedule == "cosine" and not config.max_steps:
        raise TrainingError("lr_schedule 'cosine' decays over max_steps: set max_steps")
    unknown = [split for split in config.eval_splits if split not in EVAL_SPLITS]
    if unknown:
        raise TrainingError(f"eval_splits must be among {EVAL_SPLITS}, got {', '.join(map(str, unknown))}")
    problems = _range_problems(config)
    if problems:
        raise TrainingError(problems[0])
    if not config.resume:
        return config, None
    saved_state = _load_train_state(Path(config.out))
    return _merged_resume_config(saved_state["config"], config, log), saved_state


def _open_datasets(
    config: TrainConfig,
    train_items: torch.utils.data.Dataset | None,
    eval_items: dict[str, torch.utils.data.Dataset] | None,
    log: Callable[[str], None],
) -> tuple[torch.utils.data.Dataset, dict[str, torch.utils.data.Dataset]]:
    """The training items and the non-empty held-out splits: those given, or else config.data's."""
    if train_items is None:
        if not Path(config.data).is_dir():
            raise TrainingError(f"--data {config.data}: not a directory")
        try:
            train_items = open_generated_dataset(config.data, "train", config.mode)
        except NOT_A_DATASET_ERRORS as error:
            raise TrainingError(
                f"--data {config.data}: not a generated dataset ({error}); make one with "
                "`python -m aograsp_drake.datagen --out DIR ...`"
            ) from None
        eval_items = {}
        for split in config.eval_splits:
            try:
                eval_items[split] = open_generated_dataset(config.data, split, config.mode)
            except NOT_A_DATASET_ERRORS as error:
                log(f"no held-out split {split!r} ({type(error).__name__}: {error}); skipped")
    eval_items = {split: items for split, items in (eval_items or {}).items() if len(items) > 0}
    if len(train_items) == 0:
        raise TrainingError(f"the training split of {config.data} is empty")
    return train_items, eval_items


def _progress_bar(console, enabled: bool):
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        TextColumn("{task.fields[status]}"),
        console=console,
        disable=not enabled,
        transient=False,
    )


def _empty_interval() -> dict:
    """Sums over the steps since the last training row of metrics.csv."""
    return {"loss": 0.0, "hc": 0.0, "mse": 0.0, "steps": 0, "samples": 0, "seconds": 0.0}


class _TrainingRun:
    """One invocation of `train`: the model, optimizer and scheduler; the position in the data
    (step, epoch, batch_in_epoch); best.pt's record; the training-loss average; the files of
    RUN_DIR; and the clocks that make validations and checkpoints due. `train` calls its steps
    in order; the state lives here so that save_state can write all of it at any step."""

    def __init__(
        self,
        config: TrainConfig,
        train_items: torch.utils.data.Dataset,
        eval_items: dict[str, torch.utils.data.Dataset],
        device: torch.device,
        console,
        log: Callable[[str], None],
        step_callback: Callable[[int, dict], None] | None,
    ):
        self.config = config
        self.device = device
        self.console = console
        self.log = log
        self.step_callback = step_callback
        self.run_dir = Path(config.out)
        self.train_items = train_items
        self.train_samples = TrainingSamples(train_items, config, train=True)
        self.eval_samples = {
            split: TrainingSamples(items, config, train=False) for split, items in eval_items.items()
        }
        self.step, self.epoch, self.batch_in_epoch = 0, 0, 0
        self.best = {"value": None, "metrics": None, "step": None}
        self.loss_ema = None
        self.elapsed_before = 0.0  # seconds spent by the invocations this one resumes
        self.validated_at = None  # the step of the last validation
        self.steps_this_run = 0
        self.interval = _empty_interval()
        self.speed_samples = self.speed_seconds = 0.0
        self.speed_reported = False
        self.plotted_rows = 0
        self.loss_generator = torch.Generator()

    # -- setting up

    def build_or_resume_model(self, saved_state: dict | None) -> None:
        config = self.config
        torch.manual_seed(config.seed)  # reproducible initial weights
        self.model = PointScoreNet().to(self.device)
        self.optimizer = torch.optim.Adam(
            self.model.parameters(), lr=config.lr, weight_decay=config.weight_decay
        )
        self.scheduler = torch.optim.lr_scheduler.LambdaLR(self.optimizer, _lr_factor(config))
        if saved_state is not None:
            self._resume_from(saved_state)
        elif config.init:
            self._initialise_from(config.init)
        self.model.train()

    def _resume_from(self, state: dict) -> None:
        self.model.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.scheduler.load_state_dict(state["scheduler"])
        _restore_rng_state(state["rng"], self.device)
        self.step, self.epoch, self.batch_in_epoch = state["step"], state["epoch"], state["batch_in_epoch"]
        self.best, self.loss_ema = state["best"], state["loss_ema"]
        self.elapsed_before = state.get("elapsed_s", 0.0)
        self.log(
            f"resumed {self.run_dir} at step {self.step} (epoch {self.epoch}, batch {self.batch_in_epoch})"
        )

    def _initialise_from(self, init: str) -> None:
        init_path = _resolve_init(init)
        initial, init_metadata = load_pointscore_checkpoint(init_path, map_location="cpu")
        self.model.load_state_dict(initial.state_dict())
        self.log(f"initialised from {init_path} ({init_metadata['checkpoint_format']} checkpoint)")

    def open_run_dir(self, resumed: bool) -> None:
        """RUN_DIR with its metrics log (a resumed run's cut back to the restored step) and
        config.json, the metadata every checkpoint carries."""
        config = self.config
        self.run_dir.mkdir(parents=True, exist_ok=True)
        self.metrics_log = MetricsLog(self.run_dir / METRICS_NAME, self.step if resumed else None)
        self.static_metadata = {
            "config": config.to_dict(),
            "data_manifest_sha256": manifest_sha256(config.data) if Path(config.data).is_dir() else None,
            "git_commit": git_commit(),
            "torch": torch.__version__,
        }
        (self.run_dir / "config.json").write_text(json.dumps(self.static_metadata, indent=2, sort_keys=True))

    def log_run_plan(self) -> None:
        config, eval_samples = self.config, self.eval_samples
        selection = (
            "val average precision (then top-1)"
            if config.mode == "finetune" and "val" in eval_samples
            else ("val L_HC" if "val" in eval_samples else "training-loss average")
        )
        self.log(
            f"{config.mode}: {len(self.train_items)} training items, held out: "
            f"{', '.join(f'{k} {len(v)}' for k, v in eval_samples.items()) or 'none'}; device {self.device}, "
            f"{torch.get_num_threads()} threads; best.pt by {selection}"
        )

    def start(self) -> None:
        """Starts this invocation's clocks (max_minutes, val_minutes and checkpoint_minutes count
        from here) and lays out the batches of the current epoch."""
        self.run_start = time.monotonic()
        self.last_checkpoint = self.last_validation = time.monotonic()
        self.weights = sampling_weights(self.train_items, self.config)
        self.batches = self._batches_of_epoch()

    def _batches_of_epoch(self) -> list[list[int]]:
        config = self.config
        return epoch_batches(
            len(self.train_samples), config.batch_size, config.seed, self.epoch, self.weights
        )

    @contextlib.contextmanager
    def progress_shown(self):
        self.progress = _progress_bar(self.console, self.config.progress)
        with self.progress:
            self.progress_task = self.progress.add_task(
                f"{self.config.mode} epoch {self.epoch}",
                total=len(self.batches),
                completed=self.batch_in_epoch,
                status="",
            )
            yield

    # -- the loop

    def stop_reason(self, stop_request: _StopRequest) -> str | None:
        config = self.config
        if config.max_steps is not None and self.step >= config.max_steps:
            return f"max_steps {config.max_steps} reached"
        if self.epoch >= config.epochs:
            return f"{config.epochs} epochs done"
        if config.max_minutes is not None and time.monotonic() - self.run_start >= 60 * config.max_minutes:
            return f"max_minutes {config.max_minutes} reached"
        if stop_request.signal_name:
            return f"stopped by {stop_request.signal_name}"
        return None

    def train_one_batch(self) -> None:
        batch, losses, seconds = self.optimizer_step()
        values = {name: value.item() for name, value in losses.items()}
        samples = len(batch["points"])
        self.record_losses(values, samples, seconds)
        if self.step_callback is not None:
            self.step_callback(self.step, values)
        self.steps_this_run += 1
        self.report_speed_once(samples, seconds, pairs="points_b" in batch)
        self.progress.update(
            self.progress_task,
            advance=1,
            status=f"loss {values['loss']:.4f}  {samples / seconds:.2f} samples/s",
        )
        if self.step % self.config.log_every == 0:
            self.log_training_row()
        epoch_done = self.batch_in_epoch >= len(self.batches)
        if epoch_done:
            self.begin_next_epoch()
        self.validate_and_checkpoint_when_due(epoch_done)
        if epoch_done and self.epoch < self.config.epochs:
            self.progress.reset(
                self.progress_task,
                total=len(self.batches),
                completed=0,
                description=f"{self.config.mode} epoch {self.epoch}",
            )

    def optimizer_step(self) -> tuple[dict, dict[str, torch.Tensor], float]:
        """Trains on the next batch of the epoch; returns the batch, its losses and the seconds
        the step took."""
        self.train_samples.set_epoch(self.epoch)
        indices = self.batches[self.batch_in_epoch]
        step_start = time.monotonic()
        batch = collate_samples([self.train_samples[i] for i in indices])
        seed = _step_seed(self.config.seed, self.step)
        torch.manual_seed(seed)  # dropout draws depend on the step only: exact resume
        self.loss_generator.manual_seed(seed)
        losses = training_losses(self.model, batch, self.config, self.loss_generator, self.device)
        self.optimizer.zero_grad(set_to_none=True)
        losses["loss"].backward()
        self.optimizer.step()
        self.scheduler.step()
        self.step += 1
        self.batch_in_epoch += 1
        return batch, losses, time.monotonic() - step_start

    def record_losses(self, values: dict[str, float], samples: int, seconds: float) -> None:
        self.loss_ema = (
            values["loss"]
            if self.loss_ema is None
            else _LOSS_EMA * self.loss_ema + (1 - _LOSS_EMA) * values["loss"]
        )
        interval = self.interval
        interval["steps"] += 1
        interval["samples"] += samples
        interval["seconds"] += seconds
        for name in ("loss", "hc", "mse"):
            interval[name] += values.get(name, float("nan"))

    def report_speed_once(self, samples: int, seconds: float, pairs: bool) -> None:
        """Logs the training speed of this invocation's first steps after the warm-up, once."""
        if self.speed_reported or self.steps_this_run <= _SPEED_WARMUP_STEPS:
            return
        self.speed_samples += samples
        self.speed_seconds += seconds
        if self.steps_this_run < _SPEED_WARMUP_STEPS + _SPEED_TIMED_STEPS:
            return
        config = self.config
        rate = self.speed_samples / self.speed_seconds
        epoch_minutes = len(self.train_samples) / rate / 60
        self.log(
            f"measured speed: {rate:.3g} samples/s (forward+backward+Adam, batch {config.batch_size}, "
            f"{config.num_points} points{', view pairs' if pairs else ''}, {self.device}) "
            f"-> {epoch_minutes:.1f} min per epoch of {len(self.train_samples)} items"
        )
        self.speed_reported = True

    def log_training_row(self) -> None:
        interval, count = self.interval, self.interval["steps"]
        row = {
            "step": self.step,
            "epoch": self.epoch,
            "lr": self.scheduler.get_last_lr()[0],
            "wall_minutes": self._wall_minutes(),
            "train_loss": interval["loss"] / count,
            "train_hc": interval["hc"] / count if math.isfinite(interval["hc"]) else None,
            "train_mse": interval["mse"] / count if math.isfinite(interval["mse"]) else None,
            "samples_per_s": interval["samples"] / interval["seconds"],
        }
        self.metrics_log.append(row)
        if not self.config.progress or not self.console.is_terminal:
            self.log(
                f"step {self.step} epoch {self.epoch}: loss {row['train_loss']:.5f}, "
                f"{row['samples_per_s']:.2f} samples/s"
            )
        self.interval = _empty_interval()

    def begin_next_epoch(self) -> None:
        self.epoch += 1
        self.batch_in_epoch = 0
        self.batches = self._batches_of_epoch()

    def validate_and_checkpoint_when_due(self, epoch_done: bool) -> None:
        config = self.config
        if config.val_every_steps is not None:
            due_validation = epoch_done or self.step % config.val_every_steps == 0
        else:
            due_validation = epoch_done or time.monotonic() - self.last_validation >= 60 * config.val_minutes
        if due_validation and self.eval_samples:
            self.validate()
            self.last_validation = time.monotonic()
        elif epoch_done and not self.eval_samples:
            self.consider_best_training_loss()
        if epoch_done or time.monotonic() - self.last_checkpoint >= 60 * config.checkpoint_minutes:
            self.save_state("epoch" if epoch_done else "timer")
            self.last_checkpoint = time.monotonic()

    # -- validation, best.pt and checkpoints

    def validate(self) -> dict:
        config = self.config
        row = {"step": self.step, "epoch": self.epoch, "wall_minutes": self._wall_minutes()}
        results = {}
        for split, samples in self.eval_samples.items():
            metrics = evaluate(self.model, samples, config, self.device)
            results[split] = metrics
            if config.mode == "pretrain":
                row[f"{split}_hc"] = metrics["hc"]
            else:
                row.update(
                    {
                        f"{split}_fscore": metrics["fscore"],
                        f"{split}_accuracy": metrics["accuracy"],
                        f"{split}_precision": metrics["precision"],
                        f"{split}_recall": metrics["recall"],
                        f"{split}_top1": metrics["top1_positive_rate"],
                    }
                )
            self.log(
                f"step {self.step} {split}: "
                + ", ".join(f"{k}={v:.4g}" for k, v in metrics.items() if isinstance(v, float))
            )
        self.metrics_log.append(row)
        # Every validated model stays (a few MB each): a later choice is not bound to best.pt's.
        save_pointscore_checkpoint(
            self.model,
            self.run_dir / VALIDATED_DIR / f"step_{self.step:06d}.pt",
            self.published_metadata({"validation": _finite_or_none(results)}),
        )
        if "val" in results:
            if config.mode == "pretrain":
                self.consider_best(results["val"]["hc"], True, results)
            else:
                self.consider_best(_finetune_selection_value(results["val"]), False, results)
        self.validated_at = self.step
        return results

    def consider_best_training_loss(self) -> None:
        """With nothing held out, best.pt goes by the training-loss average."""
        self.consider_best(self.loss_ema, True, {"train_loss_ema": self.loss_ema})

    def consider_best(self, value: float, lower_is_better: bool, metrics: dict | None) -> None:
        if value is None or not math.isfinite(value):
            return
        previous = self.best["value"]
        if previous is None or (value < previous if lower_is_better else value > previous):
            self.best.update(value=value, metrics=metrics, step=self.step)
            save_pointscore_checkpoint(
                self.model,
                self.run_dir / BEST_NAME,
                self.published_metadata({"best": _finite_or_none(dict(self.best))}),
            )

    def published_metadata(self, extra: dict) -> dict:
        return {**self.static_metadata, "step": self.step, "epoch": self.epoch, **extra}

    def save_state(self, reason: str) -> None:
        state = {
            "format_version": STATE_FORMAT_VERSION,
            "config": self.config.to_dict(),
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "scheduler": self.scheduler.state_dict(),
            "rng": _rng_state(self.device),
            "step": self.step,
            "epoch": self.epoch,
            "batch_in_epoch": self.batch_in_epoch,
            "best": self.best,
            "loss_ema": self.loss_ema,
            "elapsed_s": self._elapsed_s(),
        }
        _atomic_torch_save(state, self.run_dir / STATE_NAME)
        save_pointscore_checkpoint(
            self.model, self.run_dir / LAST_NAME, self.published_metadata({"saved_because": reason})
        )
        rows = len(self.metrics_log.rows())
        if (
            rows and rows != self.plotted_rows
        ):  # re-plot only when there is something new (matplotlib is slow)
            plot_curves(self.run_dir / METRICS_NAME, self.run_dir / CURVES_NAME)
            self.plotted_rows = rows

    def _elapsed_s(self) -> float:
        return self.elapsed_before + time.monotonic() - self.run_start

    def _wall_minutes(self) -> float:
        return round(self._elapsed_s() / 60, 3)

    # -- the end

    def finish(self, stop_reason: str) -> None:
        if not self.eval_samples and self.best["value"] is None and self.loss_ema is not None:
            self.consider_best_training_loss()
        # A run that ends by its limits validates its final weights, so best.pt can be them; one
        # stopped by a signal saves and exits at once (the resumed run validates later), and so
        # does one with step-scheduled validation cut by max_minutes (an extra validation at a
        # machine-dependent step could change best.pt).
        cut_off_schedule = self.config.val_every_steps is not None and stop_reason.startswith("max_minutes")
        if (
            self.eval_samples
            and self.validated_at != self.step
            and self.steps_this_run
            and not stop_reason.startswith("stopped by")
            and not cut_off_schedule
        ):
            self.validate()
        self.save_state(stop_reason)

    def summary(self, stop_reason: str) -> dict:
        return {
            "step": self.step,
            "epoch": self.epoch,
            "batch_in_epoch": self.batch_in_epoch,
            "stop_reason": stop_reason,
            "best": self.best,
            "run_dir": str(self.run_dir),
        }


def train(
    config: TrainConfig,
    train_items: torch.utils.data.Dataset | None = None,
    eval_items: dict[str, torch.utils.data.Dataset] | None = None,
    log: Callable[[str], None] | None = None,
    step_callback: Callable[[int, dict], None] | None = None,
) -> dict:
    """Run (or continue) training; returns a summary dict.

    train_items / eval_items: datasets with AOGraspDataset's item format (for tests and
    notebooks); by default they are opened from config.data with `open_generated_dataset`
    (split "train" in config.mode; "val" and "test" in finetune mode for metrics, or in pretrain
    mode for held-out L_HC; absent splits are skipped). step_callback(step, losses) is called
    after every optimizer step.
    """
    from rich.console import Console

    console = Console(stderr=True)
    log = log or (lambda message: console.log(message))
    config, saved_state = _config_for_run(config, log)
    device = _resolve_device(config.device)
    torch.set_num_threads(config.threads or _default_threads())
    train_items, eval_items = _open_datasets(config, train_items, eval_items, log)

    run = _TrainingRun(config, train_items, eval_items, device, console, log, step_callback)
    run.build_or_resume_model(saved_state)
    run.open_run_dir(resumed=saved_state is not None)
    run.log_run_plan()
    run.start()
    with _StopRequest() as stop_request, run.progress_shown():
        while (stop_reason := run.stop_reason(stop_request)) is None:
            run.train_one_batch()
        run.finish(stop_reason)
    log(f"stopped at step {run.step} (epoch {run.epoch}): {stop_reason}; checkpoints in {run.run_dir}")
    return run.summary(stop_reason)


# ---------------------------------------------------------------------------------------------
# CLI


def build_arg_parser():
    import argparse

    defaults = TrainConfig(mode="finetune", data="", out="")
    parser = argparse.ArgumentParser(
        prog="python -m aograsp_drake.train",
        description="Train the AO-Grasp point predictor: Siamese pre-training (pretrain) or heatmap fine-tuning "
        "(finetune). Interruptible: checkpoints atomically; --resume continues exactly.",
    )
    parser.add_argument(
        "mode", choices=MODES, help="(or `recipe`: the shipped model's whole training, see --help there)"
    )
    parser.add_argument("--data", required=True, help="a generated AO-Grasp dataset directory")
    parser.add_argument("--out", required=True, help="run directory (checkpoints, metrics.csv, curves.png)")
    parser.add_argument(
        "--resume", action="store_true", help="continue the run in --out from its train_state.pt"
    )
    parser.add_argument("--init", help="initial weights: a checkpoint file or a run directory (its best.pt)")
    parser.add_argument(
        "--epochs", type=int, default=defaults.epochs, help="total epochs (counting resumed ones)"
    )
    parser.add_argument("--batch-size", type=int, default=defaults.batch_size)
    parser.add_argument("--lr", type=float, default=defaults.lr)
    parser.add_argument("--weight-decay", type=float, default=defaults.weight_decay)
    parser.add_argument("--warmup-steps", type=int, default=defaults.warmup_steps, help="linear LR warm-up")
    parser.add_argument(
        "--lr-schedule",
        choices=LR_SCHEDULES,
        default=defaults.lr_schedule,
        help="after the warm-up: constant, or cosine down to --lr-final-fraction at --max-steps",
    )
    parser.add_argument("--lr-final-fraction", type=float, default=defaults.lr_final_fraction)
    parser.add_argument(
        "--max-minutes",
        type=float,
        help="stop (with a checkpoint) after this many minutes of this invocation",
    )
    parser.add_argument("--max-steps", type=int, help="stop (with a checkpoint) at this total step count")
    parser.add_argument("--checkpoint-minutes", type=float, default=defaults.checkpoint_minutes)
    parser.add_argument(
        "--val-minutes",
        type=float,
        default=defaults.val_minutes,
        help="validate at least this often (and at every epoch end)",
    )
    parser.add_argument(
        "--val-every-steps",
        type=int,
        help="validate every this many steps (and at every epoch end) instead of by --val-minutes",
    )
    parser.add_argument("--val-max-clouds", type=int, default=defaults.val_max_clouds)
    parser.add_argument(
        "--eval-splits",
        type=lambda text: tuple(part for part in text.split(",") if part),
        default=defaults.eval_splits,
        help="held-out splits validated during training, comma-separated (default val,test; "
        "best.pt is chosen on val)",
    )
    parser.add_argument("--log-every", type=int, default=defaults.log_every, help="steps per metrics.csv row")
    parser.add_argument("--labels", choices=("dense", "binary"), default=defaults.labels)
    parser.add_argument(
        "--no-contrastive",
        dest="contrastive",
        action="store_false",
        help="finetune with L_MSE only (no view pairs)",
    )
    parser.add_argument(
        "--hc-weight",
        type=float,
        default=defaults.hc_weight,
        help="weight of L_HC in the fine-tuning loss (paper: 3)",
    )
    parser.add_argument(
        "--mse-weight",
        type=float,
        default=defaults.mse_weight,
        help="weight of L_MSE in the fine-tuning loss (paper: 1)",
    )
    parser.add_argument(
        "--closed-weight",
        type=float,
        default=defaults.closed_weight,
        help="sampling weight of closed-state clouds relative to open ones (fine-tuning; 1: uniform)",
    )
    parser.add_argument(
        "--min-state-positives",
        type=int,
        default=defaults.min_state_positives,
        help="fine-tuning never draws object states with fewer successful grasp trials (0: all)",
    )
    parser.add_argument(
        "--balance-categories",
        action="store_true",
        help="fine-tuning draws every training category equally often",
    )
    parser.add_argument("--num-points", type=int, default=defaults.num_points)
    parser.add_argument("--no-augment", dest="augment", action="store_false")
    parser.add_argument("--seed", type=int, default=defaults.seed)
    parser.add_argument("--device", choices=("auto", "cpu", "cuda"), default=defaults.device)
    parser.add_argument(
        "--threads", type=int, help="torch CPU threads (default: the cores this process may use)"
    )
    parser.add_argument("--no-progress", dest="progress", action="store_false")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["recipe"]:
        from aograsp_drake.learning.recipe import main as recipe_main

        return recipe_main(argv[1:])
    args = build_arg_parser().parse_args(argv)
    config = TrainConfig(
        **{
            field.name: getattr(args, field.name)
            for field in dataclasses.fields(TrainConfig)
            if hasattr(args, field.name)
        }
    )
    try:
        summary = train(config)
    except TrainingError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0 if summary["stop_reason"] and not summary["stop_reason"].startswith("stopped by") else 130
