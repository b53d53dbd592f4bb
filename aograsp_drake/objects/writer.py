"""Writes an `ObjectSpec` as SDFormat + OBJ meshes + metadata JSON (byte-deterministic).

Drake specifics (checked with drake 1.51.1):
- `<effort>0</effort>` in a joint's `<limit>` keeps the parser from adding an actuator: the
  object's joints are passive.
- `<spring_stiffness>` / `<spring_reference>` in `<dynamics>` become a `RevoluteSpring`.
- `<friction>` (Coulomb joint friction) is ignored by MultibodyPlant, so it is not written;
  joint damping is the only joint loss.
- Collision meshes carry `<drake:declare_convex/>`; the rest are boxes, cylinders, spheres.
- All links are in one collision filter group that ignores itself: parts of one object
  never collide with each other (they are kept apart by joint limits and gaps), which keeps
  contact cheap and avoids jams at the closed stop.
"""

from __future__ import annotations

import json
from collections import OrderedDict
from pathlib import Path

import numpy as np
import trimesh

from aograsp_drake.objects import geometry as geo
from aograsp_drake.objects.params import GENERATOR_VERSION
from aograsp_drake.objects.spec import FRICTION, ObjectSpec

METADATA_SCHEMA_VERSION = 1
MODEL_FILE = "model.sdf"
METADATA_FILE = "metadata.json"
MESH_DIR = "meshes"


def _f(value) -> str:
    """Deterministic short float formatting (no "-0")."""
    text = f"{float(value):.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _v(values) -> str:
    return " ".join(_f(v) for v in values)


def _rounded(values, digits=6) -> list:
    return [round(float(v), digits) + 0.0 for v in np.asarray(values).ravel()]


def object_files(spec: ObjectSpec) -> dict[str, bytes]:
    """Every file of the object, relative path → bytes."""
    files: dict[str, bytes] = {}
    link_xml = []
    for link in spec.links:
        visuals = _visual_groups(link)
        visual_xml, collision_xml = [], []
        for k, (rgba, mesh) in enumerate(visuals):
            path = f"{MESH_DIR}/{link.name}_visual_{k}.obj"
            files[path] = geo.write_obj(mesh)
            visual_xml.append(
                f'      <visual name="visual_{k}">\n'
                f"        <geometry><mesh><uri>{path}</uri></mesh></geometry>\n"
                f"        <material><diffuse>{_v(rgba)}</diffuse></material>\n"
                f"      </visual>\n"
            )
        for k, piece in enumerate(link.collisions):
            mu_static, mu_dynamic = FRICTION["body" if piece.tag == "body" else "handle"]
            if piece.shape == "convex":
                path = f"{MESH_DIR}/{link.name}_collision_{k}.obj"
                files[path] = geo.write_obj(piece.mesh_O, crease_angle_deg=0.0)
                geometry = f"<mesh><uri>{path}</uri><drake:declare_convex/></mesh>"
                pose = ""
            else:
                geometry = _primitive_xml(piece)
                pose = f"        <pose>{_v(piece.p_OP)} {_v(geo.rotation_to_rpy(piece.R_OP))}</pose>\n"
            collision_xml.append(
                f'      <collision name="collision_{k}_{piece.tag}">\n{pose}'
                f"        <geometry>{geometry}</geometry>\n"
                "        <drake:proximity_properties>\n"
                f"          <drake:mu_static>{_f(mu_static)}</drake:mu_static>\n"
                f"          <drake:mu_dynamic>{_f(mu_dynamic)}</drake:mu_dynamic>\n"
                "        </drake:proximity_properties>\n"
                "      </collision>\n"
            )
        mass, com, inertia = link.mass_properties()
        link_xml.append(
            f'    <link name="{link.name}">\n'
            "      <inertial>\n"
            f"        <pose>{_v(com)} 0 0 0</pose>\n"
            f"        <mass>{_f(mass)}</mass>\n"
            "        <inertia>"
            f"<ixx>{_f(inertia[0, 0])}</ixx><ixy>{_f(inertia[0, 1])}</ixy>"
            f"<ixz>{_f(inertia[0, 2])}</ixz><iyy>{_f(inertia[1, 1])}</iyy>"
            f"<iyz>{_f(inertia[1, 2])}</iyz><izz>{_f(inertia[2, 2])}</izz></inertia>\n"
            "      </inertial>\n" + "".join(visual_xml) + "".join(collision_xml) + "    </link>\n"
        )
    joint_xml = [_joint_xml(joint) for joint in spec.joints]
    members = "".join(f"      <drake:member>{link.name}</drake:member>\n" for link in spec.links)
    sdf = (
        '<?xml version="1.0"?>\n'
        f"<!-- aograsp_drake object {spec.name}, generator version {GENERATOR_VERSION}. "
        "Frame O: origin at the bottom-centre of the body, z up, +x out of the front. "
        "Closed: every joint at q = 0; positive q opens. -->\n"
        '<sdf version="1.9" xmlns:drake="http://drake.mit.edu">\n'
        f'  <model name="{spec.name}">\n'
        + "".join(link_xml)
        + "".join(joint_xml)
        + '    <drake:collision_filter_group name="self">\n'
        + members
        + "      <drake:ignored_collision_filter_group>self"
        "</drake:ignored_collision_filter_group>\n"
        "    </drake:collision_filter_group>\n"
        "  </model>\n"
        "</sdf>\n"
    )
    files[MODEL_FILE] = sdf.encode("utf-8")
    files[METADATA_FILE] = (json.dumps(metadata(spec), indent=1, sort_keys=False) + "\n").encode()
    return files


