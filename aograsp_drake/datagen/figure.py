"""A picture of clouds coloured by their pseudo-ground-truth heatmap (docs/datagen_heatmaps.png).

    python -m aograsp_drake.datagen.figure ROOT [--out docs/datagen_heatmaps.png] [--columns 4]

Picks, per train category, the closed and the open state cloud with the most heat (visible
positives), and draws each as seen by its camera (x right, y down), grey to red by heatmap.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from aograsp_drake.datagen.storage import load_manifest


def pick_clouds(
    root: Path, group=lambda entry: (entry["category"], entry["state"]), splits=None
) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Per group of shards (default: category and state), the cloud with the most heat:
    (title, points_C, heatmap), sorted by group. `splits`: only these splits (default: all)."""
    manifest = load_manifest(root)
    best: dict[tuple, tuple[float, str, np.ndarray, np.ndarray]] = {}
    for entry in manifest["shards"]:
        if entry["positives"] == 0 or (splits is not None and entry["split"] not in splits):
            continue
        with np.load(Path(root) / entry["file"]) as shard:
            heat = shard["heatmap"]
            if len(heat) == 0:
                continue
            v = int(np.argmax(heat.sum(axis=1)))
            score = float(heat[v].sum())
            key = group(entry)
            if key not in best or score > best[key][0]:
                best[key] = (score, f"{entry['instance']} {entry['state']}", shard["points_C"][v], heat[v])
    return [best[k][1:] for k in sorted(best)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root")
    parser.add_argument("--out", default="docs/datagen_heatmaps.png")
    parser.add_argument("--columns", type=int, default=4)
    args = parser.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    clouds = pick_clouds(Path(args.root))
    rows = int(np.ceil(len(clouds) / args.columns))
    figure, axes = plt.subplots(rows, args.columns, figsize=(3.2 * args.columns, 3.0 * rows), squeeze=False)
    for ax, (title, points_C, heat) in zip(axes.ravel(), clouds):
        order = np.argsort(heat)  # hot points drawn last, on top
        ax.scatter(
            points_C[order, 0], -points_C[order, 1], c=heat[order], s=1.5, cmap="coolwarm", vmin=0, vmax=1
        )
        ax.set_title(f"{title} (max {heat.max():.2f})", fontsize=8)
        ax.set_aspect("equal")
    for ax in axes.ravel():
        ax.axis("off")
    figure.suptitle(
        "pseudo-ground-truth heatmaps (k=15, λ+=2, λ−=0, r=4 cm, normalised by labels within r), camera view",
        fontsize=10,
    )
    figure.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out} ({len(clouds)} clouds)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
