"""PointNet++ sampling and grouping operators in plain PyTorch/NumPy (CPU-first, no CUDA ops).

These reproduce the rules of the CUDA kernels the published AO-Grasp checkpoint was trained with
(`pointnet2_ops`, as vendored by the authors), because the network's output depends on *which*
points are sampled and grouped, not only on how many:

- farthest-point sampling (FPS) starts at index 0, keeps a running minimum squared distance
  initialised to 1e10 and takes the first index of the maximum at every step;
- ball query keeps the first `nsample` points in index order whose squared distance is < r²
  and repeats the first hit in empty slots;
- three-NN interpolation uses inverse Euclidean distances 1 / (d + 1e-8), normalised.

Squared distances are always evaluated as ((dx·dx + dy·dy) + dz·dz) in float32, never via the
|a|² − 2a·b + |b|² expansion: the expansion is cheaper but rounds differently, which flips
points lying near a ball boundary and FPS near-ties. Two residual differences from the GPU are
unavoidable and documented here once: nvcc contracts the distance into fused multiply-adds (a
last-ulp difference), and the FPS kernel's parallel argmax breaks *exact* float ties by thread
order rather than by lowest index. Both only matter for exact float ties.

Two implementations of each rule, bitwise identical: compiled loops (`pointnet2_kernels`,
Numba; the whole geometry of a 4096-point cloud 5-10x faster, `benchmarks/predict_speed.py`) when
Numba is importable, else the vectorised NumPy code below. `use_compiled_kernels` says which runs.

Layout: everything is point-major, coordinates (B, N, 3) and features (B, N, C), so that a
gather moves whole contiguous feature rows and the shared MLPs are plain matrix products.
Distance blocks are processed in chunks of about 1 MiB: on a CPU a (1024, 4096) float block is
16 MiB, and every extra pass over memory that size costs more than the arithmetic.
"""

import os
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import torch

from aograsp_drake.learning import pointnet2_kernels as kernels

# Candidates kept per refresh in the farthest-point sampler (see `_farthest_point_sample_one`).
# It trades the cost of a refresh (an argpartition over N plus an s×s distance block) against
# the number of refreshes; the result does not depend on it. 32-64 was fastest for 4096 -> 1024
# (~13 ms vs ~18 ms at 256 on the 2-core development machine).
_FPS_CANDIDATES = 64
# Values per distance chunk: 2**18 float32 (1 MiB) stay in L2 cache.
_CHUNK_ELEMENTS = 1 << 18


