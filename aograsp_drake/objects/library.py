"""Public entry points: generate objects by category / name and resolve them to files."""

from __future__ import annotations

import hashlib
import json
import os
import re

from aograsp_drake import paths
from aograsp_drake.objects import categories, external
from aograsp_drake.objects.files import ObjectFiles, write_directory_atomically
from aograsp_drake.objects.params import Params, generator_cache_key, rng_for
from aograsp_drake.objects.spec import ObjectSpec
from aograsp_drake.objects.writer import METADATA_FILE, MODEL_FILE, object_files, write_files

CATEGORIES = categories.CATEGORIES
HINGES = ("left", "right", "up", "down")
CABINET_HANDLES = ("cylindrical", "lshaped", "smooth_hold", "textured_hold")


def make_object(category: str, seed: int, **overrides) -> ObjectSpec:
    """A procedural instance of one of the 7 AO-Grasp categories.

    Deterministic by (category, seed, GENERATOR_VERSION); `overrides` replace drawn
    parameters by name (e.g. width=0.5, handle_type="knob"); unknown names raise ValueError.
    """
    if category not in categories.GENERATORS:
        raise ValueError(f"unknown category {category!r}; one of {CATEGORIES}")
    P = Params(rng_for(category, seed), overrides)
    name = f"{category}_{seed}" if not overrides else f"{category}_{seed}_custom"
    return categories.GENERATORS[category](P, name, seed)


# ----------------------------------------------------------------------------------------
# The real-world-style set (the paper's hardware experiments)
# ----------------------------------------------------------------------------------------
_CABINET_BASE = dict(
    tall=False,
    width=0.46,
    depth=0.38,
    height=0.46,
    layout="door",
    wall=0.018,
    front_thickness=0.019,
    base_style="none",
    countertop=False,
    fronts_match_body=False,
    body_colour=2,
    front_colour=7,
    shelves=1,
    door_open_deg=120.0,
    door_damping=0.4,
    handle_inset=0.045,
    handle_centred=True,
)
_CABINET_HANDLES = {
    "cylindrical": dict(
        handle_type="bar", handle_length=0.14, handle_radius=0.009, handle_clearance=0.035, handle_colour=3
    ),
    "lshaped": dict(
        handle_type="lshaped",
        handle_length=0.12,
        handle_radius=0.006,
        handle_clearance=0.032,
        handle_width=0.022,
        handle_colour=1,
    ),
    "smooth_hold": dict(
        handle_type="hold_smooth",
        handle_length=0.09,
        handle_width=0.06,
        handle_clearance=0.045,
        handle_colour=1,
        handle_shape_seed=11,
    ),
    "textured_hold": dict(
        handle_type="hold_textured",
        handle_length=0.095,
        handle_width=0.062,
        handle_clearance=0.045,
        handle_colour=0,
        handle_shape_seed=23,
    ),
}
_NAMED = {
    "microwave_a": (
        "Microwave",
        dict(
            width=0.5,
            height=0.29,
            depth=0.38,
            hinge="left",
            door_fraction=0.74,
            door_thickness=0.035,
            finish="white",
            door_finish="body",
            handle_type="bar",
            handle_length=0.2,
            handle_radius=0.007,
            handle_clearance=0.032,
            handle_colour=1,
            turntable=True,
            dial=False,
        ),
    ),
    "microwave_b": (
        "Microwave",
        dict(
            width=0.56,
            height=0.33,
            depth=0.42,
            hinge="left",
            door_fraction=0.72,
            door_thickness=0.045,
            finish="steel",
            door_finish="black",
            handle_type="recessed",
            handle_length=0.15,
            handle_width=0.056,
            handle_radius=0.0055,
            handle_clearance=0.028,
            handle_colour=1,
            turntable=True,
            dial=True,
        ),
    ),
    "drawer": (
        "StorageFurniture",
        dict(
            _CABINET_BASE,
            layout="drawers",
            n_drawers=1,
            width=0.46,
            depth=0.42,
            height=0.2,
            front_colour=0,
            handle_type="bar",
            handle_length=0.16,
            handle_radius=0.007,
            handle_clearance=0.032,
            handle_colour=0,
            drawer_damping=6.0,
            drawer_travel=0.8,
        ),
    ),
    "toaster_oven": (
        "Oven",
        dict(
            width=0.46,
            height=0.27,
            depth=0.36,
            hinge="down",
            door_fraction=0.72,
            door_thickness=0.03,
            finish="black",
            door_finish="steel",
            handle_type="bar",
            handle_length=0.24,
            handle_radius=0.006,
            handle_clearance=0.03,
            handle_colour=0,
            turntable=False,
            dial=True,
            door_open_deg=88.0,
            door_damping=0.1,
        ),
    ),
    "cardboard_box": (
        "Box",
        dict(
            style="four_flaps",
            width=0.42,
            depth=0.32,
            height=0.3,
            cardboard=True,
            flap_open_deg=165.0,
            damping=0.02,
        ),
    ),
}
_NAMED_BUILDERS = {
    "Microwave": categories.microwave,
    "StorageFurniture": categories.storage_furniture,
    "Oven": categories.microwave,
    "Box": categories.box,
}
for _handle, _handle_params in _CABINET_HANDLES.items():
    for _hinge in HINGES:
        _NAMED[f"cabinet_{_handle}_hinge_{_hinge}"] = (
            "StorageFurniture",
            dict(_CABINET_BASE, hinge=_hinge, **_handle_params),
        )


