"""Scene suites: many scenario YAMLs from object, joint-state and viewpoint samplers.

The real-world-style suite follows the paper's 120 hardware scenes (8 scenes per cell):
closed states of the reconfigurable cabinet with each of its 4 handles (hinge placements
cycled), the drawer, a microwave and the toaster oven (7 cells); random open states of the
cabinet with each of its 4 hinge axes (handles cycled), the drawer, a microwave, the toaster
oven and the cardboard box (8 cells). Each scene is a normal scenario YAML runnable by
`python -m aograsp_drake.run`, with a comment header naming its cell. Seeded: the same seed
writes byte-identical files. No pydrake here.

The procedural development suite (`make-suite procedural`) places held-out procedural
instances (the `val` split by default: train categories, instance seeds nothing trains on) in
the same arm set-up, one closed and one open cell per category. Arm-side choices (proposal
ranking, direction of motion, planner settings) are made on it, so that the real-world-style
suite stays a test set. Tall objects stand lower (`MAX_TOP_HEIGHT`), so the arm can reach them.
"""

import dataclasses as dc
import math
from pathlib import Path

import numpy as np

from aograsp_drake.datagen.splits import SPLIT_CATEGORIES, instance_seeds
from aograsp_drake.objects import resolve_object
from aograsp_drake.objects.viewpoints import (
    box_corners,
    posed_bbox,
    sample_camera_pose,
    sample_open_joint_state,
)

SCENES_PER_CELL = 8
# An open scene's joints stay this far (rad, m) below their upper limits: 1.5 times the task's
# default success thresholds (`TaskConfig`: 10°, 5 cm), so that a success never needs the part
# driven into its stop. Before 2026-12-25 open states were drawn up to the limit: in 12 of the
# real-world-style suite's 64 open scenes an opened part (a drawer 5 mm from its stop) could not
# be opened by the threshold.
OPEN_STATE_HEADROOM = {"revolute": math.radians(15.0), "prismatic": 0.075}
HANDLES = ("cylindrical", "lshaped", "smooth_hold", "textured_hold")
HINGES = ("left", "right", "up", "down")
MICROWAVES = ("microwave_a", "microwave_b")
PROCEDURAL_SCENES_PER_CELL = 4
PROCEDURAL_INSTANCES_PER_CATEGORY = 2
TABLE_HEIGHT = 0.35  # m: the objects stand on a support block, as on a table.
ROBOT_STANDOFF = 0.70  # m from the object's front face to the robot's base.
# m at least from the front of the object as posed (its open parts included) to the robot's
# base axis: a tall procedural door opened flat reached through the Panda's base (a val
# Dishwasher's door ended 4 cm from it); the real-world-style scenes keep >= 0.30 m as they are.
MIN_BASE_CLEARANCE = 0.30
# Procedural objects stand on a support no higher than TABLE_HEIGHT that keeps their top at most
# this high: a Panda on the floor 0.7 m in front reaches no handle much above it (a dishwasher
# stands on the floor, a microwave on the table).
MAX_TOP_HEIGHT = 0.85
# The turned development family (`make-suite procedural --turned`): side-hinged doors of these
# categories turned a quarter about their front axis, so that the hinge is on top (a lift-up
# door, which gravity closes) or below (a drop-down door), as in the real-world-style
# cabinet's hinge=up and hinge=down cells, which the plain development suite has no likeness of.
TURNED_CATEGORIES = ("Microwave", "Safe")
TURNED_HINGES = ("up", "down")
# The handles development family (`make-suite procedural --handles`): the real-world-style
# cabinet's four handle kinds, each drawn at random in its style's ranges (not the cabinet's
# own handles) and put on the doors of held-out instances of these train categories (a
# side-hinged and a drop-down door), none of which the network saw a climbing hold on.
HANDLE_STYLES = {
    "cylindrical": "bar",
    "lshaped": "lshaped",
    "smooth_hold": "hold_smooth",
    "textured_hold": "hold_textured",
}
HANDLES_CATEGORIES = ("Microwave", "Dishwasher")


