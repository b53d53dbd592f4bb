"""Generator tests: every category × 20 seeds, determinism, variety, handle graspability,
collision-geometry rules, overrides and the real-world-style set (no pydrake needed)."""

import hashlib
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

import aograsp_drake.objects as objects_package
from aograsp_drake.objects import (
    CATEGORIES,
    GENERATOR_VERSION,
    list_named_objects,
    make_named_object,
    make_object,
    parse_procedural_name,
    resolve_object,
    spec_for,
)
from aograsp_drake.objects import geometry as geo
from aograsp_drake.objects.library import cache_name
from aograsp_drake.objects.params import generator_cache_key, source_digest
from aograsp_drake.objects.parts import gravity_torque, rotate_about_axis
from aograsp_drake.objects.writer import METADATA_FILE, MODEL_FILE, metadata, object_files

SEEDS = range(20)
MIN_CLEARANCE = 0.025
HARD_CATEGORIES = {"Safe"}  # Meant to be hard: shallow handles on purpose.


def _digest(files):
    return {path: hashlib.sha256(data).hexdigest() for path, data in files.items()}


@pytest.fixture(scope="module")
def specs():
    return {(c, s): make_object(c, s) for c in CATEGORIES for s in SEEDS}


@pytest.fixture(scope="module")
def named_specs():
    return {name: make_named_object(name) for name in list_named_objects()}


def test_every_category_and_seed_generates_valid_specs(specs):
    for (category, seed), spec in specs.items():
        assert spec.category == category and spec.seed == seed
        assert spec.links[0].name == "base"
        assert len(spec.parts) >= 1, spec.name
        movable = {p.link for p in spec.parts}
        assert movable == {j.child for j in spec.joints}
        for joint in spec.joints:
            assert joint.parent == "base"
            assert np.isclose(np.linalg.norm(joint.axis), 1.0)
            limit = np.radians(30) if joint.type == "revolute" else 0.10
            assert joint.upper > limit, (spec.name, joint.name, joint.upper)
            assert joint.upper <= (np.radians(180) if joint.type == "revolute" else 0.6)
            assert joint.damping > 0
        bbox = spec.bounding_box()
        size = bbox[1] - bbox[0]
        assert abs(bbox[0][2]) < 1e-6, "objects stand on z = 0"
        assert np.all(size > 0.1) and np.all(size < 2.5), (spec.name, size)
        for link in spec.links:
            mass, _, inertia = link.mass_properties()
            assert mass > 0.005
            eigenvalues = np.linalg.eigvalsh(inertia)
            assert eigenvalues.min() > 0
            assert 2 * eigenvalues.max() <= eigenvalues.sum() * (1 + 1e-9)  # Triangle ineq.


def test_categories_have_their_paper_specific_structure(specs):
    for (category, _seed), spec in specs.items():
        kinds = {p.kind for p in spec.parts}
        axes = [j.axis for j in spec.joints]
        if category in ("Dishwasher", "Oven"):
            doors = [spec.joint(p.joint) for p in spec.parts if p.kind == "door"]
            # Bottom hinges: horizontal axis along y, springs hold them shut.
            assert all(abs(j.axis[1]) > 0.99 and j.spring_stiffness > 0 for j in doors)
            assert all(h.type.startswith("bar") or h.type == "recessed" for h in spec.handles)
        if category in ("Microwave", "Safe"):
            assert kinds == {"door"} and abs(axes[0][2]) > 0.99  # Side hinge.
        if category == "TrashCan":
            assert "lid" in kinds
        if category == "Box":
            assert kinds <= {"lid", "flap"}
        if category == "StorageFurniture":
            assert 1 <= len(spec.parts) <= 4 and kinds <= {"door", "drawer"}


def test_same_seed_gives_byte_identical_files(specs):
    for category in CATEGORIES:
        first = _digest(object_files(specs[(category, 3)]))
        again = _digest(object_files(make_object(category, 3)))
        assert first == again, category


def test_different_seeds_differ_in_size_and_handle(specs):
    for category in CATEGORIES:
        sizes = [tuple(np.round(np.ptp(specs[(category, s)].bounding_box(), axis=0), 4)) for s in SEEDS]
        assert len(set(sizes)) == len(sizes), category
        handles = [
            tuple((h.type, round(h.length, 4), round(h.clearance, 4)) for h in specs[(category, s)].handles)
            for s in SEEDS
        ]
        with_handles = [h for h in handles if h]
        assert len(with_handles) >= 6, category
        assert len(set(with_handles)) == len(with_handles), category
        assert len({h[0][0] for h in with_handles}) >= 2, f"{category}: one handle style"


