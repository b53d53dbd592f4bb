"""Back-projection of a segmented depth image into camera-frame points.

Frames follow Drake's `RgbdSensor`: camera frame C has x right, y down, z
forward; pixel (u, v) is column u, row v, so `depth[v, u]`, and its centre lies
at integer coordinates (Drake's default principal point is (W - 1) / 2,
(H - 1) / 2). Depth is z-depth (distance along z_C), in metres.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np

# 4- and 8-neighbourhood offsets (dv, du). Only half of each neighbourhood is
# needed when a comparison is symmetric, but the full set keeps the code plain
# and costs only a few milliseconds on a cropped window.
_OFFSETS_4 = ((-1, 0), (1, 0), (0, -1), (0, 1))
_OFFSETS_8 = _OFFSETS_4 + ((-1, -1), (-1, 1), (1, -1), (1, 1))


@dataclass(frozen=True)
class PinholeIntrinsics:
    """Pinhole intrinsics in pixels (no distortion, as Drake renders)."""

    fx: float
    fy: float
    cx: float
    cy: float

    @staticmethod
    def from_matrix(K: np.ndarray) -> PinholeIntrinsics:
        """From a 3x3 intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]."""
        K = np.asarray(K, dtype=float)
        if K.shape != (3, 3):
            raise ValueError(f"intrinsic matrix must be 3x3, got {K.shape}")
        return PinholeIntrinsics(fx=float(K[0, 0]), fy=float(K[1, 1]), cx=float(K[0, 2]), cy=float(K[1, 2]))

    def cropped(self, u0: int, v0: int) -> PinholeIntrinsics:
        """Intrinsics of the sub-image whose top-left pixel is (u0, v0)."""
        return PinholeIntrinsics(self.fx, self.fy, self.cx - u0, self.cy - v0)


@dataclass
class DepthCloud:
    """Result of `depth_to_cloud`.

    Attributes:
        points_C: (N, 3) float32 camera-frame points of the kept target pixels.
        pixel_uv: (N, 2) int32 pixel coordinates (column u, row v) of each point.
        num_target_pixels: pixels whose label is a target label.
        num_valid_pixels: target pixels kept (valid depth, not flying) = N.
    """

    points_C: np.ndarray
    pixel_uv: np.ndarray
    num_target_pixels: int
    num_valid_pixels: int


def as_image(array: np.ndarray, name: str) -> np.ndarray:
    """Accepts H x W or Drake's H x W x 1 image arrays; returns H x W."""
    array = np.asarray(array)
    if array.ndim == 3 and array.shape[2] == 1:
        array = array[:, :, 0]
    if array.ndim != 2:
        raise ValueError(f"{name} must be H x W (or H x W x 1), got {array.shape}")
    return array


def target_label_mask(label: np.ndarray, target_labels: Iterable[int]) -> np.ndarray:
    """True where the label is one of `target_labels` (Drake body indices)."""
    label = as_image(label, "label")
    targets = np.unique(np.asarray(list(target_labels), dtype=np.int64))
    if targets.size == 0:
        return np.zeros(label.shape, dtype=bool)
    if targets.size == 1:
        return label == targets[0]
    return np.isin(label, targets)


def depth_with_invalid_as_nan(
    depth: np.ndarray, min_depth: float = 0.0, max_depth: float = np.inf
) -> np.ndarray:
    """float32 copy of `depth` with NaN/inf/<= min_depth/> max_depth set to NaN.

    One sentinel (NaN) lets every later comparison drop invalid pixels for free:
    any comparison with NaN is False.
    """
    depth = np.array(as_image(depth, "depth"), dtype=np.float32)
    with np.errstate(invalid="ignore"):
        # Comparisons with NaN are False, so NaN lands in `invalid` too.
        invalid = ~((depth > min_depth) & (depth <= max_depth) & np.isfinite(depth))
    depth[invalid] = np.nan
    return depth


def neighbor_views(padded: np.ndarray, connectivity: int) -> Iterator[np.ndarray]:
    """Yields, for each neighbour offset, the H x W view of a 1-pixel-padded image
    such that view[v, u] is the neighbour of pixel (u, v)."""
    if connectivity not in (4, 8):
        raise ValueError(f"connectivity must be 4 or 8, got {connectivity}")
    height, width = padded.shape[0] - 2, padded.shape[1] - 2
    for dv, du in _OFFSETS_4 if connectivity == 4 else _OFFSETS_8:
        yield padded[1 + dv : 1 + dv + height, 1 + du : 1 + du + width]


