"""The 120-scene real-world-style suite: shipped, reproducible, in the paper's proportions, and
every scene shows its object fully in the camera's frame."""

import csv
import re
from collections import Counter

import numpy as np
import pytest
from conftest import REPO_ROOT

from aograsp_drake.datagen.splits import SPLIT_CATEGORIES, split_of_seed
from aograsp_drake.objects import parse_procedural_name, resolve_object
from aograsp_drake.objects.viewpoints import box_corners, posed_bbox
from aograsp_drake.scenario import TaskConfig, load_scenario
from aograsp_drake.scene_suite import (
    HANDLE_STYLES,
    MAX_TOP_HEIGHT,
    MIN_BASE_CLEARANCE,
    OPEN_STATE_HEADROOM,
    TABLE_HEIGHT,
)
from aograsp_drake.scenes import main as scenes_main
from aograsp_drake.scenes import render_images

SUITE_DIR = REPO_ROOT / "scenarios" / "realworld"
SCENES = sorted(SUITE_DIR.glob("*.yaml"))
DEV_DIR = REPO_ROOT / "scenarios" / "procedural_val"
DEV_SCENES = sorted(DEV_DIR.glob("*.yaml"))
# The wide validation suite: more instances, poses and views from the same generator.
WIDE_DIR = REPO_ROOT / "scenarios" / "procedural_val_wide"
WIDE_SCENES = sorted(WIDE_DIR.glob("*.yaml"))
# The turned family: side-hinged doors turned to hinge on top and below.
TURNED_DIR = REPO_ROOT / "scenarios" / "procedural_val_turned"
TURNED_SCENES = sorted(TURNED_DIR.glob("*.yaml"))
# The handles family: the real-world-style handle kinds on held-out doors.
HANDLES_DIR = REPO_ROOT / "scenarios" / "procedural_val_handles"
HANDLES_SCENES = sorted(HANDLES_DIR.glob("*.yaml"))


def test_suite_has_the_papers_proportions():
    assert len(SCENES) == 120
    with open(SUITE_DIR / "suite.csv") as f:
        rows = list(csv.DictReader(f))
    assert Counter(row["state"] for row in rows) == {"closed": 56, "open": 64}
    cells = Counter((row["state"], row["cell"]) for row in rows)
    assert set(cells.values()) == {8}
    assert len(cells) == 15


@pytest.mark.parametrize(
    "suite_dir",
    ["realworld", "procedural_val", "procedural_val_wide", "procedural_val_turned", "procedural_val_handles"],
)
def test_committed_suite_is_what_its_header_command_writes(tmp_path, suite_dir):
    """Every scene's header names the `make-suite` command that writes it; run as written
    (into a scratch folder), it writes the committed suite: the same text, every number within
    SUITE_NUMBER_TOLERANCE (see there)."""
    scenes = sorted((REPO_ROOT / "scenarios" / suite_dir).glob("*.yaml"))
    assert scenes
    commands = {re.search(r"make-suite ([^`]*)`", path.read_text()).group(1) for path in scenes}
    assert len(commands) == 1
    assert scenes_main(["make-suite", *commands.pop().split(), "--out", str(tmp_path)]) == 0
    assert len(list(tmp_path.glob("*.yaml"))) == len(scenes)
    assert (tmp_path / "suite.csv").read_text() == (scenes[0].parent / "suite.csv").read_text()
    for path in scenes:
        assert _same_up_to_number_noise((tmp_path / path.name).read_text(), path.read_text()), (
            f"{path.name} is stale: rerun make-suite"
        )


# A generated textured climbing hold differs by micrometres between machines (not traced to one
# operation; its bumps are thresholded per vertex), and so does the camera sampled around its
# box, in the fifth decimal (two scenes of the handles family, on two machines: 1.18749 against
# 1.18751). A stale scene moves far more.
SUITE_NUMBER_TOLERANCE = 1e-3
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def _same_up_to_number_noise(written: str, committed: str) -> bool:
    """Whether the two texts agree once every number is replaced by a placeholder, and their
    numbers agree pairwise within SUITE_NUMBER_TOLERANCE."""
    if _NUMBER.sub("#", written) != _NUMBER.sub("#", committed):
        return False
    a = np.array([float(x) for x in _NUMBER.findall(written)])
    b = np.array([float(x) for x in _NUMBER.findall(committed)])
    return bool(np.all(np.abs(a - b) <= SUITE_NUMBER_TOLERANCE))


def test_the_suite_comparison_tolerates_float_noise_only():
    committed = "translation: [1.18749, 0.22827, 0.7685]\nrandom_seed: 704750837\n"
    assert _same_up_to_number_noise(committed.replace("1.18749", "1.18751"), committed)
    assert not _same_up_to_number_noise(committed.replace("0.7685", "0.7785"), committed)
    assert not _same_up_to_number_noise(committed.replace("704750837", "704750838"), committed)
    assert not _same_up_to_number_noise(committed.replace("translation", "rotation"), committed)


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


