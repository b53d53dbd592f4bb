"""Depth + label image -> the target's fixed-size segmented cloud with normals."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from aograsp_drake.perception.depth_to_cloud import (
    PinholeIntrinsics,
    as_image,
    depth_to_cloud,
    mask_window,
    target_label_mask,
)
from aograsp_drake.perception.downsample import downsample_to_count
from aograsp_drake.perception.noise import DepthNoiseConfig, apply_depth_noise
from aograsp_drake.perception.normals import estimate_normals


@dataclass
class SegmentedCloud:
    """The target's cloud, camera frame C and world frame W.

    Attributes:
        points_C, normals_C, points_W, normals_W: (N, 3) float32; N is
            num_points, or 0 when the segmentation was empty or too small.
        pixel_uv: (N, 2) int32 source pixel (column u, row v) of each point.
        num_target_pixels: pixels carrying a target label.
        num_valid_pixels: target pixels with valid depth that survived the
            flying-pixel filter (the cloud size before resampling).
        warning: why the cloud is empty, else None.
    """

    points_C: np.ndarray
    normals_C: np.ndarray
    points_W: np.ndarray
    normals_W: np.ndarray
    pixel_uv: np.ndarray
    num_target_pixels: int
    num_valid_pixels: int
    warning: str | None = None

    @staticmethod
    def empty(warning: str, num_target_pixels: int = 0, num_valid_pixels: int = 0) -> SegmentedCloud:
        no_points = np.zeros((0, 3), dtype=np.float32)
        return SegmentedCloud(
            points_C=no_points,
            normals_C=no_points.copy(),
            points_W=no_points.copy(),
            normals_W=no_points.copy(),
            pixel_uv=np.zeros((0, 2), dtype=np.int32),
            num_target_pixels=num_target_pixels,
            num_valid_pixels=num_valid_pixels,
            warning=warning,
        )

    @property
    def size(self) -> int:
        return int(self.points_C.shape[0])

    @property
    def is_empty(self) -> bool:
        return self.size == 0


def _as_pose_matrix(X_WC: np.ndarray) -> np.ndarray:
    X_WC = np.asarray(X_WC, dtype=np.float64)
    if X_WC.shape != (4, 4):
        raise ValueError(f"X_WC must be a 4x4 homogeneous matrix, got {X_WC.shape}")
    return X_WC


def extract_segmented_cloud(
    depth: np.ndarray,
    label: np.ndarray,
    intrinsics: PinholeIntrinsics,
    target_labels: Iterable[int],
    X_WC: np.ndarray,
    num_points: int = 4096,
    noise: DepthNoiseConfig | None = None,
    rng: np.random.Generator | None = None,
    *,
    min_points: int = 32,
    min_depth: float = 0.0,
    max_depth: float = 10.0,
    flying_pixel_threshold: float | None = 0.03,
    flying_pixel_connectivity: int = 8,
    num_normal_neighbors: int = 30,
) -> SegmentedCloud:
    """The target's cloud: exactly `num_points` points with normals, or an empty
    cloud plus a warning when fewer than `min_points` valid target pixels exist.
    Never raises for empty or tiny segmentations (only for malformed inputs).

    Steps: target mask -> crop to its bounding box (+ margin) -> optional depth
    noise -> validity + flying-pixel filter -> back-projection -> FPS or
    repetition to num_points -> PCA normals on the resampled unique points ->
    world frame.

    Args:
        depth: H x W (or H x W x 1) float z-depth in metres.
        label: H x W int16 label image (Drake body indices).
        intrinsics: pinhole intrinsics of the depth image.
        target_labels: labels of the target object's bodies.
        X_WC: 4 x 4 pose of the camera optical frame C in world W.
        noise: depth-noise model; None or enabled=False means clean depth.
        rng: draws the noise and the up-sampling repeats; None means
            np.random.default_rng(0), so results are reproducible by default.
        num_normal_neighbors: k of the k-NN normal fit, among the resampled points
            (FPS spreads them evenly, so k sets a support radius of roughly
            sqrt(k / pi) point spacings, ~3 cm on a 0.6 x 0.8 m cabinet front).
            Measured on a noisy (RealSense-like) plane at 1 m: median normal
            error 8 deg at k = 20, 3.3 deg at k = 40; fitting to the dense cloud
            instead needed k = 256 (10x the time) for 2 deg.
    """
    X_WC = _as_pose_matrix(X_WC)
    depth = as_image(depth, "depth")
    label = as_image(label, "label")
    if depth.shape != label.shape:
        raise ValueError(f"depth {depth.shape} and label {label.shape} differ in size")
    target_labels = [int(value) for value in target_labels]
    if rng is None:
        rng = np.random.default_rng(0)

    mask = target_label_mask(label, target_labels)
    noise_enabled = noise is not None and noise.enabled
    margin = (noise.margin_px() if noise_enabled else 0) + 1
    window = mask_window(mask, margin)
    if window is None:
        return SegmentedCloud.empty(f"no pixels carry the target labels {sorted(set(target_labels))}")
    rows, cols = window
    depth_window = depth[window]
    label_window = label[window]
    if noise_enabled:
        depth_window = apply_depth_noise(
            depth_window, label_window, noise, rng, focal_length_px=intrinsics.fx
        )
    cloud = depth_to_cloud(
        depth_window,
        label_window,
        intrinsics.cropped(cols.start, rows.start),
        target_labels,
        min_depth=min_depth,
        max_depth=max_depth,
        flying_pixel_threshold=flying_pixel_threshold,
        flying_pixel_connectivity=flying_pixel_connectivity,
    )
    if cloud.num_valid_pixels < min_points:
        return SegmentedCloud.empty(
            f"only {cloud.num_valid_pixels} valid points of "
            f"{cloud.num_target_pixels} target pixels (< min_points={min_points})",
            num_target_pixels=cloud.num_target_pixels,
            num_valid_pixels=cloud.num_valid_pixels,
        )
    pixel_uv = cloud.pixel_uv + np.array([cols.start, rows.start], dtype=np.int32)

    points_C, indices = downsample_to_count(cloud.points_C, num_points, rng)
    # Fit normals on the unique resampled points: with repetition, duplicates
    # would only shrink each neighbourhood.
    unique_indices, inverse = np.unique(indices, return_inverse=True)
    normals_C = estimate_normals(cloud.points_C[unique_indices], num_normal_neighbors)[inverse]

    R_WC = X_WC[:3, :3]
    p_WC = X_WC[:3, 3]
    points_W = (points_C.astype(np.float64) @ R_WC.T + p_WC).astype(np.float32)
    normals_W = (normals_C.astype(np.float64) @ R_WC.T).astype(np.float32)
    return SegmentedCloud(
        points_C=np.ascontiguousarray(points_C, dtype=np.float32),
        normals_C=np.ascontiguousarray(normals_C, dtype=np.float32),
        points_W=points_W,
        normals_W=normals_W,
        pixel_uv=pixel_uv[indices],
        num_target_pixels=cloud.num_target_pixels,
        num_valid_pixels=cloud.num_valid_pixels,
        warning=None,
    )
