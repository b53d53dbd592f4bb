"""Depth + label images of one object state from many viewpoints (pydrake).

`scenes.render_images` builds a diagram per picture and returns a boolean mask; the
generator needs ~20 views of the same state and the per-body label image (the depth-noise
model drops pixels at label edges, i.e. also between the object's parts). So this builds the
same scene once per state (`scenes.object_scene_builder`, `scenes.set_joint_positions`: the
same object, floor, lights and renderer) and renders each
view through `QueryObject.Render{Depth,Label}Image` at a camera pose given per call.
"""

from __future__ import annotations

import numpy as np
from pydrake.geometry import (
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    RenderCameraCore,
)
from pydrake.math import RigidTransform
from pydrake.systems.sensors import CameraInfo

from aograsp_drake.perception import PinholeIntrinsics
from aograsp_drake.scenes import RENDERER, object_scene_builder, set_joint_positions


class StateCamera:
    """A camera that can be put anywhere around one object in one joint state (X_WO = I)."""

    def __init__(self, files, joint_positions: dict, width: int, height: int, fov_y: float):
        builder, plant, scene_graph, instance = object_scene_builder(files)
        self._diagram = builder.Build()
        self._context = self._diagram.CreateDefaultContext()
        set_joint_positions(
            plant, plant.GetMyMutableContextFromRoot(self._context), instance, joint_positions
        )
        self._scene_graph = scene_graph
        self._query = scene_graph.get_query_output_port().Eval(
            scene_graph.GetMyContextFromRoot(self._context)
        )
        self._world_frame = scene_graph.world_frame_id()
        info = CameraInfo(width, height, fov_y)
        core = RenderCameraCore(RENDERER, info, ClippingRange(0.05, 20.0), RigidTransform())
        self._depth_camera = DepthRenderCamera(core, DepthRange(0.06, 19.0))
        self._color_camera = ColorRenderCamera(core, False)
        self.intrinsics = PinholeIntrinsics(
            fx=info.focal_x(), fy=info.focal_y(), cx=info.center_x(), cy=info.center_y()
        )
        # The label of a pixel is the body index of the geometry's frame.
        self.object_labels = [int(b) for b in plant.GetBodyIndices(instance)]

    def render(self, X_WC) -> tuple[np.ndarray, np.ndarray]:
        """(depth H x W float32 m, label H x W int16) seen from camera pose X_WC (4 x 4)."""
        X_WC = RigidTransform(np.asarray(X_WC, dtype=float))
        depth = self._query.RenderDepthImage(self._depth_camera, self._world_frame, X_WC)
        label = self._query.RenderLabelImage(self._color_camera, self._world_frame, X_WC)
        return np.array(depth.data[:, :, 0]), np.array(label.data[:, :, 0])
