"""Speed of the AO-Grasp point-score network on CPU.

    python benchmarks/predict_speed.py [--runs 15] [--batch16-runs 3] [--threads N] [--json out.json]

Cloud: a synthetic 4096-point partial view of a box (front and side faces), ~1 m from the
camera, mean-centred. Randomly initialised weights in eval mode (speed does not depend on them).
Timed, after one warm-up call each, as the median of repeated runs, in wall-clock ms and in
process CPU ms (CPU time is the steadier number on a shared machine: it leaves out time the
process waits for a core):
- the full forward pass at batch 1 and batch 16;
- its parts at batch 1: farthest-point sampling (all 4 levels), ball query + three-NN (all 4
  levels, one pass), and the learned layers (shared MLPs = the 1×1 convolutions, FP, head);
- the ball query alone against the naive baseline, a per-centre Python loop over the same
  exact distances, both over all 4 levels, the baseline run once (it is slow): the ratio;
- the geometry (FPS + ball query + three-NN, 4 levels) and the forward pass at batch 1 with the
  compiled loops (`pointnet2_kernels`, Numba) against the vectorised NumPy implementation, in
  the same run (the rows above use whichever is active: compiled when Numba is installed).
"""

import argparse
import json
import os
import time
from unittest import mock

import numpy as np
import torch

from aograsp_drake.learning import pointnet2_kernels as kernels
from aograsp_drake.learning import pointnet2_ops as ops
from aograsp_drake.learning.pointscore_net import PointScoreNet
from aograsp_drake.learning.preprocess import prepare_cloud


def box_view_C(num_points: int, rng: np.random.Generator) -> np.ndarray:
    """A box's front face (z = 1 m) and right side face as a camera sees them, metres, frame C."""
    points = np.stack(
        [rng.uniform(-0.3, 0.3, num_points), rng.uniform(-0.4, 0.4, num_points), np.full(num_points, 1.0)],
        axis=1,
    )
    side = rng.random(num_points) < 0.3
    points[side, 0] = 0.3
    points[side, 2] = rng.uniform(1.0, 1.4, side.sum())
    return points + rng.normal(scale=0.002, size=points.shape)


def measure(function, runs: int) -> tuple[float, float]:
    """(median wall ms, median CPU ms) of `runs` calls after one warm-up call."""
    function()
    wall, cpu = [], []
    for _ in range(runs):
        w0, c0 = time.perf_counter(), time.process_time()
        function()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return 1e3 * float(np.median(wall)), 1e3 * float(np.median(cpu))