def _link_mesh(link, tags):
    return trimesh.util.concatenate([c.mesh() for c in link.collisions if c.tag in tags])


def _inner(values, fraction):
    """The range of `values` without `fraction` of it at either end."""
    lo, hi = values.min(), values.max()
    return lo + fraction * (hi - lo), hi - fraction * (hi - lo)


def measured_clearance(spec, handle):
    """Free depth behind a wrap grip, or the protrusion of a pinch grip, by ray casting
    against the handle's own part (door / lid / drawer front), from the geometry alone.

    Rays come from in front of the handle along -normal over the middle of the grip; for
    each ray that hits the grip, the gap is from the grip's last (back) hit to the part.
    """
    link = spec.link(handle.link)
    body = _link_mesh(link, {"body"})
    grip = _link_mesh(link, {"grip"})
    n, u = handle.normal, handle.grasp_axis
    w = np.cross(n, u)
    along, across = grip.vertices @ u, grip.vertices @ w
    grid_u = np.linspace(*_inner(along, 0.2), 9)
    grid_w = np.linspace(*_inner(across, 0.3), 5)
    front = grip.vertices @ n
    origins = np.array([a * u + b * w + (front.max() + 0.2) * n for a in grid_u for b in grid_w])
    directions = np.tile(-n, (len(origins), 1))
    hits, ray_index, _ = grip.ray.intersects_location(origins, directions, multiple_hits=True)
    body_distance = geo.ray_distance(body, origins, -n)
    if handle.grip_style == "pinch":
        return body_distance.min() - 0.2  # From the grip's front back to the part.
    back_distance = np.full(len(origins), np.nan)
    for i in np.unique(ray_index):
        back_distance[i] = np.max((origins[i] - hits[ray_index == i]) @ n)
    gaps = body_distance - back_distance
    return np.nanmin(gaps)


def _check_handles(spec, exempt):
    for handle in spec.handles:
        clearance = measured_clearance(spec, handle)
        assert np.isclose(clearance, handle.clearance, atol=2e-3), (spec.name, handle.type)
        if not exempt:
            assert clearance >= MIN_CLEARANCE, (spec.name, handle.type, clearance)


def test_handles_have_clearance_behind_the_grip(specs, named_specs):
    for (category, _), spec in specs.items():
        _check_handles(spec, exempt=category in HARD_CATEGORIES)
    for spec in named_specs.values():
        _check_handles(spec, exempt=False)


def test_safe_handles_are_shallow(specs):
    clearances = [h.clearance for (c, _), s in specs.items() if c == "Safe" for h in s.handles]
    assert len(clearances) == len(SEEDS) and max(clearances) < MIN_CLEARANCE


def _overlap_volume(a, b):
    return (geo.to_manifold(a) ^ geo.to_manifold(b)).volume()


def test_handles_do_not_intersect_other_parts_when_closed(specs, named_specs):
    for spec in list(specs.values())[::3] + list(named_specs.values()):
        for handle in spec.handles:
            pieces = [c.mesh() for c in spec.link(handle.link).collisions if c.tag != "body"]
            for other in spec.links:
                if other.name == handle.link:
                    continue
                for piece in other.collisions:
                    other_mesh = piece.mesh()
                    for mesh in pieces:
                        lo = np.maximum(mesh.bounds[0], other_mesh.bounds[0])
                        hi = np.minimum(mesh.bounds[1], other_mesh.bounds[1])
                        if np.all(hi > lo):
                            assert _overlap_volume(mesh, other_mesh) < 1e-8, spec.name


def test_handle_force_needed_to_open_is_human_scale(specs, named_specs):
    """Bottom-hinged doors are held shut by springs, yet 10–40 N at the handle opens them."""
    for spec in list(specs.values()) + list(named_specs.values()):
        for part in spec.parts:
            joint = spec.joint(part.joint)
            if joint.type != "revolute" or not part.handles:
                continue
            angles = np.linspace(0.0, joint.upper, 50)
            spring = -joint.spring_stiffness * (angles - joint.spring_reference)
            closing = -(gravity_torque(spec.link(part.link), joint, angles) + spring)
            assert closing[0] >= -1e-9, (spec.name, "gravity must not open a closed part")
            arm = np.linalg.norm(np.cross(joint.axis, part.handles[0].center - joint.origin))
            assert closing.max() / arm < 40.0, (spec.name, closing.max() / arm)