def _visual_groups(link):
    """Visual meshes merged per colour, in order of first appearance."""
    groups: OrderedDict = OrderedDict()
    for visual in link.visuals:
        groups.setdefault(tuple(round(c, 4) for c in visual.rgba), []).append(visual.mesh_O)
    return [(rgba, trimesh.util.concatenate(meshes)) for rgba, meshes in groups.items()]


def _primitive_xml(piece) -> str:
    if piece.shape == "box":
        return f"<box><size>{_v(piece.size)}</size></box>"
    if piece.shape == "cylinder":
        return (
            f"<cylinder><radius>{_f(piece.size[0])}</radius><length>{_f(piece.size[1])}</length></cylinder>"
        )
    return f"<sphere><radius>{_f(piece.size[0])}</radius></sphere>"


def _joint_xml(joint) -> str:
    spring = ""
    if joint.spring_stiffness:
        spring = (
            f"<spring_reference>{_f(joint.spring_reference)}</spring_reference>"
            f"<spring_stiffness>{_f(joint.spring_stiffness)}</spring_stiffness>"
        )
    return (
        f'    <joint name="{joint.name}" type="{joint.type}">\n'
        f"      <parent>{joint.parent}</parent>\n"
        f"      <child>{joint.child}</child>\n"
        f"      <pose>{_v(joint.origin)} 0 0 0</pose>\n"
        "      <axis>\n"
        f'        <xyz expressed_in="__model__">{_v(joint.axis)}</xyz>\n'
        f"        <limit><lower>0</lower><upper>{_f(joint.upper)}</upper>"
        "<effort>0</effort></limit>\n"
        f"        <dynamics><damping>{_f(joint.damping)}</damping>{spring}</dynamics>\n"
        "      </axis>\n"
        "    </joint>\n"
    )


def metadata(spec: ObjectSpec) -> dict:
    """The JSON metadata (schema: aograsp_drake/objects/README.md)."""
    bbox = spec.bounding_box()
    masses = {link.name: round(link.mass_properties()[0], 4) for link in spec.links}
    return {
        "schema_version": METADATA_SCHEMA_VERSION,
        "name": spec.name,
        "category": spec.category,
        "generator_version": GENERATOR_VERSION,
        "seed": spec.seed,
        "frame": "O: origin at the bottom-centre of the body footprint, z up, +x out of the "
        "front; poses are for the closed configuration",
        "model_file": MODEL_FILE,
        "base_link": spec.links[0].name,
        "links": [link.name for link in spec.links],
        "movable_links": [part.link for part in spec.parts],
        "link_masses": masses,
        "joints": [
            {
                "name": j.name,
                "type": j.type,
                "parent": j.parent,
                "child": j.child,
                "origin": _rounded(j.origin),
                "axis": _rounded(j.axis),
                "lower": 0.0,
                "upper": round(float(j.upper), 6),
                "closed_position": 0.0,
                "damping": round(float(j.damping), 6),
                "spring_stiffness": round(float(j.spring_stiffness), 6),
                "spring_reference": round(float(j.spring_reference), 6),
            }
            for j in spec.joints
        ],
        "parts": [
            {
                "link": part.link,
                "joint": part.joint,
                "kind": part.kind,
                "bbox": _bbox_dict(spec.link(part.link)),
                "handles": [
                    {
                        "type": h.type,
                        "link": h.link,
                        "center": _rounded(h.center),
                        "normal": _rounded(h.normal),
                        "grasp_axis": _rounded(h.grasp_axis),
                        "length": round(h.length, 6),
                        "width": round(h.width, 6),
                        "depth": round(h.depth, 6),
                        "clearance": round(h.clearance, 6),
                        "grip_style": h.grip_style,
                    }
                    for h in part.handles
                ],
            }
            for part in spec.parts
        ],
        "bbox": {"min": _rounded(bbox[0]), "max": _rounded(bbox[1])},
        "closed_configuration": {j.name: 0.0 for j in spec.joints},
        "params": _jsonable(spec.params),
    }


def _bbox_dict(link) -> dict:
    vertices = np.vstack([v.mesh_O.vertices for v in link.visuals])
    return {"min": _rounded(vertices.min(axis=0)), "max": _rounded(vertices.max(axis=0))}


def _jsonable(value):
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.floating, float)):
        return round(float(value), 6)
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.bool_,)):
        return bool(value)
    return value


def write_files(files: dict[str, bytes], directory: Path):
    for relative, data in files.items():
        path = directory / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
