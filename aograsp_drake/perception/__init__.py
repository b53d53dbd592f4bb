"""Perception front end: depth + label images -> the target's segmented point cloud.

Pure numpy/scipy (no pydrake), so it runs on real-camera data and in worker
processes as well as behind the Drake LeafSystem in
`aograsp_drake.systems.segmented_cloud_extractor`.
"""

from aograsp_drake.perception.depth_to_cloud import (
    DepthCloud,
    PinholeIntrinsics,
    depth_to_cloud,
    flying_pixel_mask,
    target_label_mask,
)
from aograsp_drake.perception.downsample import (
    downsample_to_count,
    farthest_point_indices,
)
from aograsp_drake.perception.noise import DepthNoiseConfig, apply_depth_noise
from aograsp_drake.perception.normals import estimate_normals
from aograsp_drake.perception.occupancy import merge_voxels, occupied_voxels
from aograsp_drake.perception.segmented_cloud import (
    SegmentedCloud,
    extract_segmented_cloud,
)

__all__ = [
    "DepthCloud",
    "DepthNoiseConfig",
    "PinholeIntrinsics",
    "SegmentedCloud",
    "apply_depth_noise",
    "depth_to_cloud",
    "downsample_to_count",
    "estimate_normals",
    "extract_segmented_cloud",
    "farthest_point_indices",
    "flying_pixel_mask",
    "merge_voxels",
    "occupied_voxels",
    "target_label_mask",
]