@dc.dataclass
class SceneSpec:
    name: str
    state: str  # closed | open
    cell: str  # e.g. handle=cylindrical, hinge=left, object=drawer
    object_name: str
    joint_positions: dict
    X_WO_translation: tuple
    robot_base_translation: tuple
    camera_translation: tuple
    camera_rpy_deg: tuple
    random_seed: int
    object_roll_deg: float = 0.0  # about the object's front axis (x), before it is placed


def _realworld_cells() -> list[tuple[str, str, list[str]]]:
    """(state, cell, object names cycled over its scenes) in the paper's proportions."""
    cells = []
    for handle in HANDLES:
        cells.append(("closed", f"handle={handle}", [f"cabinet_{handle}_hinge_{h}" for h in HINGES]))
    cells += [
        ("closed", "object=drawer", ["drawer"]),
        ("closed", "object=microwave", list(MICROWAVES)),
        ("closed", "object=toaster_oven", ["toaster_oven"]),
    ]
    for hinge in HINGES:
        cells.append(("open", f"hinge={hinge}", [f"cabinet_{h}_hinge_{hinge}" for h in HANDLES]))
    cells += [
        ("open", "object=drawer", ["drawer"]),
        ("open", "object=microwave", list(MICROWAVES)),
        ("open", "object=toaster_oven", ["toaster_oven"]),
        ("open", "object=cardboard_box", ["cardboard_box"]),
    ]
    return cells


def _procedural_cells(split: str, instances_per_category: int) -> list[tuple[str, str, list[str]]]:
    """A closed and an open cell per category of the split, its instances cycled."""
    cells = []
    for state in ("closed", "open"):
        for category in SPLIT_CATEGORIES[split]:
            names = [f"{category}:{seed}" for seed in instance_seeds(split, instances_per_category)]
            cells.append((state, f"category={category}", names))
    return cells


def _turned_cells(split: str, instances_per_category: int) -> list[tuple[str, str, list[str]]]:
    """A closed and an open cell per hinge placement, the turned categories' instances cycled."""
    names = [
        f"{category}:{seed}"
        for seed in instance_seeds(split, instances_per_category)
        for category in TURNED_CATEGORIES
    ]
    return [(state, f"hinge={hinge}", names) for state in ("closed", "open") for hinge in TURNED_HINGES]


def _handles_cells(split: str, instances_per_category: int) -> list[tuple[str, str, list[str]]]:
    """A closed and an open cell per real-world-style handle kind, on the handles family's
    instances (cycled), each with its door's handle replaced by one of that kind."""
    cells = []
    for state in ("closed", "open"):
        for handle, style in HANDLE_STYLES.items():
            names = [
                f"{category}:{seed}:handle_type={style}"
                for seed in instance_seeds(split, instances_per_category)
                for category in HANDLES_CATEGORIES
            ]
            cells.append((state, f"handle={handle}", names))
    return cells


def _hinge_roll_deg(metadata: dict, cell: str) -> float:
    """The quarter turn about x that puts the first vertical hinge on top (cell hinge=up) or
    below (hinge=down); 0 for any other cell."""
    if not cell.startswith("hinge="):
        return 0.0
    hinges = [j for j in metadata["joints"] if j["type"] == "revolute" and abs(j["axis"][2]) > 0.9]
    if not hinges:
        raise ValueError(f"{metadata.get('name', 'the object')} has no vertical hinge to turn")
    centre_y = 0.5 * (metadata["bbox"]["min"][1] + metadata["bbox"]["max"][1])
    side = 1.0 if hinges[0]["origin"][1] >= centre_y else -1.0  # about x, +90 deg takes +y up
    return side * (90.0 if cell == "hinge=up" else -90.0)


