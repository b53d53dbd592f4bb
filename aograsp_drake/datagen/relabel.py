"""Recompute the heatmaps of an existing data set with the current heatmap settings, in place.

    python -m aograsp_drake.datagen.relabel DATA_DIR [--no-progress]

Labels are a function of what a shard already holds (the clouds, their camera poses and the
labelled grasp points with their outcomes), so a change of the heatmap formula needs no new
simulation. Each shard is rewritten atomically with only `heatmap` and its `info` (heatmap
parameters, datagen_version) changed; a shard already at the current settings is skipped, so
a killed run resumes. The manifest then records the new version, which changes its hash (the
one checkpoints store), so weights trained on the old labels stay distinguishable.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from aograsp_drake.datagen import DATAGEN_VERSION
from aograsp_drake.datagen.heatmap import heatmap_parameters, pseudo_gt_heatmap
from aograsp_drake.datagen.storage import (
    MANIFEST_NAME,
    clean_temporaries,
    load_manifest,
    read_shard,
    shard_info,
    write_json_atomic,
    write_npz_atomic,
)


def shard_heatmaps(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """(V, N) float32 heatmaps of a shard's clouds from its labelled grasp points (object frame =
    world frame in the generator)."""
    X_WC = np.asarray(arrays["X_WC"], dtype=np.float64)
    points_C = np.asarray(arrays["points_C"], dtype=np.float64)
    points_W = points_C @ X_WC[:, :3, :3].transpose(0, 2, 1) + X_WC[:, None, :3, 3]
    grasp_points, success = arrays["trial_point_O"], arrays["trial_success"]
    heatmaps = [pseudo_gt_heatmap(cloud_W, grasp_points, success) for cloud_W in points_W]
    return np.array(heatmaps, dtype=np.float32).reshape(points_C.shape[:2])


def relabel_shard(path: Path) -> bool:
    """Rewrites one shard's heatmaps if its settings are not the current ones; True if it did."""
    arrays = read_shard(path)
    info = shard_info(arrays)
    if info.get("heatmap") == heatmap_parameters() and info.get("datagen_version") == DATAGEN_VERSION:
        return False
    arrays["heatmap"] = shard_heatmaps(arrays)
    info.update(heatmap=heatmap_parameters(), datagen_version=DATAGEN_VERSION)
    arrays["info"] = np.array(json.dumps(info, sort_keys=True))
    write_npz_atomic(path, arrays)
    return True


def relabel(root, show_progress: bool = True) -> int:
    """Relabels every shard the manifest lists, then the manifest; returns how many changed."""
    root = Path(root)
    manifest = load_manifest(root)
    if manifest is None:
        raise FileNotFoundError(f"{root / MANIFEST_NAME} not found: not a generated data set")
    clean_temporaries(root)
    files = [root / entry["file"] for entry in manifest["shards"]]
    missing = [str(f) for f in files if not f.exists()]
    if missing:
        raise FileNotFoundError(f"{len(missing)} shards in the manifest are missing, e.g. {missing[0]}")
    from rich.progress import track

    changed = sum(
        relabel_shard(f) for f in track(files, description="relabelling shards", disable=not show_progress)
    )
    manifest.update(datagen_version=DATAGEN_VERSION, heatmap=heatmap_parameters())
    write_json_atomic(root / MANIFEST_NAME, manifest)
    return changed


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m aograsp_drake.datagen.relabel", description=__doc__.splitlines()[0]
    )
    parser.add_argument("data", help="a generated data set directory (with manifest.json)")
    parser.add_argument("--no-progress", action="store_true")
    args = parser.parse_args(argv)
    try:
        changed = relabel(args.data, show_progress=not args.no_progress)
    except FileNotFoundError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"relabelled {changed} shards of {args.data} (heatmap settings: {heatmap_parameters()})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
