"""SegmentedCloudExtractor: RgbdSensor depth + label images -> the target's cloud.

Camera-pose convention (checked in Drake 1.51.1): `RgbdSensor`'s
`body_pose_in_world` output is X_WB, the pose of the sensor *body* B, while the
depth image is rendered from the depth camera frame D at X_WD = X_WB * X_BD,
with X_BD = `sensor.default_depth_render_camera().core()
.sensor_pose_in_camera_body()` (`CameraConfig.X_BD`; the label image comes
from the color camera at `CameraConfig.X_BC`). The `camera_pose` input of this
system therefore takes X_WB, wired straight from `body_pose_in_world`, and the
constructor's `X_BC` argument is the depth camera's pose in the body (identity
by default, as in `CameraConfig`). `FromRgbdSensor` reads intrinsics and X_BD
from a sensor and checks that its label and depth images are pixel-aligned.
The points of `point_cloud_C` are in the depth camera's optical frame (x right,
y down, z forward), the frame the AO-Grasp network takes.
"""

from __future__ import annotations

import logging

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.perception import BaseField, Fields, PointCloud
from pydrake.systems.framework import LeafSystem, ValueProducer
from pydrake.systems.sensors import CameraInfo, ImageDepth32F, ImageLabel16I

from aograsp_drake.perception import (
    DepthNoiseConfig,
    PinholeIntrinsics,
    SegmentedCloud,
    extract_segmented_cloud,
)

_logger = logging.getLogger(__name__)


def _intrinsics_from_camera_info(camera_info: CameraInfo) -> PinholeIntrinsics:
    return PinholeIntrinsics(
        fx=camera_info.focal_x(),
        fy=camera_info.focal_y(),
        cx=camera_info.center_x(),
        cy=camera_info.center_y(),
    )


def _make_point_cloud(points: np.ndarray, normals: np.ndarray) -> PointCloud:
    cloud = PointCloud(points.shape[0], Fields(BaseField.kXYZs | BaseField.kNormals))
    cloud.mutable_xyzs()[:] = points.T
    cloud.mutable_normals()[:] = normals.T
    return cloud


