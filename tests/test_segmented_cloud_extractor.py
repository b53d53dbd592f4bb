"""Tests of the SegmentedCloudExtractor LeafSystem (FixValue inputs and a real
Drake RgbdSensor render)."""

import logging

import numpy as np
import pytest
from pydrake.common.schema import Transform
from pydrake.common.value import AbstractValue
from pydrake.geometry import Box
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.multibody.tree import SpatialInertia
from pydrake.perception import PointCloud
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import (
    ApplyCameraConfig,
    CameraConfig,
    CameraInfo,
    ImageDepth32F,
    ImageLabel16I,
)

import aograsp_drake.systems.segmented_cloud_extractor as extractor_module
from aograsp_drake.perception import DepthNoiseConfig
from aograsp_drake.systems.segmented_cloud_extractor import SegmentedCloudExtractor

WIDTH, HEIGHT = 160, 120
CAMERA_INFO = CameraInfo(width=WIDTH, height=HEIGHT, fov_y=np.pi / 4)
FX, FY = CAMERA_INFO.focal_x(), CAMERA_INFO.focal_y()
CX, CY = CAMERA_INFO.center_x(), CAMERA_INFO.center_y()
TARGET = 3
EMPTY_LABEL = 32766


def make_images(rows=slice(20, 100), cols=slice(30, 130), z=0.7, background=np.inf):
    """ImageDepth32F / ImageLabel16I with a fronto-parallel face of label TARGET."""
    depth = np.full((HEIGHT, WIDTH), background, dtype=np.float32)
    label = np.full((HEIGHT, WIDTH), EMPTY_LABEL, dtype=np.int16)
    depth[rows, cols] = z
    label[rows, cols] = TARGET
    return to_drake_images(depth, label)


def to_drake_images(depth, label):
    depth_image = ImageDepth32F(WIDTH, HEIGHT)
    depth_image.mutable_data[:, :, 0] = depth
    label_image = ImageLabel16I(WIDTH, HEIGHT)
    label_image.mutable_data[:, :, 0] = label
    return depth_image, label_image


def evaluate(system, depth_image, label_image, X_WB=None):
    """Fixes the inputs and returns (cloud_C, cloud_W, warning, context)."""
    context = system.CreateDefaultContext()
    system.GetInputPort("depth_image").FixValue(context, depth_image)
    system.GetInputPort("label_image").FixValue(context, label_image)
    if X_WB is not None:
        system.GetInputPort("camera_pose").FixValue(context, X_WB)
    cloud_C = system.GetOutputPort("point_cloud_C").Eval(context)
    cloud_W = system.GetOutputPort("point_cloud_W").Eval(context)
    warning = system.GetOutputPort("warning").Eval(context)
    return cloud_C, cloud_W, warning, context


def test_ports_have_the_documented_names_and_types():
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    assert [system.get_input_port(i).get_name() for i in range(3)] == [
        "depth_image",
        "label_image",
        "camera_pose",
    ]
    outputs = [system.get_output_port(i) for i in range(system.num_output_ports())]
    assert [port.get_name() for port in outputs] == ["point_cloud_C", "point_cloud_W", "X_WC", "warning"]
    assert isinstance(outputs[0].Allocate().get_value(), PointCloud)
    assert isinstance(outputs[2].Allocate().get_value(), RigidTransform)
    assert isinstance(outputs[3].Allocate().get_value(), str)


def test_X_WC_applies_the_depth_camera_offset():
    X_BC = RigidTransform([0.01, -0.02, 0.03])
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET], X_BC=X_BC)
    context = system.CreateDefaultContext()
    X_WB = RigidTransform([1.0, 2.0, 3.0])
    system.GetInputPort("camera_pose").FixValue(context, AbstractValue.Make(X_WB))
    assert system.GetOutputPort("X_WC").Eval(context).IsNearlyEqualTo(X_WB @ X_BC, 1e-12)


