"""Speed of the segmented-cloud extractor on a 640 x 480 image, ~30 % target mask.

Times (median of --repeats runs, milliseconds, this machine, one thread):
  - extract_segmented_cloud end to end, clean and with RealSense-like noise;
  - the SegmentedCloudExtractor LeafSystem (FixValue of new images + Eval of
    both clouds), clean and noisy;
  - the stages: noise, back-projection (mask, crop, validity, pinhole),
    flying-pixel filter, FPS to 4096, normals;
  - a NAIVE BASELINE for the normal stage, measured in the same run: a
    per-point Python loop (cKDTree.query + np.cov + np.linalg.eigh per point)
    on a subsample, scaled linearly to 4096 points, against the vectorised
    estimate_normals on the same cloud.

Run: .venv/bin/python benchmarks/cloud_extraction_speed.py [--repeats 7] [--json out.json]
"""

import argparse
import json
import platform

import numpy as np
from _timing import median_ms
from scipy.spatial import cKDTree

from aograsp_drake.perception import (
    DepthNoiseConfig,
    PinholeIntrinsics,
    apply_depth_noise,
    depth_to_cloud,
    estimate_normals,
    extract_segmented_cloud,
    farthest_point_indices,
    flying_pixel_mask,
)
from aograsp_drake.perception.depth_to_cloud import depth_with_invalid_as_nan, mask_window

WIDTH, HEIGHT = 640, 480
TARGET, OTHER = 5, 2
NUM_POINTS = 4096
NUM_NORMAL_NEIGHBORS = 30


def make_scene():
    """A curved cabinet-like front (a shallow cylinder bulging toward the camera)
    with a recessed rectangle, covering ~30 % of the image, in front of a wall."""
    fov_y = np.pi / 4
    fy = HEIGHT / 2 / np.tan(fov_y / 2)
    intrinsics = PinholeIntrinsics(fy, fy, (WIDTH - 1) / 2, (HEIGHT - 1) / 2)
    v, u = np.mgrid[0:HEIGHT, 0:WIDTH]
    depth = np.full((HEIGHT, WIDTH), 2.5, dtype=np.float32)  # wall
    label = np.full((HEIGHT, WIDTH), OTHER, dtype=np.int16)
    rows, cols = slice(110, 370), slice(130, 510)  # 260 x 380 = 98.8k px = 32 %
    front = 1.0 - 0.05 * np.cos((u - 320) / 380 * np.pi)  # bulge of 5 cm
    front[200:280, 250:390] += 0.02  # a recessed panel
    depth[rows, cols] = front[rows, cols]
    label[rows, cols] = TARGET
    return depth, label, intrinsics