def _roll_x(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _turned_bbox(bbox: np.ndarray, R: np.ndarray) -> np.ndarray:
    """The axis-aligned box of a box's corners rotated by R (about the frame's origin)."""
    turned = box_corners(bbox) @ R.T
    return np.array([turned.min(axis=0), turned.max(axis=0)])


def _rpy_deg(R: np.ndarray) -> tuple:
    """Roll-pitch-yaw (deg, Drake's extrinsic x-y-z convention) of a rotation matrix."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    roll = math.atan2(R[2, 1], R[2, 2])
    yaw = math.atan2(R[1, 0], R[0, 0])
    return tuple(round(math.degrees(a), 4) + 0.0 for a in (roll, pitch, yaw))  # + 0.0: no "-0"


def _table_height(metadata: dict) -> float:
    return TABLE_HEIGHT


def _reachable_support_height(metadata: dict, height: float | None = None) -> float:
    top = float(metadata["bbox"]["max"][2]) if height is None else height
    return round(min(max(MAX_TOP_HEIGHT - top, 0.0), TABLE_HEIGHT), 3)


def _scene_specs(
    cells, scenes_per_cell: int, seed: int, support_height=_table_height, turned: bool = False
) -> list[SceneSpec]:
    rng = np.random.default_rng(seed)
    specs = []
    for state, cell, names in cells:
        for i in range(scenes_per_cell):
            object_name = names[i % len(names)]
            metadata = resolve_object(object_name).metadata
            joints = (
                sample_open_joint_state(metadata, rng, headroom=OPEN_STATE_HEADROOM)
                if state == "open"
                else {}
            )
            bbox_O = posed_bbox(metadata, joints)
            closed_bbox_O = np.array([metadata["bbox"]["min"], metadata["bbox"]["max"]], float)
            roll = _hinge_roll_deg(metadata, cell) if turned else 0.0
            if roll:
                # Boxes in the placed object's world-aligned axes; it stands centred in y on its
                # lowest corner (its frame's origin no longer marks its bottom).
                R = _roll_x(roll)
                bbox_O, closed_bbox_O = _turned_bbox(bbox_O, R), _turned_bbox(closed_bbox_O, R)
                low, high = closed_bbox_O[0], closed_bbox_O[1]
                top = _reachable_support_height(metadata, float(high[2] - low[2]))
                p_WO = np.array([0.0, -0.5 * (low[1] + high[1]), top - low[2]])
            else:
                p_WO = np.array([0.0, 0.0, support_height(metadata)])
            X_OC = sample_camera_pose(rng, bbox_O)
            base_x = max(float(closed_bbox_O[1, 0]) + ROBOT_STANDOFF, bbox_O[1, 0] + MIN_BASE_CLEARANCE)
            specs.append(
                SceneSpec(
                    name=f"{state}_{cell.split('=')[1].lower()}_{i}",
                    state=state,
                    cell=cell,
                    object_name=object_name,
                    joint_positions={k: round(float(v), 6) for k, v in sorted(joints.items())},
                    X_WO_translation=tuple(float(v) for v in p_WO),
                    robot_base_translation=(round(float(base_x), 4), 0.0, 0.0),
                    camera_translation=tuple(round(float(v), 5) for v in (X_OC[:3, 3] + p_WO)),
                    camera_rpy_deg=_rpy_deg(X_OC[:3, :3]),
                    random_seed=int(rng.integers(2**31)),
                    object_roll_deg=roll,
                )
            )
    return specs


def realworld_scene_specs(seed: int = 0) -> list[SceneSpec]:
    return _scene_specs(_realworld_cells(), SCENES_PER_CELL, seed)


# The procedural families: the development suite itself (a closed and an open cell per train
# category) and the two made to look like the real-world-style cabinet's cells.
PROCEDURAL_FAMILIES = {"categories": _procedural_cells, "turned": _turned_cells, "handles": _handles_cells}


def procedural_scene_specs(
    seed: int = 0,
    split: str = "val",
    scenes_per_cell: int = PROCEDURAL_SCENES_PER_CELL,
    instances_per_category: int = PROCEDURAL_INSTANCES_PER_CATEGORY,
    family: str = "categories",
) -> list[SceneSpec]:
    """The development suite, or one of its families (`PROCEDURAL_FAMILIES`): "turned", its
    side-hinged doors turned to hinge on top and below (`TURNED_CATEGORIES`); "handles", the
    real-world-style handle kinds on held-out doors (`HANDLE_STYLES`)."""
    if family not in PROCEDURAL_FAMILIES:
        raise ValueError(f"family must be one of {sorted(PROCEDURAL_FAMILIES)}, got {family!r}")
    cells = PROCEDURAL_FAMILIES[family](split, instances_per_category)
    turned = family == "turned"
    return _scene_specs(cells, scenes_per_cell, seed, support_height=_reachable_support_height, turned=turned)


def procedural_suite_command(
    seed: int = 0,
    split: str = "val",
    scenes_per_cell: int = PROCEDURAL_SCENES_PER_CELL,
    instances_per_category: int = PROCEDURAL_INSTANCES_PER_CATEGORY,
    family: str = "categories",
) -> str:
    """The `make-suite` arguments that write this suite (the defaults left out)."""
    words = ["procedural"]
    for flag, value, default in (
        ("--seed", seed, 0),
        ("--split", split, "val"),
        ("--scenes-per-cell", scenes_per_cell, PROCEDURAL_SCENES_PER_CELL),
        ("--instances", instances_per_category, PROCEDURAL_INSTANCES_PER_CATEGORY),
    ):
        if value != default:
            words += [flag, str(value)]
    if family != "categories":
        words.append(f"--{family}")
    return " ".join(words)


def _vec(values) -> str:
    return "[" + ", ".join(f"{float(v):.6g}" for v in values) + "]"


SUITE_TITLES = {"realworld": "Real-world-style suite", "procedural": "Procedural development suite"}


def scene_yaml(spec: SceneSpec, suite: str = "realworld", command: str | None = None) -> str:
    """The scene's YAML; its header names the `make-suite` arguments (`command`, by default
    just the suite) that write it."""
    joints = "".join(f"    {name}: {q:.6g}\n" for name, q in spec.joint_positions.items())
    return (
        f"# {SUITE_TITLES[suite]} scene {spec.name}: {spec.state} state, cell {spec.cell}.\n"
        f"# Written by `python -m aograsp_drake.scenes make-suite {command or suite}`; edit the generator, "
        "not this file.\n"
        f"random_seed: {spec.random_seed}\n"
        "object:\n"
        f"  name: {spec.object_name}\n"
        f"  pose:\n    translation: {_vec(spec.X_WO_translation)}\n"
        + (
            f"    rotation: !Rpy {{ deg: {_vec((spec.object_roll_deg, 0.0, 0.0))} }}\n"
            if spec.object_roll_deg
            else ""
        )
        + (f"  joint_positions:\n{joints}" if joints else "")
        + "robot:\n"
        f"  base_pose:\n    translation: {_vec(spec.robot_base_translation)}\n"
        "    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }\n"
        "cameras:\n"
        "  camera0:\n"
        "    X_PB:\n"
        f"      translation: {_vec(spec.camera_translation)}\n"
        f"      rotation: !Rpy {{ deg: {_vec(spec.camera_rpy_deg)} }}\n"
    )


def write_realworld_suite(out_dir: Path, seed: int = 0) -> list[Path]:
    """Writes the 120 scene YAMLs and an index (`suite.csv`: name, state, cell, object)."""
    return write_suite(out_dir, realworld_scene_specs(seed), "realworld")


def write_procedural_suite(
    out_dir: Path,
    seed: int = 0,
    split: str = "val",
    scenes_per_cell: int = PROCEDURAL_SCENES_PER_CELL,
    instances_per_category: int = PROCEDURAL_INSTANCES_PER_CATEGORY,
    family: str = "categories",
) -> list[Path]:
    """Writes the procedural development suite's (or a family's) scene YAMLs and `suite.csv`."""
    sizes = (seed, split, scenes_per_cell, instances_per_category, family)
    specs = procedural_scene_specs(*sizes)
    return write_suite(out_dir, specs, "procedural", procedural_suite_command(*sizes))


def write_suite(out_dir: Path, specs: list[SceneSpec], suite: str, command: str | None = None) -> list[Path]:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for spec in specs:
        path = out_dir / f"{spec.name}.yaml"
        path.write_text(scene_yaml(spec, suite, command))
        paths.append(path)
    index = "name,state,cell,object\n" + "".join(
        f"{s.name},{s.state},{s.cell},{s.object_name}\n" for s in specs
    )
    (out_dir / "suite.csv").write_text(index)
    return paths