def test_box_face_gives_4096_points_at_the_right_place():
    depth_image, label_image = make_images(z=0.7)
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    cloud_C, _, warning, _ = evaluate(system, depth_image, label_image)
    assert warning == ""
    assert cloud_C.size() == 4096  # 80 x 100 = 8000 valid pixels, down-sampled
    assert cloud_C.has_normals()
    xyz = cloud_C.xyzs()
    np.testing.assert_allclose(xyz[2], 0.7, atol=1e-3)
    # FPS keeps the extreme pixels, so the extent is the mask's through the intrinsics.
    assert xyz[0].min() == pytest.approx((30 - CX) * 0.7 / FX, abs=1e-4)
    assert xyz[0].max() == pytest.approx((129 - CX) * 0.7 / FX, abs=1e-4)
    assert xyz[1].min() == pytest.approx((20 - CY) * 0.7 / FY, abs=1e-4)
    assert xyz[1].max() == pytest.approx((99 - CY) * 0.7 / FY, abs=1e-4)
    assert len(np.unique(xyz.T, axis=0)) == 4096


def test_fewer_valid_pixels_are_up_sampled_by_repetition():
    rows, cols = slice(50, 80), slice(60, 100)  # 30 x 40 = 1200 pixels
    depth_image, label_image = make_images(rows, cols, z=0.9)
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    cloud_C, _, warning, _ = evaluate(system, depth_image, label_image)
    assert warning == "" and cloud_C.size() == 4096
    unique, counts = np.unique(cloud_C.xyzs().T, axis=0, return_counts=True)
    assert len(unique) == 1200  # every valid pixel, none invented
    assert set(counts.tolist()) == {3, 4}  # 4096 = 3 * 1200 + 496
    v, u = np.mgrid[rows, cols]
    expected = np.column_stack([(u.ravel() - CX) * 0.9 / FX, (v.ravel() - CY) * 0.9 / FY])
    np.testing.assert_allclose(np.sort(unique[:, 0]), np.sort(expected[:, 0]), atol=1e-6)


def test_normals_point_at_the_camera_for_a_facing_plane():
    depth_image, label_image = make_images(z=0.7)
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    cloud_C, _, _, _ = evaluate(system, depth_image, label_image)
    normals, points = cloud_C.normals(), cloud_C.xyzs()
    np.testing.assert_allclose(normals[2], -1.0, atol=1e-5)
    assert np.all(np.einsum("ij,ij->j", normals, -points) > 0)


def test_empty_mask_gives_an_empty_cloud_and_a_logged_warning(caplog):
    depth_image, label_image = make_images()
    label_image.mutable_data[:] = EMPTY_LABEL
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    with caplog.at_level(logging.WARNING, logger=extractor_module.__name__):
        cloud_C, cloud_W, warning, context = evaluate(system, depth_image, label_image)
        assert cloud_C.size() == 0 and cloud_W.size() == 0
        assert "no pixels carry the target labels" in warning
        # A new input with the same problem: same warning, logged only once.
        depth_image.mutable_data[:] = 2.0
        system.GetInputPort("depth_image").FixValue(context, depth_image)
        assert system.GetOutputPort("warning").Eval(context) == warning
    assert sum(warning in record.getMessage() for record in caplog.records) == 1


def test_tiny_segmentation_gives_an_empty_cloud_and_a_warning():
    depth_image, label_image = make_images(slice(50, 53), slice(60, 66))  # 18 pixels
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET], min_points=32)
    cloud_C, _, warning, _ = evaluate(system, depth_image, label_image)
    assert cloud_C.size() == 0
    assert "only 18 valid points" in warning


def test_nan_and_inf_depth_pixels_are_ignored():
    depth_image, label_image = make_images(z=0.7)
    rng = np.random.default_rng(0)
    bad = rng.random((HEIGHT, WIDTH)) < 0.2
    depth = depth_image.mutable_data[:, :, 0]
    depth[bad & (rng.random((HEIGHT, WIDTH)) < 0.5)] = np.nan
    depth[bad & np.isfinite(depth)] = np.inf
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    cloud_C, cloud_W, warning, _ = evaluate(system, depth_image, label_image)
    assert warning == "" and cloud_C.size() == 4096
    assert np.all(np.isfinite(cloud_C.xyzs())) and np.all(np.isfinite(cloud_W.normals()))
    np.testing.assert_allclose(cloud_C.xyzs()[2], 0.7, atol=1e-6)


