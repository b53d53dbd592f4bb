"""Per-point labels of a cloud from labelled grasp points (pure numpy + scipy, no pydrake).

The AO-Grasp pseudo-ground-truth heatmap: for each cloud point i, take its k nearest
labelled grasp points G_i (positives and negatives alike) and

    h_i = min(1, (1/n_i) * sum_{j in G_i} max(0, w_ij)),   w_ij = lambda_j * (1 - d_ij / r),

with lambda_j = lambda_pos (2) for a successful grasp and lambda_neg (0) for a failed one,
r = 4 cm; h_i = 0 when i's nearest *positive* grasp point is farther than r.

Reading of the paper's weights: lambda scales the linear fall-off 1 - d/r, so a negative
(lambda_neg = 0) contributes nothing but still takes one of the slots, diluting the score
where failures crowd around a success; lambda_pos = 2 lets a point whose neighbours are half
positives at d = 0 reach 1. (Writing w_ij = 1 - lambda d/r literally would give every
negative weight 1, i.e. make failures count as successes.)

The normaliser n_i (`normalization`):
- "within_radius" (default): the number of i's k nearest labels that lie within r, so h_i is
  a distance-weighted local success rate. Measured on our data set (300 labelled grasps per
  object state, a few per 4 cm ball), dividing by k instead pushed the heat of positive points
  to a median of 0.05 (90th percentile 0.27; 0.3 % of all points >= 0.5): denser-than-binary
  labels became weaker than binary ones, and a network regressing them never reaches the 0.5
  threshold of the paper's F-score. With n_i = labels within r the median is 0.25 (90th
  percentile 0.82), the paper's dense-label intent at our label density.
- "k": the paper's formula as printed, n_i = k (it assumes a denser labelling than ours).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

HEATMAP_K = 15
LAMBDA_POS = 2.0
LAMBDA_NEG = 0.0
HEATMAP_RADIUS = 0.04
HEATMAP_NORMALIZATIONS = ("within_radius", "k")
HEATMAP_NORMALIZATION = "within_radius"
# A labelled grasp point is "in" a cloud (visible) within this distance of a cloud point, and
# a cloud point is a binary positive within this distance of a positive grasp point.
VISIBLE_DISTANCE = 0.01


def pseudo_gt_heatmap(
    points,
    grasp_points,
    grasp_success,
    k: int = HEATMAP_K,
    lambda_pos: float = LAMBDA_POS,
    lambda_neg: float = LAMBDA_NEG,
    radius: float = HEATMAP_RADIUS,
    normalization: str = HEATMAP_NORMALIZATION,
) -> np.ndarray:
    """The dense heatmap (N,) float32 in [0, 1] of `points` (N, 3) from labelled grasp points
    `grasp_points` (M, 3) (same frame) with outcomes `grasp_success` (M,) bool.

    With fewer than k labelled points, all of them are the neighbours; with normalization "k"
    the sum is still divided by k (the printed formula's normaliser does not depend on how many
    labels exist).
    """
    if normalization not in HEATMAP_NORMALIZATIONS:
        raise ValueError(f"normalization must be one of {HEATMAP_NORMALIZATIONS}, got {normalization!r}")
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    grasp_points = np.asarray(grasp_points, dtype=np.float64).reshape(-1, 3)
    grasp_success = np.asarray(grasp_success, dtype=bool).reshape(-1)
    if grasp_points.shape[0] != grasp_success.shape[0]:
        raise ValueError(f"{grasp_points.shape[0]} grasp points but {grasp_success.shape[0]} outcomes")
    heatmap = np.zeros(points.shape[0], dtype=np.float32)
    if points.shape[0] == 0 or not grasp_success.any():
        return heatmap

    # Only points with a positive within r can be non-zero: query the positives first.
    nearest_positive, _ = cKDTree(grasp_points[grasp_success]).query(points, k=1)
    candidates = np.flatnonzero(nearest_positive <= radius)
    if candidates.size == 0:
        return heatmap
    num_neighbours = min(k, grasp_points.shape[0])
    distances, indices = cKDTree(grasp_points).query(points[candidates], k=num_neighbours)
    distances = distances.reshape(candidates.size, num_neighbours)
    indices = indices.reshape(candidates.size, num_neighbours)
    lambdas = np.where(grasp_success[indices], lambda_pos, lambda_neg)
    weights = np.maximum(0.0, lambdas * (1.0 - distances / radius))
    if normalization == "k":
        normaliser = float(k)
    else:  # >= 1: the nearest positive is within r
        normaliser = np.maximum(1, (distances < radius).sum(axis=1))
    heatmap[candidates] = np.minimum(1.0, weights.sum(axis=1) / normaliser)
    return heatmap


def heatmap_parameters() -> dict:
    """The heatmap settings a shard records (and the relabeller compares against)."""
    return dict(
        k=HEATMAP_K,
        lambda_pos=LAMBDA_POS,
        lambda_neg=LAMBDA_NEG,
        radius=HEATMAP_RADIUS,
        normalization=HEATMAP_NORMALIZATION,
        visible_distance=VISIBLE_DISTANCE,
    )


def near_mask(points, targets, distance: float = VISIBLE_DISTANCE) -> np.ndarray:
    """(N,) bool: which of `points` lie within `distance` of any of `targets`."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    targets = np.asarray(targets, dtype=np.float64).reshape(-1, 3)
    if points.shape[0] == 0 or targets.shape[0] == 0:
        return np.zeros(points.shape[0], dtype=bool)
    nearest, _ = cKDTree(targets).query(points, k=1, distance_upper_bound=distance)
    return nearest <= distance


