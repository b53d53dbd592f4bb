"""The 120-scene real-world-style suite: shipped, reproducible, in the paper's proportions, and
every scene shows its object fully in the camera's frame."""

import csv
from collections import Counter

import numpy as np
import pytest
from conftest import REPO_ROOT

from aograsp_drake.datagen.splits import SPLIT_CATEGORIES, split_of_seed
from aograsp_drake.objects import resolve_object
from aograsp_drake.scenario import load_scenario
from aograsp_drake.scene_suite import (
    MAX_TOP_HEIGHT,
    TABLE_HEIGHT,
    write_procedural_suite,
    write_realworld_suite,
)
from aograsp_drake.scenes import render_images

SUITE_DIR = REPO_ROOT / "scenarios" / "realworld"
SCENES = sorted(SUITE_DIR.glob("*.yaml"))
DEV_DIR = REPO_ROOT / "scenarios" / "procedural_val"
DEV_SCENES = sorted(DEV_DIR.glob("*.yaml"))


def test_suite_has_the_papers_proportions():
    assert len(SCENES) == 120
    with open(SUITE_DIR / "suite.csv") as f:
        rows = list(csv.DictReader(f))
    assert Counter(row["state"] for row in rows) == {"closed": 56, "open": 64}
    cells = Counter((row["state"], row["cell"]) for row in rows)
    assert set(cells.values()) == {8}
    assert len(cells) == 15


@pytest.mark.parametrize(
    "write_suite, scenes",
    [(write_realworld_suite, SCENES), (write_procedural_suite, DEV_SCENES)],
    ids=["realworld", "procedural_val"],
)
def test_committed_suite_is_what_the_generator_writes(tmp_path, write_suite, scenes):
    assert scenes
    write_suite(tmp_path, seed=0)
    for path in scenes:
        assert (tmp_path / path.name).read_text() == path.read_text(), (
            f"{path.name} is stale: rerun make-suite"
        )


def test_development_suite_holds_held_out_instances_of_every_train_category():
    with open(DEV_DIR / "suite.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(DEV_SCENES) == 40
    cells = Counter((row["state"], row["cell"]) for row in rows)
    assert set(cells.values()) == {4}
    assert {cell for _, cell in cells} == {f"category={c}" for c in SPLIT_CATEGORIES["val"]}
    # Instances nothing trains on: the val split's seeds.
    assert {split_of_seed(int(row["object"].split(":")[1])) for row in rows} == {"val"}
    # Within the arm's reach: tall objects stand lower (a dishwasher on the floor).
    for path in DEV_SCENES:
        scenario = load_scenario(path)
        height = scenario.object.pose.GetDeterministicValue().translation()[2]
        top = height + resolve_object(scenario.object.name).metadata["bbox"]["max"][2]
        assert 0.0 <= height <= TABLE_HEIGHT and (top <= MAX_TOP_HEIGHT + 1e-3 or height == 0.0), path.name


@pytest.mark.parametrize("path", SCENES + DEV_SCENES, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_scene_renders_its_object_inside_the_frame(path):
    scenario = load_scenario(path)
    camera = scenario.cameras["camera0"]
    X_WO = scenario.object.pose.GetDeterministicValue()
    X_WC = camera.X_PB.GetDeterministicValue()
    X_OC = (X_WO.inverse() @ X_WC).GetAsMatrix4()
    fov_y = np.radians(camera.focal.y)
    _, depth, mask = render_images(
        resolve_object(scenario.object.name),
        scenario.object.joint_positions,
        X_OC,
        width=160,
        height=120,
        fov_y=fov_y,
    )
    assert mask.mean() > 0.03, "the object covers almost none of the image"
    border = np.concatenate([mask[0], mask[-1], mask[:, 0], mask[:, -1]])
    assert border.mean() < 0.05, "the object is cut by the image border"
    assert np.all(np.isfinite(depth[mask]))