def list_named_objects() -> list[str]:
    """The 21 real-world-style object names (16 cabinets, 2 microwaves, drawer, toaster
    oven, cardboard box)."""
    return list(_NAMED)


def make_named_object(name: str) -> ObjectSpec:
    if name not in _NAMED:
        raise ValueError(f"unknown object {name!r}; one of {list_named_objects()}")
    category, overrides = _NAMED[name]
    P = Params(rng_for(name, 0), overrides)
    return _NAMED_BUILDERS[category](P, name, None, category=category)


# ----------------------------------------------------------------------------------------
# Files
# ----------------------------------------------------------------------------------------
def _override_value(text: str):
    """A parameter value as written in an object name: true/false, an integer, a number, or
    else the text itself (a flag drawn as a bool must not receive the truthy text "false")."""
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def parse_procedural_name(name: str) -> tuple[str, int, dict]:
    """(category, seed, overrides) of "<Category>:<seed>" or
    "<Category>:<seed>:<parameter>=<value>[,<parameter>=<value>...]" (e.g.
    "Microwave:100000:handle_type=hold_textured": that instance with another handle)."""
    category, _, rest = name.partition(":")
    seed, _, assignments = rest.partition(":")
    if not seed.strip().isdigit():
        raise ValueError(f"{name!r}: the seed after the colon must be a non-negative integer, got {seed!r}")
    overrides = {}
    for assignment in assignments.split(",") if assignments else []:
        key, equals, value = assignment.partition("=")
        if not equals or not key.strip() or not value.strip():
            raise ValueError(
                f"{name!r}: after the seed come parameter overrides <name>=<value>, "
                f"comma-separated; got {assignment!r}"
            )
        overrides[key.strip()] = _override_value(value.strip())
    return category, int(seed), overrides


def spec_for(name: str) -> ObjectSpec:
    """The spec behind a real-world name or a procedural one (`parse_procedural_name`)."""
    if ":" in name:
        category, seed, overrides = parse_procedural_name(name)
        return make_object(category, seed, **overrides)
    return make_named_object(name)


def cache_name(name: str) -> str:
    """The cache folder of an object name: ":" spelled "_"; a name with characters a file URI
    would escape (an override's "=") has them spelled "-" and a hash of the name appended, so
    two names never share a folder."""
    plain = name.replace(":", "_")
    safe = re.sub(r"[^A-Za-z0-9_.-]", "-", plain)
    return plain if safe == plain else f"{safe}-{hashlib.sha1(name.encode()).hexdigest()[:8]}"


def resolve_object(name: str) -> ObjectFiles:
    """Files of a real-world-style object (`name`), a category instance ("Microwave:3"), or
    an existing path: a URDF/SDF (metadata JSON beside it, or derived from a URDF) or a
    PartNet-Mobility-style folder (see `objects.external`).

    Generated on first use into `paths.cache_dir("objects", generator_cache_key(), name)` (with
    ":" spelled "_"). Writing goes to a temporary sibling directory renamed into place, so
    concurrent processes never see half-written files.
    """
    if os.path.exists(name):  # Bring your own: a URDF/SDF file or a PartNet-Mobility folder.
        if os.path.isdir(name):
            return external.load_partnet_mobility(name)
        return external.load_model(name)
    root = paths.cache_dir("objects", generator_cache_key())
    final = root / cache_name(name)
    write_directory_atomically(
        final,
        lambda directory: write_files(object_files(spec_for(name)), directory),
        done=(final / METADATA_FILE).exists,
    )
    metadata_path = final / METADATA_FILE
    return ObjectFiles(
        name=name,
        model_path=final / MODEL_FILE,
        metadata_path=metadata_path,
        metadata=json.loads(metadata_path.read_text()),
    )
