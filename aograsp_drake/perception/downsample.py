"""Resampling a cloud to exactly `num_points` points (the network takes 4096).

More points: farthest-point sampling (FPS) with `fpsample.bucket_fps_kdline_sampling`
("QuickFPS", kd-tree buckets), the fastest fpsample variant measured here
(92k -> 4096 points: 48 ms; `bucket_fps_kdtree_sampling` 178 ms, NPDU-kdtree
976 ms and approximate, vanilla `fps_sampling` 3.4 s). It is exact: its output
equals vanilla FPS started from its first index (checked on random clouds of
50-20k points, and in tests/test_perception_core.py). Caveat of fpsample 1.0.2:
the bucket variants apply `start_idx` in their internal kd-tree order, so the
first sample is not input index 0 but a deterministic function of the cloud
and the tree height; we pass start_idx=0 (never None, which would draw a random
start) and get the same indices for the same cloud every time.

Fewer points: repetition. Every point appears floor(num_points / n) times, and
a seeded choice without replacement of the remainder appears once more, so the
result is deterministic given the generator and no point is over-represented by
more than one copy.
"""

from __future__ import annotations

import fpsample
import numpy as np


def _kdline_height(num_input_points: int) -> int:
    """kd-tree height for bucket_fps_kdline_sampling. Timed on 4096-point samples
    from 8k / 30k / 92k / 250k points, the fastest heights were 5 / 6 / 7 / 8;
    floor(log2 n) - 9 lands on or next to each, within 30 % of the best.
    fpsample requires 2**h <= n."""
    log2_n = int(np.log2(max(num_input_points, 2)))
    return int(min(np.clip(log2_n - 9, 5, 9), log2_n))


def farthest_point_indices(points: np.ndarray, num_samples: int) -> np.ndarray:
    """Exact farthest-point-sampling indices (int64, in sampling order), from a
    deterministic start point (see the module doc)."""
    points = np.ascontiguousarray(points, dtype=np.float32)
    n = points.shape[0]
    if not 0 < num_samples <= n:
        raise ValueError(f"cannot draw {num_samples} FPS samples from {n} points")
    if num_samples == n:
        return np.arange(n, dtype=np.int64)
    indices = fpsample.bucket_fps_kdline_sampling(points, num_samples, h=_kdline_height(n), start_idx=0)
    return indices.astype(np.int64)


def repetition_indices(num_input_points: int, num_points: int, rng: np.random.Generator) -> np.ndarray:
    """Indices that repeat 0..n-1 to reach num_points >= n (see module doc)."""
    n = num_input_points
    if not 0 < n <= num_points:
        raise ValueError(f"cannot up-sample {n} points to {num_points}")
    copies, remainder = divmod(num_points, n)
    extra = np.sort(rng.choice(n, size=remainder, replace=False))
    return np.concatenate([np.tile(np.arange(n), copies), extra]).astype(np.int64)


def downsample_to_count(
    points: np.ndarray,
    num_points: int = 4096,
    rng: np.random.Generator | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Exactly `num_points` points: FPS when there are more, repetition when fewer.

    Args:
        points: (n, 3) array.
        rng: only used to up-sample; None means np.random.default_rng(0).

    Returns:
        (points[indices], indices); an empty input gives empty outputs.
    """
    points = np.asarray(points)
    n = points.shape[0]
    if num_points <= 0:
        raise ValueError(f"num_points must be positive, got {num_points}")
    if n == 0:
        return points[:0], np.zeros(0, dtype=np.int64)
    if n >= num_points:
        indices = farthest_point_indices(points, num_points)
    else:
        indices = repetition_indices(n, num_points, rng if rng is not None else np.random.default_rng(0))
    return points[indices], indices
