"""Compiled (Numba) loops for the PointNet++ sampling and grouping rules.

The rules are those documented in `pointnet2_ops` (the reference CUDA kernels'): these loops
are that documentation written as the kernels write it, one centre / point at a time, which a
compiler turns into tight machine code and NumPy cannot. They return bitwise the same
indices as the vectorised NumPy versions in `pointnet2_ops`, which stay as the fallback where
Numba is missing (or `AOGRASP_DRAKE_NUMBA=0`); the tests hold both to brute-force references.

Squared distances are ((dx·dx + dy·dy) + dz·dz) in float32: Numba's default (no fastmath)
neither contracts it into fused multiply-adds nor reorders it.

Compiled on first use (~2 s per function) and cached on disk next to this file (or in Numba's
user cache when that is read-only), so later processes load them in milliseconds.
"""

from __future__ import annotations

import os

import numpy as np

AVAILABLE = False
if os.environ.get("AOGRASP_DRAKE_NUMBA", "1") != "0":
    try:
        from numba import njit

        AVAILABLE = True
    except ImportError:  # the NumPy implementations in pointnet2_ops take over
        pass

# Coordinates come transposed, (B, 3, N) C-contiguous: each coordinate row is contiguous, so the
# distance loops vectorise; the scans that pick from a row of distances are separate loops.
_BLOCK = 256  # points per distance block in the ball query (the scan may stop after any block)

if AVAILABLE:

    @njit(cache=True, nogil=True)
    def farthest_point_sample(points_T: np.ndarray, npoint: int) -> np.ndarray:
        """points_T (B, 3, N) float32 -> (B, npoint) int64: start at index 0, running minimum
        squared distance from 1e10, first index of the maximum."""
        batch, n = points_T.shape[0], points_T.shape[2]
        chosen = np.zeros((batch, npoint), dtype=np.int64)
        temp = np.empty(n, dtype=np.float32)
        for b in range(batch):
            x, y, z = points_T[b, 0], points_T[b, 1], points_T[b, 2]
            temp[:] = np.float32(1e10)
            last = 0
            for step in range(1, npoint):
                cx, cy, cz = x[last], y[last], z[last]
                for k in range(n):
                    dx, dy, dz = x[k] - cx, y[k] - cy, z[k] - cz
                    temp[k] = min(temp[k], (dx * dx + dy * dy) + dz * dz)
                best, best_value = 0, temp[0]
                for k in range(1, n):
                    if temp[k] > best_value:
                        best, best_value = k, temp[k]
                chosen[b, step] = best
                last = best
        return chosen

    @njit(cache=True, nogil=True)
    def ball_query(
        points_T: np.ndarray, centres_T: np.ndarray, radius_sq: np.float32, nsample: int
    ) -> np.ndarray:
        """points_T (B, 3, N), centres_T (B, 3, M) float32 -> (B, M, nsample) int64: per centre
        the first nsample points in index order with squared distance < radius_sq, empty slots
        repeating the first hit, 0s for a centre without any."""
        batch, n, m = points_T.shape[0], points_T.shape[2], centres_T.shape[2]
        result = np.zeros((batch, m, nsample), dtype=np.int64)
        block = np.empty(_BLOCK, dtype=np.float32)
        for b in range(batch):
            x, y, z = points_T[b, 0], points_T[b, 1], points_T[b, 2]
            for j in range(m):
                cx, cy, cz = centres_T[b, 0, j], centres_T[b, 1, j], centres_T[b, 2, j]
                row = result[b, j]
                count = 0
                for start in range(0, n, _BLOCK):
                    stop = min(start + _BLOCK, n)
                    for k in range(start, stop):
                        dx, dy, dz = x[k] - cx, y[k] - cy, z[k] - cz
                        block[k - start] = (dx * dx + dy * dy) + dz * dz
                    for k in range(start, stop):
                        if block[k - start] < radius_sq:
                            if count == 0:
                                row[:] = k
                            row[count] = k
                            count += 1
                            if count == nsample:
                                break
                    if count == nsample:
                        break
        return result

    @njit(cache=True, nogil=True)
    def three_nn(unknown_T: np.ndarray, known_T: np.ndarray):
        """unknown_T (B, 3, n), known_T (B, 3, m >= 3) float32 -> (squared distances (B, n, 3)
        float32, indices (B, n, 3) int64): the 3 nearest known points, nearest first, exact
        ties to the lowest index (strict comparisons while scanning in index order)."""
        batch, n, m = unknown_T.shape[0], unknown_T.shape[2], known_T.shape[2]
        sq_dist = np.empty((batch, n, 3), dtype=np.float32)
        idx = np.zeros((batch, n, 3), dtype=np.int64)
        row = np.empty(m, dtype=np.float32)
        for b in range(batch):
            kx, ky, kz = known_T[b, 0], known_T[b, 1], known_T[b, 2]
            for i in range(n):
                ux, uy, uz = unknown_T[b, 0, i], unknown_T[b, 1, i], unknown_T[b, 2, i]
                for k in range(m):
                    dx, dy, dz = kx[k] - ux, ky[k] - uy, kz[k] - uz
                    row[k] = (dx * dx + dy * dy) + dz * dz
                d1 = d2 = d3 = np.float32(np.inf)
                i1 = i2 = i3 = 0
                for k in range(m):
                    d = row[k]
                    if d < d3:
                        if d < d1:
                            d3, i3, d2, i2, d1, i1 = d2, i2, d1, i1, d, k
                        elif d < d2:
                            d3, i3, d2, i2 = d2, i2, d, k
                        else:
                            d3, i3 = d, k
                sq_dist[b, i, 0], sq_dist[b, i, 1], sq_dist[b, i, 2] = d1, d2, d3
                idx[b, i, 0], idx[b, i, 1], idx[b, i, 2] = i1, i2, i3
        return sq_dist, idx