def _chunks(num_rows: int, row_elements: int) -> list[slice]:
    """Slices covering range(num_rows), each chunk holding about _CHUNK_ELEMENTS values."""
    step = max(1, _CHUNK_ELEMENTS // max(1, row_elements))
    return [slice(start, start + step) for start in range(0, num_rows, step)]


def _squared_distances_T(a: torch.Tensor, b_T: torch.Tensor) -> torch.Tensor:
    """Exact float32 squared distances, a (B, m, 3) × b_T (B, 3, n) contiguous -> (B, m, n).

    b comes transposed so that each coordinate row is contiguous and the inner loop vectorises.
    """
    d = (a[:, :, 0:1] - b_T[:, 0:1, :]).square_()
    d += (a[:, :, 1:2] - b_T[:, 1:2, :]).square_()
    d += (a[:, :, 2:3] - b_T[:, 2:3, :]).square_()
    return d


def squared_distances(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Exact float32 squared distances ((dx·dx + dy·dy) + dz·dz), a (B, m, 3) × b (B, n, 3) -> (B, m, n)."""
    return _squared_distances_T(a, b.transpose(1, 2).contiguous())


def _squared_distances_np(
    a_T: np.ndarray, b_T: np.ndarray, out: np.ndarray, scratch: np.ndarray
) -> np.ndarray:
    """NumPy twin of `_squared_distances_T`: a_T (..., 3, m), b_T (..., 3, n) -> out[..., :m, :n].

    out and scratch are preallocated (..., >= m, >= n) buffers, reused across calls so that
    no fresh memory is touched per block.
    """
    m, n = a_T.shape[-1], b_T.shape[-1]
    d, e = out[..., :m, :n], scratch[..., :m, :n]
    np.subtract(a_T[..., 0, :, None], b_T[..., 0, None, :], out=d)
    d *= d
    np.subtract(a_T[..., 1, :, None], b_T[..., 1, None, :], out=e)
    e *= e
    d += e
    np.subtract(a_T[..., 2, :, None], b_T[..., 2, None, :], out=e)
    e *= e
    d += e
    return d


def _farthest_point_sample_one(points_T: np.ndarray, npoint: int) -> np.ndarray:
    """Exact FPS of one cloud, points_T (3, N) float32 -> (npoint,) int64 indices.

    A plain FPS step is a full-length distance row, a min and an argmax, ~10 array operations,
    and on a CPU their per-call overhead dominates (~25-45 ms for 4096 -> 1024). This version
    returns bitwise the same indices with ~2 operations on short arrays per step:

    - `temp` (the running min squared distance of every point) is brought up to date only at a
      *refresh*, in one vectorised pass over the rows of the centres chosen since the last one;
    - a refresh makes the `s` points with the largest `temp` the candidates C (sorted by index);
      `bound` is the largest `temp` outside C. `temp` only decreases, so until the next refresh
      no outside point can exceed `bound`;
    - steps then run on C alone, using the s×s distances within C: while the largest candidate
      value is strictly above `bound` it is the global maximum, and the first such candidate in
      index order is the global first-index argmax. Otherwise refresh;
    - if right after a refresh the maximum is not above `bound` (an exact tie straddles the
      candidate boundary), one plain step on the full, up-to-date `temp` guarantees progress;
      once that maximum is 0, all remaining picks are the same first index, as in the kernel.
    """
    n = points_T.shape[1]
    chosen = np.zeros(npoint, dtype=np.int64)
    if npoint <= 1:
        return chosen
    num_candidates = min(_FPS_CANDIDATES, n)
    temp = np.full(n, 1e10, dtype=np.float32)
    rows, rows_scratch = (np.empty((num_candidates, n), np.float32) for _ in range(2))
    block, block_scratch = (np.empty((num_candidates, num_candidates), np.float32) for _ in range(2))
    count = 1  # index 0 is always the first centre
    applied = 0  # chosen[:applied] are folded into temp
    while count < npoint:
        # A run selects each candidate at most once (its temp becomes 0), so count - applied <= s.
        new_rows = _squared_distances_np(points_T[:, chosen[applied:count]], points_T, rows, rows_scratch)
        np.minimum(temp, new_rows.min(axis=0), out=temp)
        applied = count
        if num_candidates >= n:
            candidates = np.arange(n)
            bound = -np.inf
        else:
            order = np.argpartition(temp, n - num_candidates - 1)
            candidates = np.sort(order[n - num_candidates :])
            bound = temp[order[n - num_candidates - 1]]
        candidates_T = np.ascontiguousarray(points_T[:, candidates])
        within = _squared_distances_np(candidates_T, candidates_T, block, block_scratch)
        temp_candidates = temp[candidates]
        start = count
        while count < npoint:
            best = int(temp_candidates.argmax())
            if not temp_candidates[best] > bound:
                break
            chosen[count] = candidates[best]
            count += 1
            np.minimum(temp_candidates, within[best], out=temp_candidates)
        if count == start:
            best = int(temp.argmax())
            if temp[best] == 0:  # every point is chosen or a duplicate: temp stays 0, picks repeat
                chosen[count:] = best
                break
            chosen[count] = best
            count += 1
    return chosen


def use_compiled_kernels() -> bool:
    """Whether the compiled loops run (Numba importable and not disabled with AOGRASP_DRAKE_NUMBA=0)."""
    return kernels.AVAILABLE


def _coordinates_T(xyz: torch.Tensor) -> np.ndarray:
    """(B, 3, N) float32 C-contiguous NumPy copy of (B, N, 3) coordinates, for the kernels."""
    return xyz.detach().to("cpu", torch.float32).transpose(1, 2).contiguous().numpy()


def farthest_point_sample(xyz: torch.Tensor, npoint: int) -> torch.Tensor:
    """Farthest-point sampling, xyz (B, N, 3) -> (B, npoint) int64 indices.

    Exactly the reference rule (start at 0, running min squared distance from 1e10, first-index
    argmax). When npoint exceeds the number of distinct points, later picks repeat (temp is 0
    everywhere and the first index wins), as in the reference. The sequential part runs in
    NumPy, whose per-call overhead is several times lower than torch's on 4096-element arrays.
    """
    if xyz.ndim != 3 or xyz.shape[-1] != 3:
        raise ValueError(f"xyz must be (B, N, 3), got {tuple(xyz.shape)}")
    if use_compiled_kernels():
        return torch.from_numpy(kernels.farthest_point_sample(_coordinates_T(xyz), int(npoint))).to(
            xyz.device
        )
    points_T = _coordinates_T(xyz)
    chosen = np.stack([_farthest_point_sample_one(cloud, npoint) for cloud in points_T])
    return torch.from_numpy(chosen).to(xyz.device)


def _three_smallest(sq_dist: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Per row of sq_dist (B, P, M >= 3): the 3 smallest values and their indices, ordered by
    (value, index), i.e. exactly the kernel's choice, including its lowest-index tie rule.

    topk is an order of magnitude faster than repeated argmin but breaks ties arbitrarily, so:
    take the 4 smallest; where the 4th is larger than the 3rd the chosen set is unambiguous and
    only needs ordering by (value, index); the rare rows where it is not get a stable sort.
    """
    smallest = torch.topk(sq_dist, min(4, sq_dist.shape[-1]), dim=-1, largest=False, sorted=True)
    values, idx = smallest.values[..., :3], smallest.indices[..., :3]
    idx, by_index = idx.sort(dim=-1)
    values, by_value = values.gather(-1, by_index).sort(dim=-1, stable=True)
    idx = idx.gather(-1, by_value)
    if sq_dist.shape[-1] > 3:
        ambiguous = (smallest.values[..., 3] == values[..., 2]).nonzero(as_tuple=True)
        if ambiguous[0].numel():
            tied_rows = sq_dist[ambiguous]
            order = torch.sort(tied_rows, dim=-1, stable=True).indices[:, :3]
            values[ambiguous], idx[ambiguous] = tied_rows.gather(-1, order), order
    return values, idx


def _ranks_in_sorted_groups(counts: np.ndarray) -> np.ndarray:
    """0, 1, ... within each run of a group-sorted sequence whose group sizes are counts."""
    return np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)


def _ranks_within_groups(group: np.ndarray, num_groups: int) -> tuple[np.ndarray, np.ndarray]:
    """For a sequence of group ids: each element's rank among its group's elements, in sequence
    order, and the size of every group."""
    counts = np.bincount(group, minlength=num_groups)
    small = group.astype(np.int16) if num_groups <= np.iinfo(np.int16).max else group  # radix sort
    ranks = np.empty(len(group), dtype=np.int64)
    ranks[np.argsort(small, kind="stable")] = _ranks_in_sorted_groups(counts)
    return ranks, counts


def _three_smallest_among_hits(
    sq_dist: np.ndarray, hit: np.ndarray, num_rows: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Three-NN of each row of sq_dist (rows, M) from the row's entries listed in `hit` (flat
    indices) alone, exact when the row has >= 3 of them and every other entry is larger.

    Sorting the packed keys (row, value bits, column) orders each row's hits by (value, index),
    the kernel's rule; non-negative float32 bit patterns sort like the floats. Returns values
    (rows, 3), indices (rows, 3), and the rows with fewer than 3 hits (left unset).
    """
    num_cols = sq_dist.shape[-1]
    col_bits = max(1, (num_cols - 1).bit_length())
    row, col = np.divmod(hit, num_cols)
    value_bits = sq_dist.reshape(-1)[hit].view(np.int32).astype(np.int64)
    keys = np.sort((row << (31 + col_bits)) | (value_bits << col_bits) | col)
    counts = np.bincount(row, minlength=num_rows)
    first3 = keys[_ranks_in_sorted_groups(counts) < 3]
    complete = np.repeat(counts >= 3, np.minimum(counts, 3))
    values = np.empty((num_rows, 3), dtype=np.float32)
    idx = np.empty((num_rows, 3), dtype=np.int64)
    rows_with_3 = counts >= 3
    values[rows_with_3] = (
        ((first3[complete] >> col_bits) & 0x7FFFFFFF).astype(np.int32).view(np.float32).reshape(-1, 3)
    )
    idx[rows_with_3] = (first3[complete] & ((1 << col_bits) - 1)).reshape(-1, 3)
    return values, idx, np.flatnonzero(~rows_with_3)


def ball_query_and_three_nn(
    points: torch.Tensor, centres: torch.Tensor, radius: float, nsample: int, with_three_nn: bool = True
) -> tuple[torch.Tensor, torch.Tensor | None, torch.Tensor | None]:
    """Both neighbourhood queries between one level's points (B, N, 3) and its centres (B, M, 3).

    A set-abstraction level groups, for each centre, the points within `radius` (ball query),
    and the matching feature-propagation level interpolates, for each point, from its 3 nearest
    centres (three-NN). Both are answered from one pass over the squared distances, in
    (B, chunk, M) blocks over chunks of points, whose hits (entries < radius²) are listed once:

    - neighbour_idx (B, M, nsample) int64: per centre the first `nsample` point indices, in
      index order, with squared distance strictly below radius² (radius² rounded to float32, as
      the kernel does); empty slots repeat the first hit; a centre without any hit gets 0s (the
      kernel's zero-filled output). A hit's slot is its rank among its centre's hits of the
      block plus the centre's hits in earlier blocks; hits past nsample all land in a spare
      column that is dropped.
    - nn_dist (B, N, 3) Euclidean and nn_idx (B, N, 3) int64 (None unless with_three_nn; needs
      M >= 3): nearest first, exact ties to the lowest index, as in the kernel. Where hits are
      sparse (at level 0 a point has ~40 of 1024 centres within the radius) the 3 nearest are
      taken from a point's hits, which is exact whenever it has at least 3; otherwise, and for
      dense blocks, from topk over all centres.

    Everything but the topk runs in NumPy: several times faster than torch for these small
    arrays, and single-threaded, so it never waits on an intra-op thread pool (costly on a
    shared machine). CPU tensors only (the network's geometry always runs on the CPU); not
    differentiated.
    """
    radius_sq = np.float32(radius) * np.float32(radius)
    if use_compiled_kernels():
        points_np, centres_np = _coordinates_T(points), _coordinates_T(centres)
        neighbour_idx = torch.from_numpy(kernels.ball_query(points_np, centres_np, radius_sq, int(nsample)))
        if not with_three_nn:
            return neighbour_idx, None, None
        nn_sq_dist, nn_idx = kernels.three_nn(points_np, centres_np)
        return neighbour_idx, torch.from_numpy(np.sqrt(nn_sq_dist)), torch.from_numpy(nn_idx)
    batch, num_points = points.shape[:2]
    num_centres = centres.shape[1]
    num_rows = batch * num_centres
    points_T = points.detach().transpose(1, 2).contiguous().numpy()
    centres_T = centres.detach().transpose(1, 2).contiguous().numpy()
    chunks = _chunks(num_points, num_rows)
    chunk_size = min(num_points, chunks[0].stop) if chunks else 0
    buffers = [np.empty((batch, chunk_size, num_centres), dtype=np.float32) for _ in range(2)]
    # One spare column receives every hit beyond the first nsample (cheaper than filtering them).
    neighbour_idx = np.zeros((num_rows, nsample + 1), dtype=np.int64)
    hits_so_far = np.zeros(num_rows, dtype=np.int64)
    nn_sq_dist = np.empty((batch, num_points, 3), dtype=np.float32)
    nn_idx = np.empty((batch, num_points, 3), dtype=np.int64)
    for rows in chunks:
        block = _squared_distances_np(points_T[:, :, rows], centres_T, *buffers)  # (B, chunk, M)
        chunk = block.shape[1]
        hit = np.flatnonzero(block < radius_sq)  # point-major: (b * chunk + p) * M + m
        block_row, centre = np.divmod(hit, num_centres)
        b, point = np.divmod(block_row, chunk)
        row = b * num_centres + centre
        rank, hits = _ranks_within_groups(row, num_rows)
        neighbour_idx[row, np.minimum(rank + hits_so_far[row], nsample)] = point + rows.start
        hits_so_far += hits
        if not with_three_nn:
            continue
        if 8 * len(hit) <= block.size:
            values, idx, incomplete = _three_smallest_among_hits(
                block.reshape(-1, num_centres), hit, batch * chunk
            )
        else:
            values = np.empty((batch * chunk, 3), dtype=np.float32)
            idx = np.empty((batch * chunk, 3), dtype=np.int64)
            incomplete = np.arange(batch * chunk)
        if len(incomplete):
            fallback_rows = torch.from_numpy(block.reshape(-1, num_centres)[incomplete])
            fallback = _three_smallest(fallback_rows.unsqueeze(1))
            values[incomplete], idx[incomplete] = fallback[0][:, 0].numpy(), fallback[1][:, 0].numpy()
        nn_sq_dist[:, rows], nn_idx[:, rows] = values.reshape(batch, chunk, 3), idx.reshape(batch, chunk, 3)
    neighbour_idx = neighbour_idx[:, :nsample]
    empty = np.arange(nsample) >= hits_so_far[:, None]
    neighbour_idx = np.where(empty, neighbour_idx[:, :1], neighbour_idx)
    neighbour_idx = torch.from_numpy(neighbour_idx).view(batch, num_centres, nsample)
    if not with_three_nn:
        return neighbour_idx, None, None
    return neighbour_idx, torch.from_numpy(np.sqrt(nn_sq_dist)), torch.from_numpy(nn_idx)


def level_geometries(
    xyz: torch.Tensor, npoints: Sequence[int], radii: Sequence[float], nsamples: Sequence[int]
) -> list[tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]]:
    """Sampling and grouping of successive set-abstraction levels for clouds xyz (B, N, 3): per
    level (points (B, N_l, 3), centres (B, M, 3) = the FPS sample of points, neighbour_idx
    (B, M, nsample), nn_dist (B, N_l, 3) Euclidean and nn_idx (B, N_l, 3) of the points'
    three nearest centres); each level's points are the previous level's centres.

    Compiled: one call per level, the coordinates staying in NumPy between levels. The kernels
    release the GIL, so with more than one torch thread a batch is split into that many groups
    of clouds run at once (the rules are per cloud, so the result is the same).
    """
    if not use_compiled_kernels():
        levels, points = [], xyz.detach().to("cpu", torch.float32)
        for npoint, radius, nsample in zip(npoints, radii, nsamples):
            centres = gather_rows(points, farthest_point_sample(points, npoint))
            levels.append((points, centres, *ball_query_and_three_nn(points, centres, radius, nsample)))
            points = centres
        return levels
    points_T = _coordinates_T(xyz)
    settings = [
        (int(npoint), np.float32(radius) * np.float32(radius), int(nsample))
        for npoint, radius, nsample in zip(npoints, radii, nsamples)
    ]

    def run(cloud_group: np.ndarray) -> list[tuple[np.ndarray, ...]]:
        levels, level_points_T = [], cloud_group
        for setting in settings:
            centres_T, neighbour_idx, nn_sq_dist, nn_idx = kernels.level_geometry(level_points_T, *setting)
            levels.append((level_points_T, centres_T, neighbour_idx, np.sqrt(nn_sq_dist), nn_idx))
            level_points_T = centres_T
        return levels

    groups = min(torch.get_num_threads(), len(points_T))
    if groups > 1:
        parts = list(thread_pool(groups).map(run, np.array_split(points_T, groups)))
        levels = [tuple(np.concatenate(arrays) for arrays in zip(*level)) for level in zip(*parts)]
    else:
        levels = run(points_T)
    return [
        (
            torch.from_numpy(level_points_T).transpose(1, 2).contiguous(),
            torch.from_numpy(centres_T).transpose(1, 2).contiguous(),
            *(torch.from_numpy(array) for array in rest),
        )
        for level_points_T, centres_T, *rest in levels
    ]


# (pid, workers, pool): a forked child inherits the object but not its threads, so it makes its own.
_POOL: tuple[int, int, ThreadPoolExecutor] | None = None


def thread_pool(workers: int) -> ThreadPoolExecutor:
    """A process-wide pool of at least `workers` threads, for work that releases the GIL."""
    global _POOL
    if _POOL is None or _POOL[0] != os.getpid() or _POOL[1] < workers:
        _POOL = (os.getpid(), workers, ThreadPoolExecutor(workers, thread_name_prefix="pointnet2"))
    return _POOL[2]


def ball_query(xyz: torch.Tensor, new_xyz: torch.Tensor, radius: float, nsample: int) -> torch.Tensor:
    """Neighbour indices, xyz (B, N, 3), new_xyz (B, M, 3) -> (B, M, nsample) int64.

    The rule is documented in `ball_query_and_three_nn`.
    """
    return ball_query_and_three_nn(xyz, new_xyz, radius, nsample, with_three_nn=False)[0]


def three_nn(unknown: torch.Tensor, known: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The 3 nearest `known` (B, m >= 3, 3) points of every `unknown` (B, n, 3) point, nearest
    first, exact ties to the lowest index: (Euclidean distances (B, n, 3), indices (B, n, 3))."""
    if use_compiled_kernels():
        sq_dist, idx = kernels.three_nn(_coordinates_T(unknown), _coordinates_T(known))
        return torch.from_numpy(np.sqrt(sq_dist)), torch.from_numpy(idx)
    unknown, known = unknown.detach(), known.detach()
    batch, n = unknown.shape[:2]
    known_T = known.transpose(1, 2).contiguous()
    sq_dist = torch.empty(batch, n, 3, dtype=unknown.dtype)
    idx = torch.empty(batch, n, 3, dtype=torch.int64)
    for rows in _chunks(n, batch * known.shape[1]):
        sq_dist[:, rows], idx[:, rows] = _three_smallest(_squared_distances_T(unknown[:, rows], known_T))
    return sq_dist.sqrt_(), idx


def gather_rows(values: torch.Tensor, idx: torch.Tensor) -> torch.Tensor:
    """Rows of values (B, N, C) at idx (B, *S) -> (B, *S, C). Grouping and gathering both."""
    batch, num_rows, channels = values.shape
    offsets = torch.arange(batch, device=idx.device).mul_(num_rows).view(batch, *([1] * (idx.ndim - 1)))
    flat = values.reshape(batch * num_rows, channels).index_select(0, (idx + offsets).reshape(-1))
    return flat.view(*idx.shape, channels)


def three_interpolate(values: torch.Tensor, idx: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """Weighted sum of 3 known rows, values (B, m, C), idx/weight (B, n, 3) -> (B, n, C)."""
    neighbours = gather_rows(values, idx)  # (B, n, 3, C)
    result = neighbours[:, :, 0] * weight[:, :, 0:1]
    result.addcmul_(neighbours[:, :, 1], weight[:, :, 1:2])
    return result.addcmul_(neighbours[:, :, 2], weight[:, :, 2:3])


def inverse_distance_weights(dist: torch.Tensor) -> torch.Tensor:
    """Three-NN interpolation weights 1 / (d + 1e-8), normalised over the last dim."""
    inverse = 1.0 / (dist + 1e-8)
    return inverse / inverse.sum(dim=-1, keepdim=True)
