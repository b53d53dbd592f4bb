"""A RealSense/ZED2-like depth-noise model, applied to a rendered depth image.

Rendered depth is exact; real stereo depth is not. The model reproduces the
effects that change what a grasp network sees:
  1. Gaussian depth noise whose sigma grows with depth, sigma(z) = a + b z^2
     (stereo error grows with z^2 because disparity ~ 1/z);
  2. quantisation, either of disparity (d = f B / z rounded to a sub-pixel step,
     so the depth step grows with z^2) or of depth with a fixed step;
  3. dropout of pixels next to depth or label edges (occlusion shadows, mixed
     pixels), each with a probability;
  4. random dropout of isolated pixels.
Dropped pixels read 0 m, as a RealSense reports "no data".

`DepthNoiseConfig` has only plain float/int/bool/str fields with defaults, so it
nests in a `pydrake.common.yaml.yaml_load_typed` scenario schema.
"""

# No `from __future__ import annotations`: Drake's yaml_load_typed reads the
# dataclass field types at run time and cannot resolve string annotations.
import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from aograsp_drake.perception.depth_to_cloud import (
    as_image,
    depth_with_invalid_as_nan,
    neighbor_views,
)

_QUANTIZATION_MODES = ("none", "disparity", "fixed")


@dataclass
class DepthNoiseConfig:
    """Depth-noise parameters. Defaults: roughly an Intel RealSense D435 at
    640 x 480 (50 mm baseline, ~2-4 mm noise at 1 m); `zed2()` gives a ZED2-like
    set (120 mm baseline)."""

    # Off unless a scenario asks for it, so clean renders stay the default.
    enabled: bool = False
    # sigma(z) = sigma_base_m + sigma_quadratic_per_m * z^2, in metres.
    sigma_base_m: float = 0.001
    sigma_quadratic_per_m: float = 0.0025
    # "none", "disparity" (stereo: depth step grows with z^2) or "fixed".
    quantization: str = "disparity"
    stereo_baseline_m: float = 0.05
    disparity_step_px: float = 0.125
    fixed_step_m: float = 0.001
    # Edge pixels: a label change, a valid/invalid change, or a relative depth
    # jump above edge_depth_jump_relative to a 4-neighbour; grown by
    # edge_width_px - 1 pixels.
    edge_dropout_probability: float = 0.5
    edge_width_px: int = 1
    edge_depth_jump_relative: float = 0.02
    random_dropout_probability: float = 0.005

    @staticmethod
    def realsense_d435() -> "DepthNoiseConfig":
        return DepthNoiseConfig(enabled=True)

    @staticmethod
    def zed2() -> "DepthNoiseConfig":
        return DepthNoiseConfig(
            enabled=True,
            sigma_base_m=0.001,
            sigma_quadratic_per_m=0.004,
            stereo_baseline_m=0.12,
            disparity_step_px=0.1,
            edge_dropout_probability=0.6,
            edge_width_px=2,
        )

    def validate(self) -> None:
        """Raises ValueError naming the first out-of-range field."""
        if self.quantization not in _QUANTIZATION_MODES:
            raise ValueError(
                f"DepthNoiseConfig.quantization must be one of {_QUANTIZATION_MODES},"
                f" got {self.quantization!r}"
            )
        for name in ("edge_dropout_probability", "random_dropout_probability"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"DepthNoiseConfig.{name} must be in [0, 1]")
        for name in (
            "sigma_base_m",
            "sigma_quadratic_per_m",
            "edge_width_px",
            "edge_depth_jump_relative",
        ):
            if getattr(self, name) < 0:
                raise ValueError(f"DepthNoiseConfig.{name} must be >= 0")
        for name in ("stereo_baseline_m", "disparity_step_px", "fixed_step_m"):
            if getattr(self, name) <= 0:
                raise ValueError(f"DepthNoiseConfig.{name} must be > 0")

    def sigma(self, depth_m: np.ndarray | float) -> np.ndarray:
        """Standard deviation (m) of the Gaussian depth noise at depth z."""
        z = np.asarray(depth_m, dtype=np.float64)
        return self.sigma_base_m + self.sigma_quadratic_per_m * z * z

    def margin_px(self) -> int:
        """How far (pixels) the noise of a pixel depends on its neighbours."""
        return int(self.edge_width_px) + 1

    def replace(self, **changes) -> "DepthNoiseConfig":
        return dataclasses.replace(self, **changes)


def depth_edge_mask(depth_nan: np.ndarray, label: np.ndarray, relative_jump: float) -> np.ndarray:
    """True where a 4-neighbour has another label, another validity, or a depth
    more than `relative_jump` times this pixel's depth away. Image borders are
    not edges."""
    valid = ~np.isnan(depth_nan)
    label_pad = np.pad(label, 1, mode="edge")
    valid_pad = np.pad(valid, 1, mode="edge")
    depth_pad = np.pad(depth_nan, 1, mode="edge")
    threshold = relative_jump * depth_nan
    edges = np.zeros(depth_nan.shape, dtype=bool)
    with np.errstate(invalid="ignore"):
        for label_nb, valid_nb, depth_nb in zip(
            neighbor_views(label_pad, 4),
            neighbor_views(valid_pad, 4),
            neighbor_views(depth_pad, 4),
        ):
            edges |= (label_nb != label) | (valid_nb != valid)
            edges |= np.abs(depth_nb - depth_nan) > threshold
    return edges


def apply_depth_noise(
    depth: np.ndarray,
    label: np.ndarray,
    config: DepthNoiseConfig,
    rng: np.random.Generator,
    focal_length_px: float,
) -> np.ndarray:
    """Returns a noisy float32 copy of `depth` (H x W metres).

    Invalid input pixels (NaN/inf/<= 0) are left as they are; dropped pixels
    become 0. The random draws have the image's shape whatever its content, so
    the result is a deterministic function of (depth, label, config, rng state).

    Args:
        focal_length_px: horizontal focal length, for disparity quantisation.
    """
    config.validate()
    depth = np.array(as_image(depth, "depth"), dtype=np.float32)
    if not config.enabled:
        return depth
    label = as_image(label, "label")
    depth_nan = depth_with_invalid_as_nan(depth)
    valid = ~np.isnan(depth_nan)
    z = np.where(valid, depth_nan, 0.0).astype(np.float64)

    # Edges come from the clean scene: shadows and mixed pixels sit at true edges.
    edges = depth_edge_mask(depth_nan, label, config.edge_depth_jump_relative)
    if config.edge_width_px > 1:
        edges = ndimage.binary_dilation(edges, iterations=config.edge_width_px - 1)

    noisy = z + rng.standard_normal(z.shape) * config.sigma(z)
    if config.quantization == "disparity":
        fb = focal_length_px * config.stereo_baseline_m
        with np.errstate(divide="ignore", invalid="ignore"):
            disparity = fb / noisy
            disparity = np.round(disparity / config.disparity_step_px)
            noisy = fb / (disparity * config.disparity_step_px)
        noisy[~np.isfinite(noisy)] = 0.0  # zero disparity: no depth
    elif config.quantization == "fixed":
        noisy = np.round(noisy / config.fixed_step_m) * config.fixed_step_m

    drop = rng.random(z.shape) < config.random_dropout_probability
    drop |= edges & (rng.random(z.shape) < config.edge_dropout_probability)
    drop |= noisy <= 0.0
    out = depth  # already a private copy
    out[valid] = noisy[valid].astype(np.float32)
    out[valid & drop] = 0.0
    return out
