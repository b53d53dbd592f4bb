"""ObstacleVoxelizer: RgbdSensor depth + label images -> occupied voxels of everything but the robot.

The planner's view of the scene: every valid depth pixel whose label is not one of the robot's
bodies (the object, its support, anything else in view) is back-projected
(`perception.depth_to_cloud`, flying pixels dropped) and voxelised with the occupied depth
behind it along its camera ray (`perception.occupied_voxels`). Camera-pose convention as in
`SegmentedCloudExtractor`: `camera_pose` takes X_WB, the sensor body's pose
(`RgbdSensor.body_pose_in_world`), and `X_BC` is the depth camera's pose in that body.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem, ValueProducer
from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I

from aograsp_drake.perception import PinholeIntrinsics, depth_to_cloud, occupied_voxels
from aograsp_drake.perception.depth_to_cloud import as_image

# depth_to_cloud keeps pixels of given labels; these two mark "not the robot" and "the robot".
_SCENE, _ROBOT = 1, 0


class ObstacleVoxelizer(LeafSystem):
    """Occupied voxels (world frame) of the non-robot pixels of one depth image.

    Input ports:
        depth_image: AbstractValue[ImageDepth32F], metres.
        label_image: AbstractValue[ImageLabel16I], Drake body indices.
        camera_pose: AbstractValue[RigidTransform], X_WB; identity when left unconnected.
    Output ports:
        voxels_W: AbstractValue[np.ndarray] (M, 3), voxel centres on the world-origin grid of
            `voxel_size`, computed once per change of the inputs (a cache entry).
    Every `pixel_stride`-th pixel in each direction is used: at 1.5 cm voxels and 1-2 m range
    neighbouring pixels of a 640 x 480 image fall in the same voxel anyway.
    """

    def __init__(
        self,
        camera_info: CameraInfo,
        robot_labels: list[int],
        voxel_size: float = 0.015,
        occupied_depth: float = 0.05,
        min_z: float = 0.01,
        pixel_stride: int = 2,
        X_BC: RigidTransform | None = None,
    ):
        LeafSystem.__init__(self)
        if int(pixel_stride) < 1:
            raise ValueError(f"pixel_stride must be >= 1, got {pixel_stride}")
        if not voxel_size > 0:
            raise ValueError(f"voxel_size must be positive, got {voxel_size}")
        if not occupied_depth >= 0:
            raise ValueError(f"occupied_depth must be >= 0, got {occupied_depth}")
        self._width = camera_info.width()
        self._height = camera_info.height()
        self._stride = int(pixel_stride)
        s = float(self._stride)
        # Pixel (u', v') of the strided image is pixel (s u', s v') of the full one.
        self._intrinsics = PinholeIntrinsics(
            fx=camera_info.focal_x() / s,
            fy=camera_info.focal_y() / s,
            cx=camera_info.center_x() / s,
            cy=camera_info.center_y() / s,
        )
        self._robot_labels = np.unique(np.asarray([int(v) for v in robot_labels], dtype=np.int64))
        self._voxel_size = float(voxel_size)
        self._occupied_depth = float(occupied_depth)
        self._min_z = float(min_z)
        self._X_BC = RigidTransform() if X_BC is None else RigidTransform(X_BC)

        self._depth_port = self.DeclareAbstractInputPort("depth_image", AbstractValue.Make(ImageDepth32F()))
        self._label_port = self.DeclareAbstractInputPort("label_image", AbstractValue.Make(ImageLabel16I()))
        self._camera_pose_port = self.DeclareAbstractInputPort(
            "camera_pose", AbstractValue.Make(RigidTransform())
        )
        self._voxels_cache = self.DeclareCacheEntry(
            description="obstacle voxels",
            value_producer=ValueProducer(
                allocate=lambda: AbstractValue.Make(np.zeros((0, 3))),
                calc=self._calc_voxels,
            ),
            prerequisites_of_calc={self.all_input_ports_ticket()},
        )
        self.DeclareAbstractOutputPort(
            "voxels_W",
            lambda: AbstractValue.Make(np.zeros((0, 3))),
            lambda context, output: output.set_value(self._voxels_cache.Eval(context)),
            prerequisites_of_calc={self._voxels_cache.ticket()},
        )

    @property
    def voxel_size(self) -> float:
        return self._voxel_size

    @staticmethod
    def FromRgbdSensor(sensor, robot_labels: list[int], **kwargs) -> ObstacleVoxelizer:
        """A voxelizer for `sensor` (a pydrake RgbdSensor): depth intrinsics and X_BD from its
        default depth camera. Raises if the label image (rendered by its color camera) is not
        pixel-aligned with the depth image."""
        depth_core = sensor.default_depth_render_camera().core()
        color_core = sensor.default_color_render_camera().core()
        depth_info, label_info = depth_core.intrinsics(), color_core.intrinsics()
        if (
            not depth_core.sensor_pose_in_camera_body().IsNearlyEqualTo(
                color_core.sensor_pose_in_camera_body(), 1e-9
            )
            or not np.allclose(depth_info.intrinsic_matrix(), label_info.intrinsic_matrix())
            or (depth_info.width(), depth_info.height()) != (label_info.width(), label_info.height())
        ):
            raise ValueError(
                "ObstacleVoxelizer needs pixel-aligned depth and label images: the sensor's"
                " color camera (labels) and depth camera differ in pose or intrinsics"
            )
        return ObstacleVoxelizer(
            depth_info, robot_labels, X_BC=depth_core.sensor_pose_in_camera_body(), **kwargs
        )

    def _X_WC(self, context) -> RigidTransform:
        if self._camera_pose_port.HasValue(context):
            return self._camera_pose_port.Eval(context).multiply(self._X_BC)
        return RigidTransform(self._X_BC)

    def _calc_voxels(self, context, abstract_value) -> None:
        depth = as_image(np.asarray(self._depth_port.Eval(context).data), "depth_image")
        label = as_image(np.asarray(self._label_port.Eval(context).data), "label_image")
        for name, image in (("depth_image", depth), ("label_image", label)):
            if image.shape != (self._height, self._width):
                raise ValueError(
                    f"{name} is {image.shape[1]}x{image.shape[0]}, but the camera"
                    f" info says {self._width}x{self._height}"
                )
        depth = depth[:: self._stride, :: self._stride]
        label = label[:: self._stride, :: self._stride]
        scene = np.where(np.isin(label, self._robot_labels), _ROBOT, _SCENE)
        cloud = depth_to_cloud(depth, scene, self._intrinsics, [_SCENE])
        X_WC = self._X_WC(context)
        points_W = cloud.points_C.astype(float) @ X_WC.rotation().matrix().T + X_WC.translation()
        abstract_value.set_value(
            occupied_voxels(points_W, X_WC.translation(), self._voxel_size, self._occupied_depth, self._min_z)
        )