def test_collision_geometry_is_primitive_or_declared_convex(specs, named_specs):
    for spec in list(specs.values())[::4] + list(named_specs.values()):
        sdf = object_files(spec)[MODEL_FILE].decode()
        geometries = re.findall(r"<collision .*?<geometry>(.*?)</geometry>", sdf, re.S)
        assert len(geometries) == sum(len(link.collisions) for link in spec.links)
        for geometry in geometries:
            if geometry.startswith("<mesh>"):
                assert "<drake:declare_convex/>" in geometry
            else:
                assert re.match(r"<(box|cylinder|sphere)>", geometry), geometry
        for link in spec.links:
            for piece in link.collisions:
                if piece.shape == "convex":
                    assert piece.mesh_O.is_convex


def test_metadata_describes_joints_handles_and_bbox(specs):
    spec = specs[("StorageFurniture", 5)]
    meta = metadata(spec)
    assert meta["movable_links"] == [p.link for p in spec.parts]
    assert set(meta["closed_configuration"]) == {j["name"] for j in meta["joints"]}
    for joint in meta["joints"]:
        assert joint["lower"] == joint["closed_position"] == 0.0 < joint["upper"]
        assert joint["type"] in ("revolute", "prismatic")
    for part in meta["parts"]:
        for handle in part["handles"]:
            assert np.isclose(np.dot(handle["normal"], handle["grasp_axis"]), 0.0, atol=1e-6)
            assert np.all(np.array(handle["center"]) >= np.array(meta["bbox"]["min"]) - 1e-6)
            assert np.all(np.array(handle["center"]) <= np.array(meta["bbox"]["max"]) + 1e-6)


def test_overrides_replace_only_the_named_parameter():
    plain = make_object("Microwave", 4)
    wide = make_object("Microwave", 4, width=0.59)
    assert wide.params["width"] == 0.59
    assert {k: v for k, v in wide.params.items() if k != "width"} == {
        k: v for k, v in plain.params.items() if k != "width"
    }
    knob = make_object("StorageFurniture", 4, handle_type="knob", layout="double_door")
    assert {h.type for h in knob.handles} == {"knob"} and len(knob.parts) == 2
    with pytest.raises(ValueError, match="unknown parameters"):
        make_object("Microwave", 4, wdith=0.5)
    with pytest.raises(ValueError, match="unknown category"):
        make_object("Fridge", 0)


def test_a_procedural_name_carries_parameter_overrides():
    """ "<Category>:<seed>:<name>=<value>,..." is that instance with the named parameters
    replaced (numbers read as numbers); a malformed assignment or a handle style the table
    lacks is refused by name."""
    assert parse_procedural_name("Microwave:100000") == ("Microwave", 100000, {})
    assert parse_procedural_name("Microwave:7:handle_type=hold_textured,width=0.5,shelves=2,dial=false") == (
        "Microwave",
        7,
        {"handle_type": "hold_textured", "width": 0.5, "shelves": 2, "dial": False},
    )
    assert spec_for("Microwave:7:dial=false").params["dial"] is False
    held = spec_for("Microwave:7:handle_type=hold_textured")
    assert [h.type for h in held.handles] == ["hold_textured"]
    plain = spec_for("Microwave:7")
    assert held.params["width"] == plain.params["width"] and held.params["hinge"] == plain.params["hinge"]
    # Its cache folder holds no character a file URI escapes, and is its own.
    assert cache_name("Microwave:7") == "Microwave_7"
    folders = {cache_name(f"Microwave:7:handle_type={style}") for style in ("bar", "hold_smooth")}
    assert len(folders) == 2 and not any(set(folder) & set("=:,%") for folder in folders)
    with pytest.raises(ValueError, match="overrides <name>=<value>"):
        parse_procedural_name("Microwave:7:handle_type")
    with pytest.raises(ValueError, match="'hold_smooth' is not a handle style here"):
        spec_for("Safe:7:handle_type=hold_smooth")  # Safes draw from the shallow ("hard") table.


