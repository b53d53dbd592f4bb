"""Quality diagnostic: what a checkpoint scores on the positive (handle) points of closed-state
clouds, against the cloud's top score, and how far its top-1 point lies from the nearest positive.

    python benchmarks/closed_state_scores.py --checkpoint models/aograsp/pointscore.pt \
        --data data/aograsp_v1 --shards Microwave_6_s00 Microwave_100000_s00 --views 6

One row per view. No pydrake."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def closed_state_rows(checkpoint: str, data_dir: Path, shards: list[str], views: int) -> list[dict]:
    from aograsp_drake.learning.checkpoint import load_pointscore_checkpoint
    from aograsp_drake.learning.preprocess import score_cloud

    model, _ = load_pointscore_checkpoint(checkpoint, map_location="cpu")
    rows = []
    for shard in shards:
        with np.load(data_dir / "shards" / f"{shard}.npz") as data:
            clouds_C, heatmaps = data["points_C"][:views], data["heatmap"][:views]
        for view, (cloud_C, heatmap) in enumerate(zip(clouds_C, heatmaps)):
            scores = score_cloud(model, cloud_C)
            positive = heatmap > 0
            row = dict(
                shard=shard,
                view=view,
                positives=int(positive.sum()),
                max_score=float(scores.max()),
                positive_mean=float("nan"),
                positive_max=float("nan"),
                top1_to_positive_m=float("nan"),
            )
            if positive.any():
                top = int(np.argmax(scores))
                row.update(
                    positive_mean=float(scores[positive].mean()),
                    positive_max=float(scores[positive].max()),
                    top1_to_positive_m=float(np.linalg.norm(cloud_C[positive] - cloud_C[top], axis=1).min()),
                )
            rows.append(row)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", required=True)
    parser.add_argument("--data", type=Path, required=True, help="a generated dataset directory")
    parser.add_argument("--shards", nargs="+", required=True, help="shard names, e.g. Microwave_6_s00")
    parser.add_argument("--views", type=int, default=6)
    args = parser.parse_args(argv)
    missing = [s for s in args.shards if not (args.data / "shards" / f"{s}.npz").is_file()]
    if missing:
        parser.error(f"no such shard in {args.data}/shards: {', '.join(missing)}")
    print("shard view positives max_score positive_mean positive_max top1_to_positive_m")
    for r in closed_state_rows(args.checkpoint, args.data, args.shards, args.views):
        print(
            f"{r['shard']} {r['view']} {r['positives']} {r['max_score']:.3f} {r['positive_mean']:.3f} "
            f"{r['positive_max']:.3f} {r['top1_to_positive_m']:.3f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