def flying_pixel_mask(
    depth_nan: np.ndarray, relative_threshold: float = 0.03, connectivity: int = 8
) -> np.ndarray:
    """True for pixels whose depth differs from a valid 4/8-neighbour by more than
    `relative_threshold` times their own depth.

    `depth_nan` has NaN for invalid pixels (see `depth_with_invalid_as_nan`);
    invalid neighbours are ignored, so a surface against empty background
    (inf/NaN) keeps its rim, while both sides of a jump between two surfaces
    lose one pixel (where a real sensor's mixed "flying" pixels lie).
    """
    depth_nan = as_image(depth_nan, "depth")
    padded = np.pad(depth_nan, 1, mode="constant", constant_values=np.nan)
    threshold = relative_threshold * depth_nan
    flying = np.zeros(depth_nan.shape, dtype=bool)
    with np.errstate(invalid="ignore"):
        for neighbor in neighbor_views(padded, connectivity):
            flying |= np.abs(depth_nan - neighbor) > threshold
    return flying


def mask_window(mask: np.ndarray, margin: int) -> tuple[slice, slice] | None:
    """(rows, cols) slices of the mask's bounding box grown by `margin` pixels and
    clipped to the image, or None for an empty mask. Cropping first makes the
    per-pixel work proportional to the object, not to the image."""
    rows = np.flatnonzero(mask.any(axis=1))
    if rows.size == 0:
        return None
    cols = np.flatnonzero(mask.any(axis=0))
    height, width = mask.shape
    return (
        slice(max(rows[0] - margin, 0), min(rows[-1] + 1 + margin, height)),
        slice(max(cols[0] - margin, 0), min(cols[-1] + 1 + margin, width)),
    )


def depth_to_cloud(
    depth: np.ndarray,
    label: np.ndarray,
    intrinsics: PinholeIntrinsics,
    target_labels: Iterable[int],
    *,
    min_depth: float = 0.0,
    max_depth: float = 10.0,
    flying_pixel_threshold: float | None = 0.03,
    flying_pixel_connectivity: int = 8,
) -> DepthCloud:
    """Back-projects the target pixels of a depth image into camera-frame points.

    Args:
        depth: H x W (or H x W x 1) z-depth in metres; NaN, inf, values
            <= min_depth and > max_depth are invalid.
        label: H x W int label image; target pixels have a label in target_labels.
        intrinsics: pinhole intrinsics of the depth image.
        target_labels: label values of the target (its Drake body indices).
        flying_pixel_threshold: relative depth jump that marks a flying pixel
            (see `flying_pixel_mask`); None disables the filter.
    """
    depth = as_image(depth, "depth")
    label = as_image(label, "label")
    if depth.shape != label.shape:
        raise ValueError(f"depth {depth.shape} and label {label.shape} differ in size")
    mask = target_label_mask(label, target_labels)
    num_target_pixels = int(np.count_nonzero(mask))
    window = mask_window(mask, margin=1)  # 1 px so the filter sees the neighbours
    if window is None:
        return DepthCloud(np.zeros((0, 3), np.float32), np.zeros((0, 2), np.int32), 0, 0)
    rows, cols = window
    depth_win = depth_with_invalid_as_nan(depth[window], min_depth, max_depth)
    keep = mask[window] & ~np.isnan(depth_win)
    if flying_pixel_threshold is not None:
        keep &= ~flying_pixel_mask(depth_win, flying_pixel_threshold, flying_pixel_connectivity)
    v_local, u_local = np.nonzero(keep)
    z = depth_win[v_local, u_local]
    u = (u_local + cols.start).astype(np.int32)
    v = (v_local + rows.start).astype(np.int32)
    points_C = np.empty((z.size, 3), dtype=np.float32)
    points_C[:, 0] = (u - np.float32(intrinsics.cx)) * z / np.float32(intrinsics.fx)
    points_C[:, 1] = (v - np.float32(intrinsics.cy)) * z / np.float32(intrinsics.fy)
    points_C[:, 2] = z
    return DepthCloud(
        points_C=points_C,
        pixel_uv=np.stack([u, v], axis=1),
        num_target_pixels=num_target_pixels,
        num_valid_pixels=int(z.size),
    )
