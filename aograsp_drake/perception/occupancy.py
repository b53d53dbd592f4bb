"""Occupied voxels from one depth view, for planning around what the camera sees.

A single view sees only the front of a surface: the volume behind a door or a cabinet wall is
unknown, and treating it as free lets the planner route an arm link through the object. So
every visible point occupies its own voxel and the voxels along its camera ray behind it (away
from the camera) up to `occupied_depth`. Pure numpy (no pydrake), vectorised over points.
"""

from __future__ import annotations

import numpy as np


def occupied_voxels(
    points_W: np.ndarray,
    p_WCamera: np.ndarray,
    voxel_size: float = 0.015,
    occupied_depth: float = 0.05,
    min_z: float = 0.01,
) -> np.ndarray:
    """Centres (M, 3) of the voxels occupied by `points_W` (N, 3) seen from `p_WCamera`.

    Each point occupies its voxel and those its camera ray crosses in the `occupied_depth`
    metres behind it. Non-finite points and samples below `min_z` (the floor, which the
    planning world already holds) are dropped; each voxel appears once. Voxels are cells of
    the grid with a corner at the world origin, so two views voxelise onto the same cells.
    """
    if not voxel_size > 0 or not np.isfinite(voxel_size):
        raise ValueError(f"voxel_size must be positive, got {voxel_size}")
    if not occupied_depth >= 0 or not np.isfinite(occupied_depth):
        raise ValueError(f"occupied_depth must be >= 0, got {occupied_depth}")
    points_W = np.asarray(points_W, dtype=float).reshape(-1, 3)
    p_WCamera = np.asarray(p_WCamera, dtype=float).reshape(3)
    if not np.all(np.isfinite(p_WCamera)):
        raise ValueError(f"p_WCamera must be finite, got {p_WCamera}")
    points_W = points_W[np.all(np.isfinite(points_W), axis=1)]
    rays = points_W - p_WCamera
    lengths = np.linalg.norm(rays, axis=1)
    # A point at the camera centre has no ray: it still occupies its own voxel.
    directions = np.divide(rays, lengths[:, None], out=np.zeros_like(rays), where=lengths[:, None] > 0)
    # Half-voxel steps so that a ray crossing a cell along any direction leaves a sample in it
    # (except where it only clips a corner, which the neighbouring cells cover).
    num_steps = int(np.ceil(occupied_depth / (0.5 * voxel_size)))
    depths = np.linspace(0.0, occupied_depth, num_steps + 1)
    samples_W = (points_W[:, None, :] + depths[None, :, None] * directions[:, None, :]).reshape(-1, 3)
    samples_W = samples_W[samples_W[:, 2] >= min_z]
    cells = np.unique(np.floor(samples_W / voxel_size).astype(np.int64), axis=0)
    return (cells + 0.5) * voxel_size


def _merge_runs(lo: np.ndarray, hi: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Joins boxes (integer cell ranges [lo, hi]) that are equal on every other axis and
    adjacent along `axis`."""
    others = [a for a in range(3) if a != axis]
    # lexsort's last key is the primary one: group by the other axes' ranges, then by position.
    keys = (lo[:, axis], *(hi[:, a] for a in others), *(lo[:, a] for a in others))
    order = np.lexsort(keys)
    lo, hi = lo[order], hi[order]
    same_group = np.ones(len(lo), dtype=bool)
    same_group[0] = False
    for a in others:
        same_group[1:] &= (lo[1:, a] == lo[:-1, a]) & (hi[1:, a] == hi[:-1, a])
    adjacent = np.zeros(len(lo), dtype=bool)
    adjacent[1:] = lo[1:, axis] == hi[:-1, axis] + 1
    run = np.cumsum(~(same_group & adjacent)) - 1
    first = np.flatnonzero(np.r_[True, run[1:] != run[:-1]])
    last = np.r_[first[1:] - 1, len(lo) - 1]
    merged_lo, merged_hi = lo[first].copy(), hi[first].copy()
    merged_hi[:, axis] = hi[last, axis]
    return merged_lo, merged_hi


def merge_voxels(voxels: np.ndarray, voxel_size: float) -> tuple[np.ndarray, np.ndarray]:
    """The same occupied volume as the cubes of `voxel_size` centred at `voxels` (M, 3), as
    fewer axis-aligned boxes: returns (centres (K, 3), sizes (K, 3)).

    A collision checker's cost grows with its number of shapes (Drake's SceneGraph adds
    thousands of shapes super-linearly); a wall of voxels is one box. Greedy: runs along one
    axis, joined across the second, then the third; the axis order that gives the fewest
    boxes is kept. The union of the boxes is exactly the union of the cubes.
    """
    voxels = np.asarray(voxels, dtype=float).reshape(-1, 3)
    if len(voxels) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    cells = np.unique(np.round(voxels / voxel_size - 0.5).astype(np.int64), axis=0)
    best = None
    for axes in ((0, 1, 2), (1, 2, 0), (2, 0, 1), (0, 2, 1), (1, 0, 2), (2, 1, 0)):
        lo, hi = cells, cells
        for axis in axes:
            lo, hi = _merge_runs(lo, hi, axis)
        if best is None or len(lo) < len(best[0]):
            best = (lo, hi)
    lo, hi = best
    return (lo + hi + 1) * (0.5 * voxel_size), (hi - lo + 1) * float(voxel_size)
