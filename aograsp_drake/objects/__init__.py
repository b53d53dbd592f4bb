"""Articulated object library: procedural AO-Grasp categories and the real-world-style set.

Pure Python (trimesh, manifold3d, numpy): generating objects never imports pydrake.
See README.md in this folder for the metadata schema and conventions.
"""

from aograsp_drake.objects.files import ObjectFiles
from aograsp_drake.objects.library import (
    CABINET_HANDLES,
    CATEGORIES,
    HINGES,
    list_named_objects,
    make_named_object,
    make_object,
    parse_procedural_name,
    resolve_object,
    spec_for,
)
from aograsp_drake.objects.params import GENERATOR_VERSION
from aograsp_drake.objects.spec import HandleSpec, JointSpec, ObjectSpec, PartSpec

__all__ = [
    "CABINET_HANDLES",
    "CATEGORIES",
    "GENERATOR_VERSION",
    "HINGES",
    "HandleSpec",
    "JointSpec",
    "ObjectFiles",
    "ObjectSpec",
    "PartSpec",
    "list_named_objects",
    "make_named_object",
    "make_object",
    "parse_procedural_name",
    "resolve_object",
    "spec_for",
]