class SegmentedCloudExtractor(LeafSystem):
    """The target object's partial cloud from one depth + label image pair.

    Input ports:
        depth_image: AbstractValue[ImageDepth32F], metres.
        label_image: AbstractValue[ImageLabel16I], Drake body indices.
        camera_pose: AbstractValue[RigidTransform], X_WB, the sensor body pose
            (RgbdSensor.body_pose_in_world); identity when left unconnected.
    Output ports:
        point_cloud_C: PointCloud (xyzs + normals), depth-camera frame C.
        point_cloud_W: PointCloud (xyzs + normals), world frame W.
        X_WC: AbstractValue[RigidTransform], the depth camera's optical frame C in
            world (X_WB X_BC): what consumers of point_cloud_C need.
        warning: AbstractValue[str], "" when the cloud is fine, else why it is
            empty (also logged once per distinct message).
    Each output has `num_points` points, or 0 when the target has fewer than
    `min_points` valid pixels. All outputs read one cache entry, so the
    extraction runs once per change of the inputs. With noise enabled, a fresh
    np.random.default_rng(seed) is used per evaluation: the outputs stay a pure
    function of the inputs.
    """

    def __init__(
        self,
        camera_info: CameraInfo,
        target_labels: list[int],
        num_points: int = 4096,
        noise: DepthNoiseConfig | None = None,
        seed: int = 0,
        min_points: int = 32,
        X_BC: RigidTransform | None = None,
    ):
        LeafSystem.__init__(self)
        if num_points <= 0:
            raise ValueError(f"num_points must be positive, got {num_points}")
        if noise is not None:
            noise.validate()
        self._width = camera_info.width()
        self._height = camera_info.height()
        self._intrinsics = _intrinsics_from_camera_info(camera_info)
        self._target_labels = [int(value) for value in target_labels]
        self._num_points = int(num_points)
        self._noise = noise
        self._seed = int(seed)
        self._min_points = int(min_points)
        self._X_BC = RigidTransform() if X_BC is None else RigidTransform(X_BC)
        self._logged_warnings: set[str] = set()

        self._depth_port = self.DeclareAbstractInputPort("depth_image", AbstractValue.Make(ImageDepth32F()))
        self._label_port = self.DeclareAbstractInputPort("label_image", AbstractValue.Make(ImageLabel16I()))
        self._camera_pose_port = self.DeclareAbstractInputPort(
            "camera_pose", AbstractValue.Make(RigidTransform())
        )
        # The expensive extraction lives in one cache entry; every output reads it.
        self._cloud_cache = self.DeclareCacheEntry(
            description="segmented cloud",
            value_producer=ValueProducer(
                allocate=lambda: AbstractValue.Make(SegmentedCloud.empty("not computed yet")),
                calc=self._calc_segmented_cloud,
            ),
            prerequisites_of_calc={self.all_input_ports_ticket()},
        )
        cache_ticket = {self._cloud_cache.ticket()}
        self.DeclareAbstractOutputPort(
            "point_cloud_C",
            lambda: AbstractValue.Make(PointCloud(0, Fields(BaseField.kXYZs | BaseField.kNormals))),
            self._calc_point_cloud_C,
            prerequisites_of_calc=cache_ticket,
        )
        self.DeclareAbstractOutputPort(
            "point_cloud_W",
            lambda: AbstractValue.Make(PointCloud(0, Fields(BaseField.kXYZs | BaseField.kNormals))),
            self._calc_point_cloud_W,
            prerequisites_of_calc=cache_ticket,
        )
        # The depth camera's optical frame in world: what consumers of point_cloud_C need.
        self.DeclareAbstractOutputPort(
            "X_WC",
            lambda: AbstractValue.Make(RigidTransform()),
            self._calc_X_WC,
            prerequisites_of_calc={self._camera_pose_port.ticket()},
        )
        self.DeclareAbstractOutputPort(
            "warning",
            lambda: AbstractValue.Make(""),
            self._calc_warning,
            prerequisites_of_calc=cache_ticket,
        )

    @staticmethod
    def FromRgbdSensor(sensor, target_labels: list[int], **kwargs) -> SegmentedCloudExtractor:
        """An extractor for `sensor` (a pydrake RgbdSensor): depth intrinsics and
        X_BD from its default depth camera. Raises if its color camera (which
        renders the labels) does not share the depth camera's pose and image
        geometry, since the label image would then not line up with the depth."""
        depth_core = sensor.default_depth_render_camera().core()
        color_core = sensor.default_color_render_camera().core()
        X_BD = depth_core.sensor_pose_in_camera_body()
        X_BL = color_core.sensor_pose_in_camera_body()
        depth_info, label_info = depth_core.intrinsics(), color_core.intrinsics()
        if (
            not X_BD.IsNearlyEqualTo(X_BL, 1e-9)
            or not np.allclose(depth_info.intrinsic_matrix(), label_info.intrinsic_matrix())
            or (depth_info.width(), depth_info.height())
            != (
                label_info.width(),
                label_info.height(),
            )
        ):
            raise ValueError(
                "SegmentedCloudExtractor needs pixel-aligned depth and label images:"
                " the sensor's color camera (labels) and depth camera differ in pose"
                " or intrinsics (CameraConfig X_BC vs X_BD)"
            )
        return SegmentedCloudExtractor(depth_info, target_labels, X_BC=X_BD, **kwargs)

    def _calc_segmented_cloud(self, context, abstract_value) -> None:
        depth = np.asarray(self._depth_port.Eval(context).data)
        label = np.asarray(self._label_port.Eval(context).data)
        for name, image in (("depth_image", depth), ("label_image", label)):
            if image.shape[:2] != (self._height, self._width):
                raise ValueError(
                    f"{name} is {image.shape[1]}x{image.shape[0]}, but the camera"
                    f" info says {self._width}x{self._height}"
                )
        X_WC = self._X_WC(context)
        cloud = extract_segmented_cloud(
            depth,
            label,
            self._intrinsics,
            self._target_labels,
            X_WC.GetAsMatrix4(),
            num_points=self._num_points,
            noise=self._noise,
            rng=np.random.default_rng(self._seed),
            min_points=self._min_points,
        )
        if cloud.warning and cloud.warning not in self._logged_warnings:
            self._logged_warnings.add(cloud.warning)
            _logger.warning("%s: %s", self.get_name() or "SegmentedCloudExtractor", cloud.warning)
        abstract_value.set_value(cloud)

    def _X_WC(self, context) -> RigidTransform:
        if self._camera_pose_port.HasValue(context):
            return self._camera_pose_port.Eval(context).multiply(self._X_BC)
        return RigidTransform(self._X_BC)

    def _calc_X_WC(self, context, output) -> None:
        output.set_value(self._X_WC(context))

    def _segmented_cloud(self, context) -> SegmentedCloud:
        return self._cloud_cache.Eval(context)

    def _calc_point_cloud_C(self, context, output) -> None:
        cloud = self._segmented_cloud(context)
        output.set_value(_make_point_cloud(cloud.points_C, cloud.normals_C))

    def _calc_point_cloud_W(self, context, output) -> None:
        cloud = self._segmented_cloud(context)
        output.set_value(_make_point_cloud(cloud.points_W, cloud.normals_W))

    def _calc_warning(self, context, output) -> None:
        output.set_value(self._segmented_cloud(context).warning or "")