def binary_labels(points, grasp_points, grasp_success, distance: float = VISIBLE_DISTANCE) -> np.ndarray:
    """(N,) uint8: 1 for cloud points within `distance` of a positive grasp point."""
    grasp_points = np.asarray(grasp_points, dtype=np.float64).reshape(-1, 3)
    positives = grasp_points[np.asarray(grasp_success, dtype=bool).reshape(-1)]
    return near_mask(points, positives, distance).astype(np.uint8)


def visible_grasps(points, grasp_points, distance: float = VISIBLE_DISTANCE) -> np.ndarray:
    """Indices (sorted, int64) of the grasp points within `distance` of some cloud point."""
    return np.flatnonzero(near_mask(grasp_points, points, distance)).astype(np.int64)


def mutual_correspondences(
    points_a_W,
    points_b_W,
    tolerance: float = 0.005,
    max_matches: int = 512,
    rng: np.random.Generator | None = None,
    tree_a: cKDTree | None = None,
    tree_b: cKDTree | None = None,
) -> np.ndarray:
    """(K, 2) int64 index pairs (into a, into b) of the same physical points seen in two views:
    mutual nearest neighbours in world coordinates closer than `tolerance`. More than
    `max_matches` are thinned to a random subset (rng; default seed 0), sorted by index in a.
    Pass prebuilt `tree_a` / `tree_b` (cKDTree of the points) when a view is in many pairs."""
    points_a_W = np.asarray(points_a_W, dtype=np.float64).reshape(-1, 3)
    points_b_W = np.asarray(points_b_W, dtype=np.float64).reshape(-1, 3)
    if points_a_W.shape[0] == 0 or points_b_W.shape[0] == 0:
        return np.zeros((0, 2), dtype=np.int64)
    tree_a = tree_a if tree_a is not None else cKDTree(points_a_W)
    tree_b = tree_b if tree_b is not None else cKDTree(points_b_W)
    # The bound prunes the search: most points have no partner within tolerance.
    distance_ab, nearest_b = tree_b.query(points_a_W, k=1, distance_upper_bound=tolerance)
    index_a = np.flatnonzero(distance_ab <= tolerance)
    nearest_b = nearest_b[index_a]
    # Mutual: a's nearest in b has a as its own nearest in a (only those b need a query).
    _, back_a = tree_a.query(points_b_W[nearest_b], k=1)
    mutual = back_a == index_a
    matches = np.column_stack([index_a[mutual], nearest_b[mutual]]).astype(np.int64)
    if matches.shape[0] > max_matches:
        rng = rng if rng is not None else np.random.default_rng(0)
        keep = np.sort(rng.choice(matches.shape[0], size=max_matches, replace=False))
        matches = matches[keep]
    return matches