def test_named_set_has_the_papers_21_objects(named_specs):
    names = list_named_objects()
    assert len(names) == 21 == len(set(names))
    cabinets = [n for n in names if n.startswith("cabinet_")]
    assert len(cabinets) == 16
    axis_by_hinge = {"left": [0, 0, -1], "right": [0, 0, 1], "up": [0, -1, 0], "down": [0, 1, 0]}
    for name in cabinets:
        spec = named_specs[name]
        hinge = name.rsplit("_", 1)[1]
        assert np.allclose(spec.joints[0].axis, axis_by_hinge[hinge]), name
        expected = {
            "cylindrical": "bar",
            "lshaped": "lshaped",
            "smooth": "hold_smooth",
            "textured": "hold_textured",
        }[name.split("_")[1]]
        assert [h.type for h in spec.handles] == [expected]
    assert named_specs["drawer"].joints[0].type == "prismatic"
    assert named_specs["toaster_oven"].joints[0].axis[1] > 0.99  # Bottom hinge.
    assert len(named_specs["cardboard_box"].parts) == 4
    assert named_specs["microwave_a"].handles[0].type != named_specs["microwave_b"].handles[0].type


def test_hinged_parts_open_outward():
    """Opening any hinged part moves its free edge away from the body (+x for fronts,
    +z for lids), never into it."""
    for name in [
        "cabinet_cylindrical_hinge_left",
        "cabinet_cylindrical_hinge_right",
        "cabinet_cylindrical_hinge_up",
        "cabinet_cylindrical_hinge_down",
        "microwave_a",
        "toaster_oven",
    ]:
        spec = make_named_object(name)
        joint, handle = spec.joints[0], spec.handles[0]
        moved = rotate_about_axis(handle.center - joint.origin, joint.axis, [0.3])[0]
        assert (moved - (handle.center - joint.origin))[0] > 0.01, name


def test_resolve_object_caches_atomically(tmp_path, monkeypatch):
    monkeypatch.setenv("AOGRASP_CACHE", str(tmp_path))
    files = resolve_object("Box:2")
    assert files.model_path.is_file() and files.metadata_path.name == METADATA_FILE
    assert tmp_path in files.model_path.parents
    assert files.metadata["category"] == "Box" and files.metadata["seed"] == 2
    mtime = files.model_path.stat().st_mtime_ns
    assert resolve_object("Box:2").model_path.stat().st_mtime_ns == mtime  # Not rewritten.
    written = {
        p.relative_to(files.model_path.parent): p.read_bytes()
        for p in files.model_path.parent.rglob("*")
        if p.is_file()
    }
    expected = {Path(k): v for k, v in object_files(make_object("Box", 2)).items()}
    assert written == expected
    # Two processes racing on a new object both succeed, leaving no temporary folders.
    code = "from aograsp_drake.objects import resolve_object; print(resolve_object('Safe:7').model_path)"
    runs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE) for _ in range(2)]
    outputs = [r.communicate()[0].decode().strip() for r in runs]
    assert all(r.returncode == 0 for r in runs) and outputs[0] == outputs[1]
    raced = Path(outputs[0]).parent
    assert {
        str(p.relative_to(raced)): p.read_bytes() for p in raced.rglob("*") if p.is_file()
    } == object_files(make_object("Safe", 7)), "other processes wrote the same bytes"
    leftovers = [p for p in files.model_path.parents[1].iterdir() if p.name.startswith(".")]
    assert leftovers == []


def test_the_object_cache_is_keyed_by_the_generators_code(tmp_path, monkeypatch):
    """An edit to the generator's code must not be served objects an older version cached."""
    source = Path(objects_package.__file__).parent
    copy = tmp_path / "generator"
    copy.mkdir()
    for path in source.glob("*.py"):
        (copy / path.name).write_bytes(path.read_bytes())
    assert source_digest(copy) == source_digest(source)
    (copy / "parts.py").write_bytes((copy / "parts.py").read_bytes() + b"\n# an edit\n")
    assert source_digest(copy) != source_digest(source)

    monkeypatch.setenv("AOGRASP_CACHE", str(tmp_path / "cache"))
    folder = resolve_object("Box:2").model_path.parent
    assert folder.parent.name == generator_cache_key() == f"{GENERATOR_VERSION}-{source_digest(source)}"


def test_generating_objects_never_imports_pydrake():
    code = (
        "import sys; from aograsp_drake.objects import make_object, make_named_object; "
        "from aograsp_drake.objects.writer import object_files; "
        "from aograsp_drake.objects import viewpoints, external; "
        "object_files(make_object('Oven', 1)); object_files(make_named_object('drawer')); "
        "assert not [m for m in sys.modules if m.startswith('pydrake')], 'pydrake imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)
