"""Speed of the geometric grasp-orientation search and of `rigid` scoring, on CPU.

    python benchmarks/orientation_speed.py [--repeats 5] [--naive-rigid-points 512] [--json out.json]

Cloud: a synthetic 4096-point partial view of a door with a bar handle. Timed (median ms):
- orientations for the 200 highest-scoring candidates (the proposal pool), vectorised;
- the same 200 candidates through a per-candidate Python loop over the same kernel (one
  candidate per call): the naive baseline, which must give the same grasps;
- `rigid` scoring of all 4096 points, vectorised, and the per-candidate loop on a subset of
  points, scaled to 4096.
Prints one line per measurement and the speed-up ratios.
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from _timing import median_ms
from scipy.spatial import cKDTree

from aograsp_drake.grasping import RigidGraspScorer, compute_grasp_orientations, synthetic


def per_candidate_loop(points_C, normals_C, candidates, tree):
    """The naive baseline: the orientation search one candidate at a time."""
    results = [compute_grasp_orientations(points_C, normals_C, [index], kdtree=tree) for index in candidates]
    return (np.concatenate([r.R_CG for r in results]), np.concatenate([r.quality for r in results]))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument(
        "--naive-rigid-points",
        type=int,
        default=512,
        help="points timed for the naive rigid loop (scaled to the cloud)",
    )
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()

    cloud = synthetic.door_with_bar_handle(np.random.default_rng(0), n_points=4096)
    points_C, normals_C = cloud.points_C, cloud.normals_C
    n_points = len(points_C)
    # A score field peaked on the handle, like a network's: the pool is the handle and the
    # door around it.
    scores = np.exp(-np.sum((points_C - cloud.truth["bar_center_C"]) ** 2, axis=1) / 0.08**2)
    pool = np.argsort(-scores)[:200]
    tree = cKDTree(points_C)

    vectorised = compute_grasp_orientations(points_C, normals_C, pool, kdtree=tree)
    naive_R, naive_quality = per_candidate_loop(points_C, normals_C, pool, tree)
    max_quality_diff = float(np.abs(naive_quality - vectorised.quality).max())
    max_rotation_diff = float(np.abs(naive_R - vectorised.R_CG).max())

    pool_ms = median_ms(
        lambda: compute_grasp_orientations(points_C, normals_C, pool, kdtree=tree), args.repeats
    )
    naive_pool_ms = median_ms(
        lambda: per_candidate_loop(points_C, normals_C, pool, tree), max(1, args.repeats // 2)
    )

    scorer = RigidGraspScorer()
    rigid_ms = median_ms(lambda: scorer.score_points(points_C, normals_C), max(1, args.repeats // 2))
    subset = np.random.default_rng(1).choice(n_points, min(args.naive_rigid_points, n_points), replace=False)
    naive_subset_ms = median_ms(lambda: per_candidate_loop(points_C, normals_C, subset, tree), 1)
    naive_rigid_ms = naive_subset_ms * n_points / len(subset)

    print(f"cloud: {n_points} points; numpy {np.__version__}")
    print(
        f"orientations, 200 candidates: vectorised {pool_ms:8.1f} ms | per-candidate loop "
        f"{naive_pool_ms:8.1f} ms | speed-up {naive_pool_ms / pool_ms:5.1f}x "
        f"(max |dq| {max_quality_diff:.1e}, max |dR| {max_rotation_diff:.1e})"
    )
    print(
        f"rigid scoring, {n_points} points: vectorised {rigid_ms:8.1f} ms | per-candidate loop "
        f"{naive_rigid_ms:8.1f} ms (timed on {len(subset)} points, scaled) | speed-up "
        f"{naive_rigid_ms / rigid_ms:5.1f}x"
    )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    "points": n_points,
                    "candidates": len(pool),
                    "pool_ms": pool_ms,
                    "naive_pool_ms": naive_pool_ms,
                    "rigid_ms": rigid_ms,
                    "naive_rigid_ms": naive_rigid_ms,
                    "naive_rigid_points": len(subset),
                    "max_quality_diff": max_quality_diff,
                    "max_rotation_diff": max_rotation_diff,
                },
                f,
                indent=2,
            )


if __name__ == "__main__":
    main()
