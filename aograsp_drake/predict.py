"""Score your own cloud: `python -m aograsp_drake.predict CLOUD.ply|.npy --checkpoint PATH
[--top-k 10] --out result.npz [--png heatmap.png]`.

The cloud is a segmented object in the camera frame (x right, y down, z forward), metres, like
the authors' real clouds (~4096 points at ~1 m). A cloud of exactly 4096 points is scored as
is, in its order; any other size is resampled to 4096 for the network (farthest-point sampling
or repetition) and every input point gets the score of its nearest network point, so `points`
and `scores` in the output are always in the input's order: row i is input row i, and a row
with a NaN or infinite coordinate keeps its place with a NaN score. A cloud more than 10 units
across is refused as not in metres (`--any-scale` overrides). The output also holds the top-k
grasp proposals (TCP poses X_CG, scores, directions of motion in G). No pydrake here.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

from aograsp_drake.vocabulary import POLICIES, Policy

NETWORK_POINTS = 4096


class CloudError(ValueError):
    """The input cloud cannot be used; the message says why."""


# The network was trained on metre clouds of objects ~0.2-2 m across; far larger extents are
# almost always a unit mistake, whose scores come out ~0 everywhere yet still yield proposals.
MAX_EXTENT_M = 10.0


def load_cloud(path: Path) -> np.ndarray:
    """(N, 3) float64 points from a .npy ((N, 3) or (N, >=3) array) or a .ply file, every row
    kept (non-finite ones too: `predict` scores them NaN in place)."""
    if not path.is_file():
        raise CloudError(f"{path}: file not found")
    if path.suffix == ".npy":
        try:
            points = np.load(path, allow_pickle=False)
        except ValueError as e:
            # numpy's hint for these is to allow pickles: wrong for a file that is not a cloud.
            raise CloudError(
                f"{path}: not a .npy array of numbers (no .npy header, or Python objects)"
                if "pickle" in str(e)
                else f"{path}: not a readable .npy array: {e}"
            ) from None
        except (OSError, EOFError) as e:
            raise CloudError(f"{path}: not a readable .npy array: {e}") from None
    elif path.suffix == ".ply":
        import trimesh

        try:
            loaded = trimesh.load(path, process=False)
        except Exception as e:  # trimesh's parsers raise anything (IndexError, KeyError, ...) on garbage
            raise CloudError(f"{path}: not a readable .ply file ({type(e).__name__}: {e})") from None
        points = np.asarray(getattr(loaded, "vertices", np.zeros((0, 3))))
    else:
        raise CloudError(f"{path}: expected a .npy or .ply file")
    try:
        points = np.asarray(points, dtype=np.float64)
    except (TypeError, ValueError):
        raise CloudError(f"{path}: expected a numeric (N, 3) array, got dtype {points.dtype}") from None
    if points.ndim != 2 or points.shape[1] < 3:
        raise CloudError(f"{path}: expected an (N, 3) array of points, got shape {points.shape}")
    points = points[:, :3]
    finite = np.isfinite(points).all(axis=1)
    if finite.sum() < 32:
        raise CloudError(f"{path}: only {finite.sum()} finite points; a segmented object needs at least 32")
    return points


def check_scale(points_C: np.ndarray, where: str = "cloud") -> None:
    """Refuses a cloud whose extent is far outside the metre scale the network was trained on."""
    finite = points_C[np.isfinite(points_C).all(axis=1)]
    extent = float(np.max(finite.max(axis=0) - finite.min(axis=0)))
    if extent > MAX_EXTENT_M:
        unit, factor = ("millimetres", 1000) if extent > 100.0 else ("centimetres", 100)
        raise CloudError(
            f"{where}: the object is {extent:.4g} units across, far outside the metre scale the network "
            f"was trained on; looks like {unit}: divide by {factor} (--any-scale scores it anyway)"
        )


def predict(points_C: np.ndarray, scorer, top_k: int = 10) -> dict:
    """Scores (input order, NaN for non-finite rows) and proposals for one camera-frame cloud."""
    from scipy.spatial import cKDTree

    from aograsp_drake.grasping import propose_grasps
    from aograsp_drake.perception.downsample import downsample_to_count
    from aograsp_drake.perception.normals import estimate_normals

    finite = np.isfinite(points_C).all(axis=1)
    valid = points_C[finite]
    if len(valid) == NETWORK_POINTS:
        network_points = valid
        to_valid = np.arange(len(valid))
    else:
        network_points, _ = downsample_to_count(valid, NETWORK_POINTS)
        to_valid = cKDTree(network_points).query(valid)[1]
    normals = estimate_normals(network_points).astype(np.float64)
    network_scores = np.asarray(scorer.score_points(network_points, normals, np.random.default_rng(0)))
    proposals = propose_grasps(network_points, normals, network_scores, top_k=top_k)
    # Row i of the output is row i of the input: a non-finite point has no score, not no row.
    scores = np.full(len(points_C), np.nan, dtype=np.float32)
    scores[finite] = network_scores[to_valid]
    return {
        "points": points_C.astype(np.float32),
        "scores": scores,
        "proposal_X_CG": np.array([p.X_CG for p in proposals]).reshape(-1, 4, 4),
        "proposal_scores": np.array([p.score for p in proposals], dtype=np.float32),
        "proposal_direction_of_motion_G": np.array([p.direction_of_motion_G for p in proposals]).reshape(
            -1, 3
        ),
    }


def save_heatmap_png(points_C: np.ndarray, scores: np.ndarray, proposal_X_CG: np.ndarray, path: Path) -> None:
    """The cloud as the camera sees it (x right, y down), coloured by score; proposals as crosses."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(6, 5))
    keep = np.isfinite(scores)  # non-finite rows have no place in the picture
    points_C, scores = points_C[keep], scores[keep]
    order = np.argsort(scores)  # hot points drawn last, on top
    u, v = points_C[order, 0] / points_C[order, 2], points_C[order, 1] / points_C[order, 2]
    image = axes.scatter(u, v, c=scores[order], cmap="jet", vmin=0.0, vmax=1.0, s=3)
    if len(proposal_X_CG):
        p = proposal_X_CG[:, :3, 3]
        axes.scatter(p[:, 0] / p[:, 2], p[:, 1] / p[:, 2], marker="x", c="k", s=60, label="top-k grasps")
        axes.legend(loc="lower right")
    axes.invert_yaxis()
    axes.set_aspect("equal")
    axes.set_xlabel("x / z")
    axes.set_ylabel("y / z (down)")
    figure.colorbar(image, label="grasp score")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=120)
    plt.close(figure)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m aograsp_drake.predict", description=__doc__.splitlines()[0]
    )
    parser.add_argument("cloud", type=Path, help=".ply or .npy camera-frame cloud")
    parser.add_argument("--checkpoint", help="point-score checkpoint (default: the shipped weights)")
    parser.add_argument("--policy", default=Policy.AOGRASP.value, choices=POLICIES)
    parser.add_argument("--top-k", type=int, default=10, help="proposals to keep (at least 1)")
    parser.add_argument("--out", type=Path, required=True, help="output .npz")
    parser.add_argument("--png", type=Path, help="also draw the heatmap here")
    parser.add_argument(
        "--any-scale",
        action="store_true",
        help=f"score a cloud more than {MAX_EXTENT_M:g} units across (refused by default: not metres)",
    )
    args = parser.parse_args(argv)
    from aograsp_drake.atomic_io import OutputPathError, check_writable

    try:
        if args.top_k < 1:
            raise CloudError(f"--top-k: must be at least 1, got {args.top_k}")
        # Before the scoring, whose result a bad path would lose.
        check_writable(args.out, "--out")
        if args.png:
            check_writable(args.png, "--png")
        points = load_cloud(args.cloud)
        if not args.any_scale:
            check_scale(points, str(args.cloud))
        from aograsp_drake.grasping import make_policy_scorer

        scorer = make_policy_scorer(args.policy, args.checkpoint)
    except (CloudError, OutputPathError, ValueError) as e:  # CheckpointError is a ValueError
        print(f"error: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    result = predict(points, scorer, top_k=args.top_k)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_name(args.out.name + ".tmp.npz")
    np.savez_compressed(tmp, **result)
    tmp.replace(args.out)
    if args.png:
        save_heatmap_png(result["points"], result["scores"], result["proposal_X_CG"], args.png)
    skipped = int(np.isnan(result["scores"]).sum())
    note = f" ({skipped} non-finite rows scored NaN)" if skipped else ""
    print(f"scored {len(points)} points{note}; {len(result['proposal_scores'])} proposals -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