def naive_ball_query(xyz: torch.Tensor, new_xyz: torch.Tensor, radius: float, nsample: int) -> torch.Tensor:
    """Baseline: one centre at a time, same exact distances and rules (batch 1)."""
    radius_sq = np.float32(radius) * np.float32(radius)
    points = xyz[0]
    result = torch.zeros(new_xyz.shape[1], nsample, dtype=torch.int64)
    for i, centre in enumerate(new_xyz[0]):
        diff = points - centre
        sq = diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1] + diff[:, 2] * diff[:, 2]
        hits = torch.nonzero(sq < radius_sq).flatten()[:nsample]
        if len(hits):
            result[i] = hits[0]
            result[i, : len(hits)] = hits
    return result[None]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="timed runs at batch 1")
    parser.add_argument("--batch16-runs", type=int, default=3, help="timed runs at batch 16")
    parser.add_argument(
        "--threads",
        type=int,
        default=len(os.sched_getaffinity(0)),
        help="torch intra-op threads (default: the cores available)",
    )
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)

    rng = np.random.default_rng(0)
    clouds = torch.stack([torch.from_numpy(prepare_cloud(box_view_C(4096, rng)).points) for _ in range(16)])
    single = clouds[:1]
    model = PointScoreNet().eval()
    backbone = model.pointnet2
    with torch.inference_mode():
        levels = backbone.geometry(single)

    def forward(batch):
        return lambda: model(batch)

    def fps_all_levels():
        for sa, level in zip(backbone.SA_modules, levels):
            ops.farthest_point_sample(level.points, sa.npoint)

    def queries_all_levels(with_three_nn=True):
        for sa, level in zip(backbone.SA_modules, levels):
            ops.ball_query_and_three_nn(level.points, level.centres, sa.radius, sa.nsample, with_three_nn)

    def learned_layers():
        model.scores_from_features(backbone.features_from_geometry(single, levels))

    rows = []
    with torch.inference_mode():
        rows.append(("forward, batch 1", *measure(forward(single), args.runs)))
        rows.append(("forward, batch 16", *measure(forward(clouds), args.batch16_runs)))
        rows.append(("  per cloud at batch 16", rows[-1][1] / 16, rows[-1][2] / 16))
        rows.append(("batch 1: FPS, 4 levels", *measure(fps_all_levels, args.runs)))
        rows.append(("batch 1: ball query + three-NN", *measure(queries_all_levels, args.runs)))
        rows.append(("batch 1: learned layers (convs, FP, head)", *measure(learned_layers, args.runs)))
        ours = measure(lambda: queries_all_levels(with_three_nn=False), args.runs)
        rows.append(("batch 1: ball query alone, 4 levels", *ours))
        w0, c0 = time.perf_counter(), time.process_time()
        for sa, level in zip(backbone.SA_modules, levels):
            naive = naive_ball_query(level.points, level.centres, sa.radius, sa.nsample)
            assert torch.equal(naive, level.neighbour_idx), "baseline and vectorised ball query disagree"
        naive_ms = (1e3 * (time.perf_counter() - w0), 1e3 * (time.process_time() - c0))
        rows.append(("batch 1: naive per-centre ball query (1 run)", *naive_ms))
        num_part_rows = len(rows)  # the rows with fixed JSON keys; the implementation rows follow

        def geometry():
            backbone.geometry(single)

        implementations = {}
        for name, compiled in (("NumPy", False), ("compiled", True)):
            if compiled and not kernels.AVAILABLE:
                continue
            with mock.patch.object(kernels, "AVAILABLE", compiled):
                implementations[name] = (measure(geometry, args.runs), measure(forward(single), args.runs))
        for name, (geometry_ms, forward_ms) in implementations.items():
            rows.append((f"batch 1: geometry, 4 levels, {name}", *geometry_ms))
            rows.append((f"batch 1: forward, {name} geometry", *forward_ms))

    print(
        f"PointScoreNet on CPU, 4096 points, torch threads = {args.threads}, "
        f"median of {args.runs} runs (batch 16: {args.batch16_runs})"
    )
    print(f"{'':46s} {'wall ms':>9s} {'CPU ms':>9s}")
    for name, wall_ms, cpu_ms in rows:
        print(f"{name:46s} {wall_ms:9.1f} {cpu_ms:9.1f}")
    print(
        f"ball query speed-up over the naive per-centre loop: {naive_ms[0] / ours[0]:.1f}x wall, "
        f"{naive_ms[1] / ours[1]:.1f}x CPU"
    )
    if len(implementations) == 2:
        numpy_ms, compiled_ms = implementations["NumPy"][0], implementations["compiled"][0]
        print(
            f"geometry speed-up of the compiled loops over NumPy: {numpy_ms[0] / compiled_ms[0]:.1f}x wall, "
            f"{numpy_ms[1] / compiled_ms[1]:.1f}x CPU"
        )
    target = "met" if rows[0][1] <= 60.0 else "not met"
    print(f"target <= 60 ms wall at batch 1: {target} ({rows[0][1]:.1f} ms)")
    if args.json:
        results = {"threads": args.threads, "runs": args.runs, "batch16_runs": args.batch16_runs}
        for key, (_, wall_ms, cpu_ms) in zip(
            (
                "forward_batch1",
                "forward_batch16",
                "per_cloud_batch16",
                "fps",
                "ball_query_three_nn",
                "learned_layers",
                "ball_query",
                "naive_ball_query",
            ),
            rows[:num_part_rows],
            strict=True,
        ):
            results[f"{key}_wall_ms"], results[f"{key}_cpu_ms"] = wall_ms, cpu_ms
        for name, (geometry_ms, forward_ms) in implementations.items():
            key = name.lower()
            results[f"geometry_{key}_wall_ms"], results[f"geometry_{key}_cpu_ms"] = geometry_ms
            results[f"forward_batch1_{key}_wall_ms"], results[f"forward_batch1_{key}_cpu_ms"] = forward_ms
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