def test_turned_family_hinges_its_doors_on_top_and_below():
    """Each scene's door hinge, turned with the object, lies along the top (hinge=up) or the
    bottom (hinge=down) of the object as placed, horizontal; the object stands on its support."""
    from aograsp_drake.plant_assembly import object_support_box

    with open(TURNED_DIR / "suite.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(TURNED_SCENES) == 32
    assert Counter((row["state"], row["cell"]) for row in rows) == {
        (state, f"hinge={hinge}"): 8 for state in ("closed", "open") for hinge in ("up", "down")
    }
    assert {split_of_seed(int(row["object"].split(":")[1])) for row in rows} == {"val"}
    for row in rows:
        scenario = load_scenario(TURNED_DIR / f"{row['name']}.yaml")
        metadata = resolve_object(row["object"]).metadata
        X_WO = scenario.object.pose.GetDeterministicValue()
        hinge = next(j for j in metadata["joints"] if j["type"] == "revolute" and abs(j["axis"][2]) > 0.9)
        corners_W = (
            box_corners([metadata["bbox"]["min"], metadata["bbox"]["max"]]) @ X_WO.rotation().matrix().T
            + X_WO.translation()
        )
        bottom, top = corners_W[:, 2].min(), corners_W[:, 2].max()
        p_W_hinge = X_WO @ np.asarray(hinge["origin"], float)
        axis_W = X_WO.rotation() @ np.asarray(hinge["axis"], float)
        assert abs(axis_W[2]) < 1e-6, row["name"]
        fraction = (p_W_hinge[2] - bottom) / (top - bottom)
        assert fraction > 0.8 if row["cell"] == "hinge=up" else fraction < 0.2, (row["name"], fraction)
        assert top <= MAX_TOP_HEIGHT + 1e-3, row["name"]
        support = object_support_box(X_WO, metadata)
        support_top = support.X_WB.translation()[2] + support.size[2] / 2
        assert (
            abs(support_top - bottom) < 1e-6 and abs(support.X_WB.translation()[2] - support_top / 2) < 1e-6
        )


def test_handles_family_puts_each_real_world_handle_kind_on_held_out_doors():
    """A closed and an open cell per real-world-style handle kind, 4 scenes each; every scene's
    object is a held-out (val) train-category instance whose one handle is of its cell's kind,
    its dimensions drawn in that style's ranges, not the real-world cabinet's own."""
    with open(HANDLES_DIR / "suite.csv") as f:
        rows = list(csv.DictReader(f))
    assert Counter((row["state"], row["cell"]) for row in rows) == {
        (state, f"handle={kind}"): 4 for state in ("closed", "open") for kind in HANDLE_STYLES
    }
    cabinet_handles = {
        kind: next(
            h for p in resolve_object(f"cabinet_{kind}_hinge_left").metadata["parts"] for h in p["handles"]
        )
        for kind in HANDLE_STYLES
    }
    for row in rows:
        category, seed, overrides = parse_procedural_name(row["object"])
        assert category in SPLIT_CATEGORIES["val"] and split_of_seed(seed) == "val"
        kind = row["cell"].split("=")[1]
        assert overrides == {"handle_type": HANDLE_STYLES[kind]}
        (handle,) = [h for p in resolve_object(row["object"]).metadata["parts"] for h in p["handles"]]
        assert handle["type"] == HANDLE_STYLES[kind]
        assert handle["length"] != cabinet_handles[kind]["length"], row["name"]
        scenario = load_scenario(HANDLES_DIR / f"{row['name']}.yaml")
        assert scenario.object.name == row["object"]


def _assert_inside_frame(mask: np.ndarray) -> None:
    assert mask.mean() > 0.03, "the object covers almost none of the image"
    border = np.concatenate([mask[0], mask[-1], mask[:, 0], mask[:, -1]])
    assert border.mean() < 0.05, "the object is cut by the image border"


@pytest.mark.parametrize(
    "path", SCENES + DEV_SCENES + HANDLES_SCENES, ids=lambda p: f"{p.parent.name}/{p.stem}"
)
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
    _assert_inside_frame(mask)
    assert np.all(np.isfinite(depth[mask]))


@pytest.mark.parametrize("path", TURNED_SCENES, ids=lambda p: p.stem)
def test_turned_scene_shows_its_object_inside_the_frame(path):
    """As above, through the station's own camera: `render_images` stands the object upright
    on a floor, which a turned object's camera sees from below."""
    from aograsp_drake.plant_assembly import OBJECT, body_indices
    from aograsp_drake.station import MakeStation

    station = MakeStation(load_scenario(path))
    context = station.CreateDefaultContext()
    label = station.GetOutputPort("camera0.label_image").Eval(context).data[:, :, 0]
    mask = np.isin(label, body_indices(station.GetSubsystemByName("plant"), OBJECT))
    _assert_inside_frame(mask)


def _object_penetrations(path) -> list[tuple[str, str]]:
    """(body, object body) pairs whose collision geometries overlap in the scene's initial
    state, the other body the robot's or the world's (floor, support), from SceneGraph's query."""
    from aograsp_drake.plant_assembly import GRIPPER, OBJECT, PANDA, body_indices
    from aograsp_drake.station import MakeStation

    station = MakeStation(load_scenario(path))
    plant = station.GetSubsystemByName("plant")
    context = station.CreateDefaultContext()
    query = station.GetOutputPort("query_object").Eval(context)
    inspector = query.inspector()
    others = {*body_indices(plant, PANDA), *body_indices(plant, GRIPPER), int(plant.world_body().index())}
    part = set(body_indices(plant, OBJECT))
    pairs = []
    for penetration in query.ComputePointPairPenetration():
        bodies = [
            plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for g in (penetration.id_A, penetration.id_B)
        ]
        indices = {int(b.index()) for b in bodies}
        if indices & others and indices & part:
            pairs.append(tuple(sorted(b.name() for b in bodies)))
    return pairs


def test_open_parts_stand_clear_of_the_robot():
    """The robot's base stands MIN_BASE_CLEARANCE past the front of the object as posed, its
    open parts included, in every scene of both suites; so no open door starts inside the arm."""
    for path in [*SCENES, *DEV_SCENES, *TURNED_SCENES, *HANDLES_SCENES]:
        scenario = load_scenario(path)
        metadata = resolve_object(scenario.object.name).metadata
        bbox_O = posed_bbox(metadata, scenario.object.joint_positions)  # x is unchanged by a turn
        p_WO = scenario.object.pose.GetDeterministicValue().translation()
        base_x = scenario.robot.base_pose.GetDeterministicValue().translation()[0]
        assert base_x - (bbox_O[1, 0] + p_WO[0]) >= MIN_BASE_CLEARANCE - 1e-3, path.name


def test_every_open_scene_can_open_its_parts_by_the_success_threshold():
    """Each opened joint of every suite's scenes is at least 1.5 times the task's success
    threshold below its upper limit. Before, open states were drawn up to the limit: in 12 of the
    real-world-style suite's 64 open scenes an opened part (a drawer 5 mm from its stop, a
    right-hinged door 0.6° from it) could not be opened by the threshold whatever the arm did."""
    task = TaskConfig()
    threshold = {"revolute": np.radians(task.revolute_success_deg), "prismatic": task.prismatic_success_m}
    assert pytest.approx({kind: 1.5 * value for kind, value in threshold.items()}) == OPEN_STATE_HEADROOM
    short = {}  # 1e-5 below: the YAML keeps 6 decimals
    for path in [*SCENES, *DEV_SCENES, *WIDE_SCENES, *TURNED_SCENES, *HANDLES_SCENES]:
        scenario = load_scenario(path)
        joints = {j["name"]: j for j in resolve_object(scenario.object.name).metadata["joints"]}
        for name, q in scenario.object.joint_positions.items():
            room = joints[name]["upper"] - q
            if q > joints[name]["lower"] and room < OPEN_STATE_HEADROOM[joints[name]["type"]] - 1e-5:
                short[f"{path.parent.name}/{path.name}"] = (name, round(room, 4))
    assert short == {}


def test_no_open_part_starts_inside_the_robot_or_its_support():
    """No robot, floor or support geometry overlaps the object at the start of any open scene of
    either suite. Before the clearance rule the dev suite's tallest doors, opened flat, did
    (open_dishwasher_0, _1 and _2 started inside the gripper, link 1 at 21 kN, link 7); before
    the support stopped at a drop-down door's hinge line, all 8 open hinge-down cabinets and 5 of
    the 8 open toaster ovens started with the door 1–17 mm inside the table, which shut it."""
    overlapping = {
        path.name: pairs
        for path in [*SCENES, *DEV_SCENES, *TURNED_SCENES, *HANDLES_SCENES]
        if (path.name.startswith("open") or path in TURNED_SCENES) and (pairs := _object_penetrations(path))
    }
    assert overlapping == {}


def test_make_suite_rejects_an_empty_procedural_suite(tmp_path, capsys):
    from aograsp_drake.scenes import main

    out = tmp_path / "suite"
    assert main(["make-suite", "procedural", "--scenes-per-cell", "0", "--out", str(out)]) == 2
    assert "--scenes-per-cell: must be at least 1, got 0" in capsys.readouterr().err
    assert not out.exists()
