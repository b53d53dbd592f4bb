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
  the same run (the rows above use whichever is active: compiled when Numba is installed);
- today's predictor against the one before issue 20's speed work (`predict_baseline.py`,
  commit 5099bf8, same weights and clouds, its scores checked to agree within 1e-5): batch 1
  at --threads and per cloud at batch 16 at --batch16-threads (default 2), the two
  implementations called alternately so that both see the same machine load; the ratio is the
  median of the per-pair ratios.
"""

import argparse
import json
import os
import time
from pathlib import Path
from unittest import mock

import numpy as np
import torch

from aograsp_drake.learning import pointnet2_kernels as kernels
from aograsp_drake.learning import pointnet2_ops as ops
from aograsp_drake.learning.pointscore_net import PointScoreNet
from aograsp_drake.learning.preprocess import prepare_cloud

try:
    from predict_baseline import BASELINE_COMMIT, load_baseline
except ImportError:  # run as benchmarks.predict_speed
    from benchmarks.predict_baseline import BASELINE_COMMIT, load_baseline

ROOT = Path(__file__).resolve().parent.parent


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


def measure_pair(new, old, runs: int) -> tuple[float, float, float]:
    """(median wall ms of new, of old, median of the per-pair ratios old / new), the two called
    alternately `runs` times after one warm-up call each."""
    new()
    old()
    new_s, old_s = [], []
    for _ in range(runs):
        for function, times in ((new, new_s), (old, old_s)):
            start = time.perf_counter()
            function()
            times.append(time.perf_counter() - start)
    new_s, old_s = np.array(new_s), np.array(old_s)
    return 1e3 * float(np.median(new_s)), 1e3 * float(np.median(old_s)), float(np.median(old_s / new_s))


def compare_with_baseline(model, single, clouds, args) -> dict:
    """Today's forward against the pre-issue-20 predictor's, same weights: see the docstring."""
    baseline = load_baseline(ROOT).PointScoreNet().eval()
    baseline.load_state_dict(model.state_dict())
    with torch.inference_mode():
        difference = (model(clouds) - baseline(clouds)).abs().max().item()
        if difference > 1e-5:
            raise AssertionError(f"scores differ from the baseline's by {difference:.2e} (> 1e-5)")
        batch1 = measure_pair(lambda: model(single), lambda: baseline(single), args.runs)
        torch.set_num_threads(args.batch16_threads)
        try:
            batch16 = measure_pair(lambda: model(clouds), lambda: baseline(clouds), args.batch16_runs)
        finally:
            torch.set_num_threads(args.threads)
    return {
        "baseline_commit": BASELINE_COMMIT,
        "baseline_max_score_difference": difference,
        "batch16_threads": args.batch16_threads,
        "vs_baseline_batch1_wall_ms": batch1[0],
        "baseline_batch1_wall_ms": batch1[1],
        "vs_baseline_batch1_ratio": batch1[2],
        "vs_baseline_per_cloud_batch16_wall_ms": batch16[0] / len(clouds),
        "baseline_per_cloud_batch16_wall_ms": batch16[1] / len(clouds),
        "vs_baseline_batch16_ratio": batch16[2],
    }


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
    parser.add_argument(
        "--batch16-threads",
        type=int,
        default=2,
        help="torch threads for the batch-16 comparison with the baseline",
    )
    parser.add_argument("--no-baseline", action="store_true", help="skip the comparison with the baseline")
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

    comparison = {}
    if not args.no_baseline:
        try:
            comparison = compare_with_baseline(model, single, clouds, args)
        except RuntimeError as e:  # no git history: the comparison rows are left out
            print(f"no baseline comparison: {e}")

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
    if comparison:
        c = comparison
        print(
            f"vs the predictor of {c['baseline_commit']} (alternating calls, scores within "
            f"{c['baseline_max_score_difference']:.1e}):\n"
            f"  batch 1, {args.threads} thread(s): {c['vs_baseline_batch1_wall_ms']:.1f} ms vs "
            f"{c['baseline_batch1_wall_ms']:.1f} ms, {c['vs_baseline_batch1_ratio']:.2f}x\n"
            f"  per cloud at batch 16, {c['batch16_threads']} threads: "
            f"{c['vs_baseline_per_cloud_batch16_wall_ms']:.1f} ms vs "
            f"{c['baseline_per_cloud_batch16_wall_ms']:.1f} ms, {c['vs_baseline_batch16_ratio']:.2f}x "
            f"(target <= 40 ms: {'met' if c['vs_baseline_per_cloud_batch16_wall_ms'] <= 40 else 'not met'})"
        )
    if args.json:
        results = {
            "threads": args.threads,
            "runs": args.runs,
            "batch16_runs": args.batch16_runs,
            **comparison,
        }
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
