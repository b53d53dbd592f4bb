"""Compiled (Numba) loops for the PointNet++ sampling and grouping rules.

The rules are those documented in `pointnet2_ops` (the reference CUDA kernels'): these loops
are that documentation written as the kernels write it, one centre / point at a time, which a
compiler turns into tight machine code and NumPy cannot. They return bitwise the same
indices as the vectorised NumPy versions in `pointnet2_ops`, which stay as the fallback where
Numba is missing (or `AOGRASP_DRAKE_NUMBA=0`); the tests hold both to brute-force references.

Squared distances are ((dx·dx + dy·dy) + dz·dz) in float32: Numba's default (no fastmath)
neither contracts it into fused multiply-adds nor reorders it.

Compiled on first use (all of them ~9 s on the loaded 2-core development machine, once per
checkout) and cached on disk next to this file (or in Numba's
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
    def _bucket_order(x: np.ndarray, y: np.ndarray, z: np.ndarray, cells_per_axis: int):
        """Points grouped by the cell of a cells_per_axis³ grid over their bounding box:
        (order (N,) int64, bucket starts (K + 1,) int64) for the K non-empty cells. A counting
        sort, so within a bucket the points keep ascending index order (and it compiles in a
        fraction of the time argsort takes)."""
        n = len(x)
        cell = np.zeros(n, dtype=np.int64)
        for values in (x, y, z):  # cell = (cx * g + cy) * g + cz
            lo, hi = values.min(), values.max()
            scale = cells_per_axis / (np.float64(hi) - np.float64(lo)) if hi > lo else 0.0
            for k in range(n):
                c = min(int((np.float64(values[k]) - lo) * scale), cells_per_axis - 1)
                cell[k] = cell[k] * cells_per_axis + c
        num_cells = cells_per_axis**3
        first = np.zeros(num_cells + 1, dtype=np.int64)
        for k in range(n):
            first[cell[k] + 1] += 1
        num_buckets = 0
        for c in range(num_cells):
            num_buckets += first[c + 1] > 0
            first[c + 1] += first[c]
        starts = np.empty(num_buckets + 1, dtype=np.int64)
        bucket = 0
        for c in range(num_cells):
            if first[c + 1] > first[c]:
                starts[bucket] = first[c]
                bucket += 1
        starts[num_buckets] = n
        order = np.empty(n, dtype=np.int64)
        for k in range(n):
            order[first[cell[k]]] = k
            first[cell[k]] += 1
        return order, starts

    @njit(cache=True, nogil=True)
    def _farthest_point_sample_one(x: np.ndarray, y: np.ndarray, z: np.ndarray, chosen: np.ndarray) -> None:
        """FPS of one cloud into chosen (npoint,), exactly the plain loop's picks, touching only
        the points whose running minimum can change.

        The points are grouped into spatial buckets, each with its bounding box and the maximum
        (and first index of it) of its members' running minimum squared distance `temp`. A new
        centre can lower a member's temp only if its distance is below the bucket maximum; the
        float32 squared distance to the box, ((gx·gx + gy·gy) + gz·gz) with the per-axis gaps
        computed by the same subtractions, is a lower bound of every member's float32 distance
        (IEEE rounding is monotone), so a bucket whose bound is >= its maximum is skipped
        with no change to any temp. The global first-index argmax is the bucket maximum that is
        largest, exact ties to the lowest index.
        """
        n, npoint = len(x), len(chosen)
        chosen[:] = 0
        if npoint <= 1 or n == 0:
            return
        order, starts = _bucket_order(x, y, z, max(1, int(np.ceil(np.sqrt(n / 64.0)))))
        num_buckets = len(starts) - 1
        sx, sy, sz = x[order], y[order], z[order]
        temp = np.full(n, np.float32(1e10), dtype=np.float32)
        box = np.empty((num_buckets, 6), dtype=np.float32)
        bucket_max = np.full(num_buckets, np.float32(1e10), dtype=np.float32)
        bucket_arg = np.empty(num_buckets, dtype=np.int64)  # an original index
        for b in range(num_buckets):
            lo, hi = starts[b], starts[b + 1]
            box[b, 0], box[b, 1] = sx[lo:hi].min(), sx[lo:hi].max()
            box[b, 2], box[b, 3] = sy[lo:hi].min(), sy[lo:hi].max()
            box[b, 4], box[b, 5] = sz[lo:hi].min(), sz[lo:hi].max()
            bucket_arg[b] = order[lo]
        zero = np.float32(0.0)
        last = 0
        for step in range(1, npoint):
            cx, cy, cz = x[last], y[last], z[last]
            for b in range(num_buckets):
                gx = box[b, 0] - cx if cx < box[b, 0] else (cx - box[b, 1] if cx > box[b, 1] else zero)
                gy = box[b, 2] - cy if cy < box[b, 2] else (cy - box[b, 3] if cy > box[b, 3] else zero)
                gz = box[b, 4] - cz if cz < box[b, 4] else (cz - box[b, 5] if cz > box[b, 5] else zero)
                if (gx * gx + gy * gy) + gz * gz >= bucket_max[b]:
                    continue
                lo, hi = starts[b], starts[b + 1]
                for k in range(lo, hi):
                    dx, dy, dz = sx[k] - cx, sy[k] - cy, sz[k] - cz
                    temp[k] = min(temp[k], (dx * dx + dy * dy) + dz * dz)
                best, best_value = lo, temp[lo]
                for k in range(lo + 1, hi):
                    if temp[k] > best_value:
                        best, best_value = k, temp[k]
                bucket_max[b], bucket_arg[b] = best_value, order[best]
            best_bucket = 0
            for b in range(1, num_buckets):
                if bucket_max[b] > bucket_max[best_bucket] or (
                    bucket_max[b] == bucket_max[best_bucket] and bucket_arg[b] < bucket_arg[best_bucket]
                ):
                    best_bucket = b
            last = bucket_arg[best_bucket]
            chosen[step] = last

    @njit(cache=True, nogil=True)
    def farthest_point_sample(points_T: np.ndarray, npoint: int) -> np.ndarray:
        """points_T (B, 3, N) float32 -> (B, npoint) int64: start at index 0, running minimum
        squared distance from 1e10, first index of the maximum."""
        chosen = np.zeros((points_T.shape[0], npoint), dtype=np.int64)
        for b in range(points_T.shape[0]):
            _farthest_point_sample_one(points_T[b, 0], points_T[b, 1], points_T[b, 2], chosen[b])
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
        ties to the lowest index.

        The known points are grouped into spatial buckets (as in FPS). Per unknown point the
        bucket with the smallest float32 lower bound (see `_farthest_point_sample_one`) is
        scanned first, then every other bucket whose bound is not above the third-nearest
        distance so far: a skipped bucket holds only points strictly farther than three found
        ones. Buckets come in no index order, so candidates are ranked by (distance, index).
        """
        batch, n, m = unknown_T.shape[0], unknown_T.shape[2], known_T.shape[2]
        sq_dist = np.empty((batch, n, 3), dtype=np.float32)
        idx = np.zeros((batch, n, 3), dtype=np.int64)
        inf = np.float32(np.inf)
        zero = np.float32(0.0)
        for b in range(batch):
            kx, ky, kz = known_T[b, 0], known_T[b, 1], known_T[b, 2]
            order, starts = _bucket_order(kx, ky, kz, max(1, int(np.ceil(np.sqrt(m / 64.0)))))
            num_buckets = len(starts) - 1
            sx, sy, sz = kx[order], ky[order], kz[order]
            box = np.empty((6, num_buckets), dtype=np.float32)
            for bucket in range(num_buckets):
                lo, hi = starts[bucket], starts[bucket + 1]
                box[0, bucket], box[1, bucket] = sx[lo:hi].min(), sx[lo:hi].max()
                box[2, bucket], box[3, bucket] = sy[lo:hi].min(), sy[lo:hi].max()
                box[4, bucket], box[5, bucket] = sz[lo:hi].min(), sz[lo:hi].max()
            bound = np.empty(num_buckets, dtype=np.float32)
            row = np.empty(m, dtype=np.float32)
            for i in range(n):
                ux, uy, uz = unknown_T[b, 0, i], unknown_T[b, 1, i], unknown_T[b, 2, i]
                nearest_bucket = 0
                for bucket in range(num_buckets):
                    gx = (
                        box[0, bucket] - ux
                        if ux < box[0, bucket]
                        else (ux - box[1, bucket] if ux > box[1, bucket] else zero)
                    )
                    gy = (
                        box[2, bucket] - uy
                        if uy < box[2, bucket]
                        else (uy - box[3, bucket] if uy > box[3, bucket] else zero)
                    )
                    gz = (
                        box[4, bucket] - uz
                        if uz < box[4, bucket]
                        else (uz - box[5, bucket] if uz > box[5, bucket] else zero)
                    )
                    bound[bucket] = (gx * gx + gy * gy) + gz * gz
                    if bound[bucket] < bound[nearest_bucket]:
                        nearest_bucket = bucket
                d1 = d2 = d3 = inf
                i1 = i2 = i3 = m  # past every index, so a real point at equal distance ranks first
                for visit in range(num_buckets + 1):
                    bucket = nearest_bucket if visit == 0 else visit - 1
                    if (visit > 0 and bucket == nearest_bucket) or bound[bucket] > d3:
                        continue
                    lo, hi = starts[bucket], starts[bucket + 1]
                    for k in range(lo, hi):  # a separate loop, so that it vectorises
                        dx, dy, dz = sx[k] - ux, sy[k] - uy, sz[k] - uz
                        row[k - lo] = (dx * dx + dy * dy) + dz * dz
                    for k in range(lo, hi):
                        d = row[k - lo]
                        if d > d3:
                            continue
                        j = order[k]
                        if d < d3 or j < i3:
                            if d < d1 or (d == d1 and j < i1):
                                d3, i3, d2, i2, d1, i1 = d2, i2, d1, i1, d, j
                            elif d < d2 or (d == d2 and j < i2):
                                d3, i3, d2, i2 = d2, i2, d, j
                            else:
                                d3, i3 = d, j
                sq_dist[b, i, 0], sq_dist[b, i, 1], sq_dist[b, i, 2] = d1, d2, d3
                idx[b, i, 0], idx[b, i, 1], idx[b, i, 2] = i1, i2, i3
        return sq_dist, idx

    @njit(cache=True, nogil=True)
    def level_geometry(points_T: np.ndarray, npoint: int, radius_sq: np.float32, nsample: int):
        """One set-abstraction level's sampling and grouping in one call, points_T (B, 3, N):
        (centres_T (B, 3, npoint) float32 = the FPS sample, ball-query indices (B, npoint,
        nsample), three-NN squared distances and indices (B, N, 3) of the points among the
        centres). The next level's points_T is centres_T, so a cloud's whole geometry moves
        between NumPy and torch once, not per operator."""
        chosen = farthest_point_sample(points_T, npoint)
        batch = points_T.shape[0]
        centres_T = np.empty((batch, 3, npoint), dtype=np.float32)
        for b in range(batch):
            for axis in range(3):
                for j in range(npoint):
                    centres_T[b, axis, j] = points_T[b, axis, chosen[b, j]]
        neighbour_idx = ball_query(points_T, centres_T, radius_sq, nsample)
        nn_sq_dist, nn_idx = three_nn(points_T, centres_T)
        return centres_T, neighbour_idx, nn_sq_dist, nn_idx
