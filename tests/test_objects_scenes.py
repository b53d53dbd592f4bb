"""Rendering and CLI smoke tests for aograsp_drake.scenes (Drake RgbdSensor, VTK on CPU)."""

import subprocess
import sys

import numpy as np
import pytest

from aograsp_drake import scenes
from aograsp_drake.objects import resolve_object
from aograsp_drake.objects.viewpoints import (
    posed_bbox,
    sample_camera_pose,
    sample_open_joint_state,
)

FOV_Y = np.radians(45.0)


def test_opening_changes_the_picture_and_reveals_the_interior():
    files = resolve_object("microwave_a")
    X_OC = scenes.front_view(files.metadata, scenes.open_fraction_state(files.metadata, 0.6))
    rgb_closed, depth_closed, mask_closed = scenes.render_images(files, {}, X_OC)
    rgb_open, depth_open, mask_open = scenes.render_images(
        files, scenes.open_fraction_state(files.metadata, 0.6), X_OC
    )
    assert rgb_closed.shape == (240, 320, 3) and mask_closed.mean() > 0.05
    changed = np.abs(rgb_open.astype(int) - rgb_closed).sum(axis=2) > 30
    assert changed.mean() > 0.03
    # The hollow cavity: somewhere inside the object's silhouette the camera now sees deeper.
    both = mask_closed & mask_open
    assert np.sum(depth_open[both] > depth_closed[both] + 0.05) > 100


@pytest.mark.parametrize("name", ["StorageFurniture:7", "cabinet_smooth_hold_hinge_up", "TrashCan:4"])
def test_sampled_viewpoints_keep_the_object_in_the_frame(name):
    """Closed and open states: the posed bounding box keeps swung-out parts in view."""
    files = resolve_object(name)
    rng = np.random.default_rng(0)
    for state in ({}, sample_open_joint_state(files.metadata, rng, min_fraction=0.8)):
        bbox = posed_bbox(files.metadata, state)
        X_OC = sample_camera_pose(rng, bbox, fov_y=FOV_Y, aspect=4 / 3)
        _, depth, mask = scenes.render_images(files, state, X_OC, 160, 120, FOV_Y)
        assert mask.sum() > 200
        border = np.concatenate([mask[0], mask[-1], mask[:, 0], mask[:, -1]])
        assert not border.any(), "object touches the image border"
        assert np.all(np.isfinite(depth[mask]))


def test_contact_sheet_lists_every_category_and_named_object():
    entries = scenes.contact_sheet_entries(seeds_per_category=2)
    assert len(entries) == 7 * 2 + 21
    assert scenes.object_name("Oven", 4) == "Oven:4"
    assert scenes.object_name("drawer", 4) == "drawer"


def test_cli_renders_a_small_contact_sheet(tmp_path):
    out = tmp_path / "sheet.png"
    # One seed per category at thumbnail size keeps this quick.
    subprocess.run(
        [
            sys.executable,
            "-m",
            "aograsp_drake.scenes",
            "contact-sheet",
            "--out",
            str(out),
            "--seeds",
            "1",
            "--width",
            "96",
            "--height",
            "72",
            "--dpi",
            "40",
        ],
        check=True,
        capture_output=True,
    )
    assert out.stat().st_size > 10_000
