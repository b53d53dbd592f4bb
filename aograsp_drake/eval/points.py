"""Point-score quality of checkpoints on a generated dataset's held-out splits (the paper's
Table V: F-score and accuracy of scores thresholded at 0.5 against heatmap > 0, pooled over
all points; plus the top-1 point "on a positive region" rate). Our heatmaps' scale is not the
paper's (a network regressing them scores almost every point below 0.5), so each checkpoint is
also scored at one operating point chosen on held-out data: the threshold with the best F on
the val split (held-out instances of the training categories), applied unchanged to the test
categories. One process, no pydrake."""

from __future__ import annotations

from aograsp_drake.datagen.splits import HELD_OUT_SPLITS
from aograsp_drake.eval.sim import SimEvalError
from aograsp_drake.vocabulary import Policy

# The split whose best F-score threshold is the operating point reported for every split.
CALIBRATION_SPLIT = "val"

# The paper's Table V (F-score / accuracy, %, all states; `../shared/aograsp_paper.md`).
PAPER_POINT_METRICS = {
    "full": (36.4, 73.1),
    "no pre-training": (33.5, 67.4),
    "no pre-training, binary labels": (2.8, 50.5),
}


def point_metrics(specs, data_dir, max_clouds: int = 256, batch_size: int = 8) -> list[dict]:
    """One record per (checkpoint, split, state): the metrics on at most `max_clouds` clouds
    spread evenly over the split (the same clouds for every checkpoint), over all of them
    (state "all") and over their closed and open states apart."""
    import torch

    from aograsp_drake.learning.checkpoint import load_pointscore_checkpoint
    from aograsp_drake.learning.train import TrainConfig, TrainingSamples, evaluate, open_generated_dataset

    config = TrainConfig(
        mode="finetune",
        data=str(data_dir),
        out="",
        val_max_clouds=max_clouds,
        batch_size=batch_size,
        contrastive=False,
    )
    splits, states = {}, {}
    for split in HELD_OUT_SPLITS:
        items = open_generated_dataset(data_dir, split, "finetune")
        if len(items):
            splits[split] = TrainingSamples(items, config, train=False)
            states[split] = items.item_labels("state")
    if not splits:
        raise SimEvalError(f"--data {data_dir}: no val/test clouds to score")
    records = []
    for spec in specs:
        if spec.name != Policy.AOGRASP:
            continue  # the baselines' scores are not calibrated probabilities
        model, metadata = load_pointscore_checkpoint(spec.checkpoint, map_location="cpu")
        threshold = float("nan")  # val's best threshold over all its states, then used on every split
        for split, samples in splits.items():  # val first
            metrics = evaluate(
                model,
                samples,
                config,
                torch.device("cpu"),
                groups=states[split],
                calibrated_threshold="own" if split == CALIBRATION_SPLIT else threshold,
            )
            if split == CALIBRATION_SPLIT:
                threshold = metrics["calibrated_threshold"]
            for state, values in [("all", metrics), *metrics.pop("groups").items()]:
                records.append(
                    dict(policy=spec.label, split=split, state=state, step=metadata.get("step"), **values)
                )
    return records


def build_points_report(records: list[dict], title: str, command: str = "") -> tuple[str, str]:
    from aograsp_drake.eval.report import markdown_table

    lines = [f"# {title}", ""]
    if command:
        lines += ["Made with:", "", f"    {command}", ""]
    header = [
        "checkpoint",
        "split",
        "states",
        "clouds",
        "F-score %",
        "accuracy %",
        "precision %",
        "recall %",
        "top-1 on positive %",
        "AP %",
        "best F % (at score)",
        "F % at val's threshold",
        "accuracy % at val's threshold",
    ]
    rows = [
        [
            r["policy"],
            "held-out train cat." if r["split"] == "val" else "test cat.",
            r["state"],
            str(r["clouds"]),
            *(
                f"{100 * r[k]:.1f}"
                for k in (
                    "fscore",
                    "accuracy",
                    "precision",
                    "recall",
                    "top1_positive_rate",
                    "average_precision",
                )
            ),
            f"{100 * r['best_fscore']:.1f} ({r['best_threshold']:.3f})",
            *(f"{100 * r[k]:.1f}" for k in ("calibrated_fscore", "calibrated_accuracy")),
        ]
        for r in records
    ]
    lines += [
        markdown_table(header, rows),
        "",
        "F-score, accuracy, precision and recall threshold the scores at 0.5 (as the paper); AP (average "
        "precision of the pooled points ranked by score) and the best F over all thresholds are ours: they "
        "rank checkpoints whose scores are all below 0.5. Points with heatmap > 0 are the positives. "
        "The last two columns threshold at the score that maximises F on the val split (all its states) "
        "of the same checkpoint: out of sample on the test categories, in sample on val.",
        "",
        "The paper's Table V (PartNet-Mobility, not this benchmark):",
        "",
        markdown_table(
            ["model", "F-score %", "accuracy %"],
            [[k, f"{f:.1f}", f"{a:.1f}"] for k, (f, a) in PAPER_POINT_METRICS.items()],
        ),
        "",
    ]
    columns = (
        "policy",
        "split",
        "state",
        "clouds",
        "fscore",
        "accuracy",
        "precision",
        "recall",
        "top1_positive_rate",
        "positive_fraction",
        "average_precision",
        "best_fscore",
        "best_threshold",
        "calibrated_threshold",
        "calibrated_fscore",
        "calibrated_accuracy",
    )
    csv_lines = [",".join(columns)] + [",".join(str(r[k]) for k in columns) for r in records]
    return "\n".join(lines), "\n".join(csv_lines) + "\n"