def test_world_cloud_is_the_camera_cloud_moved_by_X_WC():
    depth_image, label_image = make_images(z=0.7)
    X_WB = RigidTransform(RollPitchYaw(-1.9, 0.1, 1.4), [0.8, -0.3, 1.2])
    X_BC = RigidTransform(RollPitchYaw(0.0, 0.05, 0.0), [0.02, 0.0, 0.01])
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET], X_BC=X_BC)
    cloud_C, cloud_W, _, _ = evaluate(system, depth_image, label_image, X_WB)
    X_WC = X_WB.multiply(X_BC)
    np.testing.assert_allclose(cloud_W.xyzs(), X_WC.multiply(cloud_C.xyzs().astype(float)), atol=1e-5)
    np.testing.assert_allclose(cloud_W.normals(), X_WC.rotation().matrix() @ cloud_C.normals(), atol=1e-5)


def test_unconnected_camera_pose_means_identity():
    depth_image, label_image = make_images(z=0.7)
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    cloud_C, cloud_W, _, _ = evaluate(system, depth_image, label_image)
    np.testing.assert_array_equal(cloud_C.xyzs(), cloud_W.xyzs())


def test_extraction_runs_once_per_input_change(monkeypatch):
    calls = []
    real = extractor_module.extract_segmented_cloud
    monkeypatch.setattr(
        extractor_module,
        "extract_segmented_cloud",
        lambda *args, **kwargs: calls.append(1) or real(*args, **kwargs),
    )
    depth_image, label_image = make_images(z=0.7)
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET])
    _, _, _, context = evaluate(system, depth_image, label_image)
    system.GetOutputPort("point_cloud_C").Eval(context)
    assert len(calls) == 1  # three outputs, evaluated four times, one extraction
    system.GetInputPort("camera_pose").FixValue(context, RigidTransform([0, 0, 1.0]))
    cloud_W = system.GetOutputPort("point_cloud_W").Eval(context)
    assert len(calls) == 2
    np.testing.assert_allclose(cloud_W.xyzs()[2], 1.7, atol=1e-5)


def test_noise_is_deterministic_given_the_seed():
    depth_image, label_image = make_images(z=0.7)
    noise = DepthNoiseConfig.realsense_d435()
    clouds = [
        evaluate(
            SegmentedCloudExtractor(CAMERA_INFO, [TARGET], noise=noise, seed=seed), depth_image, label_image
        )[0]
        .xyzs()
        .copy()
        for seed in (5, 5, 6)
    ]
    np.testing.assert_array_equal(clouds[0], clouds[1])
    assert not np.array_equal(clouds[0], clouds[2])
    assert np.std(clouds[0][2]) > 1e-3  # the noise is really there
    assert np.all(np.abs(clouds[0][2] - 0.7) < 0.05)


def test_noise_sigma_grows_with_depth_through_the_system():
    noise = DepthNoiseConfig(
        enabled=True,
        quantization="none",
        edge_dropout_probability=0.0,
        random_dropout_probability=0.0,
        sigma_base_m=0.001,
        sigma_quadratic_per_m=0.003,
    )
    system = SegmentedCloudExtractor(CAMERA_INFO, [TARGET], noise=noise, seed=1)
    spread = []
    for z in (0.5, 1.5):
        # 2400 pixels < 4096: every noisy pixel is kept (FPS would favour outliers).
        cloud_C = evaluate(system, *make_images(slice(30, 70), slice(40, 100), z=z))[0]
        spread.append(np.std(np.unique(cloud_C.xyzs()[2]) - z))
        assert spread[-1] == pytest.approx(noise.sigma(z), rel=0.15)
    assert spread[1] > 3 * spread[0]