def naive_normals(points, queries, k):
    """Baseline: one kd-tree query, covariance and eigh per point, in Python."""
    tree = cKDTree(points)
    normals = np.empty_like(queries)
    for i, query in enumerate(queries):
        _, neighbors = tree.query(query, k=k)
        eigenvalues, eigenvectors = np.linalg.eigh(np.cov(points[neighbors].T))
        normal = eigenvectors[:, 0]
        normals[i] = normal if normal @ query < 0 else -normal
    return normals


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--naive-subsample", type=int, default=512)
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    repeats = args.repeats

    depth, label, intrinsics = make_scene()
    mask = label == TARGET
    noise = DepthNoiseConfig.realsense_d435()
    X_WC = np.eye(4)
    results = {"mask_fraction": float(mask.mean()), "image": f"{WIDTH}x{HEIGHT}"}

    results["extract_clean_ms"] = median_ms(
        lambda: extract_segmented_cloud(depth, label, intrinsics, [TARGET], X_WC), repeats
    )
    results["extract_noisy_ms"] = median_ms(
        lambda: extract_segmented_cloud(
            depth,
            label,
            intrinsics,
            [TARGET],
            X_WC,
            noise=noise,
            rng=np.random.default_rng(0),
        ),
        repeats,
    )

    # LeafSystem: new image values each time so that the cache must recompute.
    from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I

    from aograsp_drake.systems.segmented_cloud_extractor import SegmentedCloudExtractor

    camera_info = CameraInfo(WIDTH, HEIGHT, np.pi / 4)
    depth_image, label_image = ImageDepth32F(WIDTH, HEIGHT), ImageLabel16I(WIDTH, HEIGHT)
    depth_image.mutable_data[:, :, 0] = depth
    label_image.mutable_data[:, :, 0] = label
    for name, config in (("system_clean_ms", None), ("system_noisy_ms", noise)):
        system = SegmentedCloudExtractor(camera_info, [TARGET], noise=config)
        context = system.CreateDefaultContext()
        system.GetInputPort("label_image").FixValue(context, label_image)

        def evaluate_system(system=system, context=context):
            system.GetInputPort("depth_image").FixValue(context, depth_image)
            system.GetOutputPort("point_cloud_C").Eval(context)
            system.GetOutputPort("point_cloud_W").Eval(context)

        results[name] = median_ms(evaluate_system, repeats)

    # Stages, on the same data as extract_segmented_cloud sees them.
    window = mask_window(mask, margin=noise.margin_px() + 1)
    depth_window, label_window = depth[window], label[window]
    results["stage_noise_ms"] = median_ms(
        lambda: apply_depth_noise(depth_window, label_window, noise, np.random.default_rng(0), intrinsics.fx),
        repeats,
    )
    results["stage_back_projection_ms"] = median_ms(
        lambda: depth_to_cloud(depth, label, intrinsics, [TARGET], flying_pixel_threshold=None),
        repeats,
    )
    depth_nan = depth_with_invalid_as_nan(depth[mask_window(mask, 1)])
    results["stage_flying_pixel_filter_ms"] = median_ms(
        lambda: flying_pixel_mask(depth_nan, 0.03, 8), repeats
    )
    cloud = depth_to_cloud(depth, label, intrinsics, [TARGET]).points_C
    results["num_valid_points"] = int(cloud.shape[0])
    results["stage_fps_ms"] = median_ms(lambda: farthest_point_indices(cloud, NUM_POINTS), repeats)
    sampled = cloud[farthest_point_indices(cloud, NUM_POINTS)]
    results["stage_normals_ms"] = median_ms(lambda: estimate_normals(sampled, NUM_NORMAL_NEIGHBORS), repeats)

    # Naive baseline (per-point Python loop) on a subsample, scaled to 4096.
    subsample = sampled[:: NUM_POINTS // args.naive_subsample]
    naive_ms = median_ms(
        lambda: naive_normals(sampled, subsample, NUM_NORMAL_NEIGHBORS), max(3, repeats // 2)
    )
    naive = naive_normals(sampled, subsample, NUM_NORMAL_NEIGHBORS)
    ours = estimate_normals(sampled, NUM_NORMAL_NEIGHBORS)[:: NUM_POINTS // args.naive_subsample]
    assert np.allclose(np.abs(np.einsum("ij,ij->i", naive, ours)), 1.0, atol=1e-4)
    results["naive_normals_subsample"] = int(subsample.shape[0])
    results["naive_normals_4096_extrapolated_ms"] = naive_ms * NUM_POINTS / subsample.shape[0]
    results["normals_speedup_vs_naive"] = (
        results["naive_normals_4096_extrapolated_ms"] / results["stage_normals_ms"]
    )
    results["machine"] = f"{platform.processor() or platform.machine()}, python {platform.python_version()}"

    print(
        f"image {WIDTH}x{HEIGHT}, target mask {100 * results['mask_fraction']:.1f} %,"
        f" {results['num_valid_points']} valid points -> {NUM_POINTS}; median of {repeats}"
    )
    for key, value in results.items():
        if key.endswith("_ms"):
            print(f"  {key[:-3]:<40s} {value:8.1f} ms")
    print(
        f"  naive per-point-loop normals measured on {results['naive_normals_subsample']}"
        f" points, scaled to {NUM_POINTS}: speed-up of estimate_normals"
        f" x{results['normals_speedup_vs_naive']:.1f}"
    )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
