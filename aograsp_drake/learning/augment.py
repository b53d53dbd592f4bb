"""Training-time augmentation of camera-frame clouds: the paper's recentring plus sim-to-real noise.

Every augmentation returns, besides the new points, the index of the source point each output
point came from, so per-point labels (heatmaps) and correspondences (view-pair matches) follow
the points through dropout and resampling.

Order of operations, and why:
1. depth noise along each point's viewing ray (camera at the origin of the camera frame):
   a depth sensor errs mostly in range, not sideways, so the noise is radial;
2. random point dropout, then resampling back to a fixed size: real segmentation loses points
   and the network needs exactly `num_points`;
3. a small rotation about the camera's optical (z) axis: camera roll differs between the
   simulated viewpoints and a real mounting;
4. recentring (the paper's augmentation): subtract the mean, then add a small random offset,
   so the network does not rely on the exact centroid of an imperfectly segmented cloud.
   At inference the cloud is centred exactly (preprocess.prepare_cloud), so offsets are small.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class AugmentationConfig:
    """Magnitudes of the training augmentations (metres, degrees, fractions)."""

    num_points: int = 4096
    depth_noise_std: float = 0.002  # per-point range noise; ZED2-class sensors err ~mm at 1 m
    max_dropout: float = 0.2  # a fraction of points in [0, max_dropout] is removed
    max_roll_deg: float = 10.0  # rotation about the camera z axis, uniform in +-max
    centre_offset_std: float = 0.005  # added after mean-centring, per axis
    enabled: bool = True


def resample_indices(
    num_source: int, num_points: int, rng: np.random.Generator, keep: np.ndarray | None = None
) -> np.ndarray:
    """Indices into a cloud of num_source points giving exactly num_points points.

    keep: the source indices allowed (default all). With more kept points than needed a random
    subset is taken without replacement; with fewer, all are used once and the rest are drawn
    with replacement (duplicates are harmless to PointNet++'s max-pooling).
    """
    keep = np.arange(num_source) if keep is None else np.asarray(keep)
    if len(keep) == 0:
        raise ValueError("cannot resample an empty cloud")
    if len(keep) >= num_points:
        return np.sort(rng.choice(keep, size=num_points, replace=False))
    extra = rng.choice(keep, size=num_points - len(keep), replace=True)
    return np.concatenate([keep, extra])


def centre(points: np.ndarray) -> np.ndarray:
    """Mean-centred float32 copy (mean computed in float64, like preprocess.prepare_cloud)."""
    points = np.asarray(points, dtype=np.float64)
    return (points - points.mean(axis=0)).astype(np.float32)


def augment_cloud(
    points_C: np.ndarray, rng: np.random.Generator, config: AugmentationConfig = AugmentationConfig()
) -> tuple[np.ndarray, np.ndarray]:
    """One augmented copy of a camera-frame cloud (N, 3).

    Returns (points (num_points, 3) float32, centred; source_index (num_points,) int64 with
    points[k] derived from points_C[source_index[k]]). With config.enabled False the cloud is
    only resampled to num_points (identity when it already has that many) and centred exactly.
    """
    points = np.asarray(points_C, dtype=np.float64)
    num_source = len(points)
    if not config.enabled:
        index = (
            np.arange(num_source)
            if num_source == config.num_points
            else resample_indices(num_source, config.num_points, rng)
        )
        return centre(points[index]), index
    ranges = np.linalg.norm(points, axis=1, keepdims=True)
    rays = points / np.maximum(ranges, 1e-9)
    points = points + rays * rng.normal(0.0, config.depth_noise_std, size=(num_source, 1))
    dropout = rng.uniform(0.0, config.max_dropout)
    keep = np.flatnonzero(rng.random(num_source) >= dropout)
    if len(keep) == 0:  # only possible for tiny clouds; keep one point rather than fail
        keep = np.array([rng.integers(num_source)])
    index = resample_indices(num_source, config.num_points, rng, keep)
    points = points[index]
    angle = np.deg2rad(rng.uniform(-config.max_roll_deg, config.max_roll_deg))
    cos, sin = np.cos(angle), np.sin(angle)
    roll = np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
    points = points @ roll.T
    points = points - points.mean(axis=0) + rng.normal(0.0, config.centre_offset_std, size=3)
    return points.astype(np.float32), index


def first_position(source_index: np.ndarray, num_source: int) -> np.ndarray:
    """(num_source,) int64: for each source point, one output position holding it, or -1."""
    position = np.full(num_source, -1, dtype=np.int64)
    position[source_index[::-1]] = np.arange(len(source_index))[::-1]  # earliest occurrence wins
    return position


def remap_matches(
    matches: np.ndarray, index_a: np.ndarray, num_a: int, index_b: np.ndarray, num_b: int
) -> np.ndarray:
    """Source correspondences (K, 2) -> correspondences between the augmented views (K', 2),
    dropping matches whose point was dropped from either view."""
    matches = np.asarray(matches, dtype=np.int64).reshape(-1, 2)
    position_a = first_position(index_a, num_a)[matches[:, 0]]
    position_b = first_position(index_b, num_b)[matches[:, 1]]
    kept = (position_a >= 0) & (position_b >= 0)
    return np.stack([position_a[kept], position_b[kept]], axis=1)


def self_matches(index_a: np.ndarray, index_b: np.ndarray, num_source: int) -> np.ndarray:
    """Correspondences (K, 2) between two augmented copies of one cloud: output points that come
    from the same source point (a pair of views for the contrastive term during fine-tuning)."""
    position_b = first_position(index_b, num_source)[index_a]
    kept = np.flatnonzero(position_b >= 0)
    return np.stack([kept, position_b[kept]], axis=1)