def test_image_size_mismatch_is_a_clear_error():
    system = SegmentedCloudExtractor(CameraInfo(width=64, height=48, fov_y=0.8), [TARGET])
    depth_image, label_image = make_images()
    with pytest.raises(ValueError, match="camera info says 64x48"):
        evaluate(system, depth_image, label_image)


# ---------------------------------------------------------------- RgbdSensor render

BOX_SIZE = np.array([0.2, 0.3, 0.4])  # x (depth), y (width), z (height)
BOX_CENTER_W = np.array([0.0, 0.0, 0.2])


@pytest.mark.parametrize("X_BD", [RigidTransform(), RigidTransform([0.03, -0.02, 0.0])])
def test_rendered_box_front_face_lands_on_the_box_in_world(X_BD):
    """A VTK-rendered box, extractor wired to the sensor's body_pose_in_world;
    with a non-identity X_BD this checks the camera-pose convention."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
    box = plant.AddRigidBody("box", SpatialInertia.SolidBoxWithMass(1.0, *BOX_SIZE))
    plant.WeldFrames(plant.world_frame(), box.body_frame(), RigidTransform(BOX_CENTER_W))
    plant.RegisterVisualGeometry(
        box, RigidTransform(), Box(*BOX_SIZE), "box_visual", np.array([0.8, 0.2, 0.2, 1.0])
    )
    plant.Finalize()
    # Camera at +x looking toward -x (z_C = -x_W), x_C = -y_W, y_C = -z_W,
    # slightly above the box centre so only the front face x = 0.1 is visible.
    X_WB = RigidTransform(RollPitchYaw(-np.pi / 2, 0.0, np.pi / 2), [1.0, 0.0, 0.25])
    config = CameraConfig(
        width=320,
        height=240,
        name="front",
        rgb=False,
        depth=True,
        label=True,
        renderer_class="RenderEngineVtk",
        X_PB=Transform(X_WB),
        X_BC=Transform(X_BD),
        X_BD=Transform(X_BD),
    )
    ApplyCameraConfig(config=config, builder=builder)
    sensor = builder.GetSubsystemByName("rgbd_sensor_front")
    extractor = builder.AddSystem(SegmentedCloudExtractor.FromRgbdSensor(sensor, [int(box.index())]))
    builder.Connect(sensor.depth_image_32F_output_port(), extractor.GetInputPort("depth_image"))
    builder.Connect(sensor.label_image_output_port(), extractor.GetInputPort("label_image"))
    builder.Connect(sensor.body_pose_in_world_output_port(), extractor.GetInputPort("camera_pose"))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    extractor_context = extractor.GetMyContextFromRoot(context)

    assert extractor.GetOutputPort("warning").Eval(extractor_context) == ""
    cloud_W = extractor.GetOutputPort("point_cloud_W").Eval(extractor_context)
    assert cloud_W.size() == 4096
    p_W = cloud_W.xyzs().T
    front_x = BOX_CENTER_W[0] + BOX_SIZE[0] / 2
    half_y, z_range = BOX_SIZE[1] / 2, (BOX_CENTER_W[2] - 0.2, BOX_CENTER_W[2] + 0.2)
    np.testing.assert_allclose(p_W[:, 0], front_x, atol=3e-3)
    assert np.all(np.abs(p_W[:, 1]) <= half_y + 3e-3)
    assert np.all((p_W[:, 2] >= z_range[0] - 3e-3) & (p_W[:, 2] <= z_range[1] + 3e-3))
    # The whole face is seen: the cloud spans it to within ~2 pixels (~6 mm).
    assert p_W[:, 1].min() < -half_y + 6e-3 and p_W[:, 1].max() > half_y - 6e-3
    assert p_W[:, 2].min() < z_range[0] + 6e-3 and p_W[:, 2].max() > z_range[1] - 6e-3
    np.testing.assert_allclose(cloud_W.normals()[0], 1.0, atol=1e-3)  # +x, toward the camera
