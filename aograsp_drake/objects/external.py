"""Bring your own object: a URDF/SDF with metadata, or a PartNet-Mobility-style folder.

- `load_model(model_path, metadata_path=None)`: a user's URDF or SDFormat file. With a
  metadata JSON (schema in README.md) it is used as is; a URDF without one gets metadata
  derived from its joints and geometry (written to the cache; the model file is untouched).
  The model's root link frame is taken as the object frame O.
- `load_partnet_mobility(folder)`: `mobility.urdf` + part meshes (+ optional
  `mobility_v2.json` semantics, `meta.json` category). The URDF is rewritten into the cache:
  a new root link `base` at O (bottom-centre of the closed object, z up as in SAPIEN's
  PartNet-Mobility convention, rotated by `yaw_deg` so the front faces +x), collision
  geometry from a convex decomposition of each link's meshes (coacd when installed, else
  vhacdx, else one hull per connected component), inertias from that geometry, and
  joints flipped where needed so that q = 0 is closed and positive q opens.

Pure Python (no pydrake).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from aograsp_drake import paths
from aograsp_drake.objects import geometry as geo
from aograsp_drake.objects.files import ObjectFiles, hash_files, write_directory_atomically
from aograsp_drake.objects.params import generator_cache_key

EXTERNAL_VERSION = "1"
DEFAULT_DENSITY = 500.0
DEFAULT_DAMPING = 0.5


def _rpy_to_matrix(rpy) -> np.ndarray:
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    Ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    Rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def _origin(element) -> np.ndarray:
    """X_PC of a URDF <origin> child (identity if absent)."""
    origin = element.find("origin") if element is not None else None
    xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()] if origin is not None else [0] * 3
    rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()] if origin is not None else [0] * 3
    return geo.homogeneous(_rpy_to_matrix(rpy), xyz)


@dataclass
class UrdfJoint:
    name: str
    type: str
    parent: str
    child: str
    X_PJ: np.ndarray
    axis: np.ndarray
    lower: float
    upper: float
    element: ET.Element = field(repr=False)


def parse_urdf(path: Path):
    """(tree, links by name, joints) of a URDF file."""
    tree = ET.parse(path)
    robot = tree.getroot()
    links = {link.get("name"): link for link in robot.findall("link")}
    joints = []
    for joint in robot.findall("joint"):
        axis = joint.find("axis")
        limit = joint.find("limit")
        kind = joint.get("type")
        lower = float(limit.get("lower", 0.0)) if limit is not None else 0.0
        upper = float(limit.get("upper", 0.0)) if limit is not None else 0.0
        if kind == "continuous":
            lower, upper = 0.0, 2 * np.pi
        joints.append(
            UrdfJoint(
                name=joint.get("name"),
                type=kind,
                parent=joint.find("parent").get("link"),
                child=joint.find("child").get("link"),
                X_PJ=_origin(joint),
                axis=geo.unit([float(v) for v in axis.get("xyz").split()])
                if axis is not None
                else np.array([1.0, 0, 0]),
                lower=lower,
                upper=upper,
                element=joint,
            )
        )
    return tree, links, joints


def link_poses(links, joints) -> tuple[str, dict]:
    """(root link, X_RL of every link at q = 0 in the root frame R)."""
    children = {j.child for j in joints}
    root = next(name for name in links if name not in children)
    poses = {root: np.eye(4)}
    pending = list(joints)
    while pending:
        progressed = False
        for joint in list(pending):
            if joint.parent in poses:
                poses[joint.child] = poses[joint.parent] @ joint.X_PJ
                pending.remove(joint)
                progressed = True
        if not progressed:
            raise ValueError("URDF joints do not form a tree")
    return root, poses


def _link_meshes(link, base_dir: Path, kinds=("collision", "visual")) -> list[trimesh.Trimesh]:
    """Meshes of a URDF link in the link frame: its collision geometry, else its visuals."""
    for kind in kinds:
        meshes = []
        for element in link.findall(kind):
            geometry = element.find("geometry")
            X_LG = _origin(element)
            mesh = _geometry_mesh(geometry, base_dir)
            if mesh is not None:
                mesh.apply_transform(X_LG)
                meshes.append(mesh)
        if meshes:
            return meshes
    return []


def _geometry_mesh(geometry, base_dir: Path):
    if geometry is None:
        return None
    if (m := geometry.find("mesh")) is not None:
        loaded = trimesh.load(
            base_dir / m.get("filename").replace("package://", ""), force="mesh", process=False
        )
        scale = [float(v) for v in m.get("scale", "1 1 1").split()]
        loaded.apply_scale(scale)
        return loaded
    if (b := geometry.find("box")) is not None:
        return geo.box_mesh([float(v) for v in b.get("size").split()])
    if (c := geometry.find("cylinder")) is not None:
        return geo.cylinder_mesh(float(c.get("radius")), float(c.get("length")))
    if (s := geometry.find("sphere")) is not None:
        return geo.sphere_mesh(float(s.get("radius")))
    return None


def derive_metadata(
    name, links, joints, base_dir: Path, X_OR=np.eye(4), category="External", semantics=None
) -> dict:
    """Metadata (README schema) from URDF joints and geometry; poses in O = X_OR · root."""
    _, poses = link_poses(links, joints)
    vertices = []
    for link_name, link in links.items():
        for mesh in _link_meshes(link, base_dir, kinds=("visual", "collision")):
            X_OL = X_OR @ poses[link_name]
            vertices.append(trimesh.transform_points(mesh.vertices, X_OL))
    vertices = np.vstack(vertices) if vertices else np.zeros((1, 3))
    movable = [j for j in joints if j.type in ("revolute", "prismatic", "continuous")]
    kinds = semantics or {}
    meta_joints, parts = [], []
    for joint in movable:
        X_OJ = X_OR @ poses[joint.parent] @ joint.X_PJ
        closed = 0.0 if joint.lower <= 0.0 <= joint.upper else joint.lower
        meta_joints.append(
            {
                "name": joint.name,
                "type": "prismatic" if joint.type == "prismatic" else "revolute",
                "parent": joint.parent,
                "child": joint.child,
                "origin": [round(float(v), 6) for v in X_OJ[:3, 3]],
                "axis": [round(float(v), 6) for v in X_OJ[:3, :3] @ joint.axis],
                "lower": joint.lower,
                "upper": joint.upper,
                "closed_position": closed,
                "damping": DEFAULT_DAMPING,
                "spring_stiffness": 0.0,
                "spring_reference": 0.0,
            }
        )
        kind = kinds.get(joint.child) or ("drawer" if joint.type == "prismatic" else "door")
        parts.append({"link": joint.child, "joint": joint.name, "kind": kind, "handles": []})
    return {
        "schema_version": 1,
        "name": name,
        "category": category,
        "generator_version": f"external-{EXTERNAL_VERSION}",
        "seed": None,
        "frame": "O: origin at the bottom-centre of the closed object, z up",
        "base_link": "base" if "base" in links else next(iter(links)),
        "links": list(links),
        "movable_links": [p["link"] for p in parts],
        "link_masses": {},
        "joints": meta_joints,
        "parts": parts,
        "bbox": {
            "min": [round(float(v), 6) for v in vertices.min(axis=0)],
            "max": [round(float(v), 6) for v in vertices.max(axis=0)],
        },
        "closed_configuration": {j["name"]: j["closed_position"] for j in meta_joints},
        "params": {},
    }


# ----------------------------------------------------------------------------------------
# Convex decomposition
# ----------------------------------------------------------------------------------------
def convex_decomposition(mesh: trimesh.Trimesh, method="auto", max_pieces=16):
    """Convex pieces (trimesh hulls) covering `mesh`.

    method: "coacd" | "vhacd" | "components" (one hull per connected component, exact
    for meshes made of convex parts) | "auto" (coacd if installed, else vhacdx, else
    components).
    """
    if method == "auto":
        method = next(
            (m for m, module in (("coacd", "coacd"), ("vhacd", "vhacdx")) if _importable(module)),
            "components",
        )
    if method == "coacd":
        import coacd

        coacd.set_log_level("error")
        # Lighter search than coacd's defaults: still tens of seconds per part (cached).
        pieces = coacd.run_coacd(
            coacd.Mesh(mesh.vertices, mesh.faces),
            threshold=0.05,
            max_convex_hull=max_pieces,
            mcts_iterations=60,
            preprocess_resolution=30,
            seed=0,
        )
        return [trimesh.convex.convex_hull(v) for v, _ in pieces]
    if method == "vhacd":
        import vhacdx

        pieces = vhacdx.compute_vhacd(
            np.asarray(mesh.vertices, float),
            np.asarray(mesh.faces, np.uint32),
            maxConvexHulls=max_pieces,
            resolution=100000,
        )
        return [trimesh.convex.convex_hull(v) for v, _ in pieces]
    if method == "components":
        parts = mesh.split(only_watertight=False) if len(mesh.faces) else []
        return [trimesh.convex.convex_hull(p.vertices) for p in parts if len(p.vertices) >= 4]
    raise ValueError(f"unknown decomposition method {method!r}")


def _importable(module) -> bool:
    import importlib.util

    return importlib.util.find_spec(module) is not None


# ----------------------------------------------------------------------------------------
# Loaders
# ----------------------------------------------------------------------------------------
def load_model(model_path, metadata_path=None, name=None):
    """ObjectFiles for a user's URDF/SDF; metadata from `metadata_path` or derived (URDF)."""
    model_path = Path(model_path).resolve()
    name = name or model_path.stem
    if metadata_path is None and model_path.with_suffix(".json").exists():
        metadata_path = model_path.with_suffix(".json")
    if metadata_path is not None:
        metadata_path = Path(metadata_path).resolve()
        metadata = json.loads(metadata_path.read_text())
        missing = {"joints", "parts", "bbox"} - set(metadata)
        if missing:
            raise ValueError(f"{metadata_path}: metadata lacks {sorted(missing)}")
        return ObjectFiles(name, model_path, metadata_path, metadata)
    if model_path.suffix.lower() != ".urdf":
        raise ValueError(f"{model_path}: an SDFormat model needs a metadata JSON")
    _, links, joints = parse_urdf(model_path)
    key = hash_files([model_path])
    final = paths.cache_dir("objects", "external", generator_cache_key()) / f"{name}-{key}"

    def write(directory):
        meta = derive_metadata(name, links, joints, model_path.parent)
        (directory / "metadata.json").write_text(json.dumps(meta, indent=1) + "\n")

    write_directory_atomically(final, write, done=(final / "metadata.json").exists)
    metadata_path = final / "metadata.json"
    return ObjectFiles(name, model_path, metadata_path, json.loads(metadata_path.read_text()))


def _semantics(folder: Path) -> dict:
    """link name → part kind from mobility_v2.json (PartNet-Mobility), if present."""
    path = folder / "mobility_v2.json"
    if not path.exists():
        return {}
    kinds = {}
    for entry in json.loads(path.read_text()):
        label = str(entry.get("name", "")).lower()
        kind = next((k for k in ("drawer", "lid", "door", "flap") if k in label), None)
        if kind is None and entry.get("joint") == "slider":
            kind = "drawer"
        if kind is not None:
            kinds[f"link_{entry['id']}"] = kind
    return kinds


def load_partnet_mobility(folder, name=None, yaw_deg=0.0, decomposition="auto", density=DEFAULT_DENSITY):
    """ObjectFiles for a PartNet-Mobility-style folder (see the module docstring)."""
    folder = Path(folder).resolve()
    urdf = folder / "mobility.urdf"
    name = name or f"partnet_{folder.name}"
    meshes = [p for p in folder.rglob("*") if p.suffix.lower() in (".obj", ".stl", ".dae")]
    key = hash_files([urdf] + meshes) + f"-{decomposition}-{yaw_deg:g}"
    final = paths.cache_dir("objects", "external", generator_cache_key()) / f"{name}-{key}"

    def write(directory):
        _write_partnet(folder, urdf, name, directory, yaw_deg, decomposition, density)

    write_directory_atomically(final, write, done=(final / "metadata.json").exists)
    metadata_path = final / "metadata.json"
    return ObjectFiles(name, final / "model.urdf", metadata_path, json.loads(metadata_path.read_text()))


def _write_partnet(folder, urdf, name, out: Path, yaw_deg, decomposition, density):
    tree, links, joints = parse_urdf(urdf)
    root, poses = link_poses(links, joints)
    # O: bottom-centre of the closed object's bounding box, z up, front turned to +x.
    R_OR = _rpy_to_matrix([0, 0, np.radians(yaw_deg)])
    vertices = np.vstack(
        [
            trimesh.transform_points(m.vertices, poses[n])
            for n, link in links.items()
            for m in _link_meshes(link, folder, kinds=("visual", "collision"))
        ]
    )
    vertices = vertices @ R_OR.T
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    X_OR = geo.homogeneous(R_OR, -np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]]))
    robot = tree.getroot()
    robot.set("name", name)
    robot.set("xmlns:drake", "http://drake.mit.edu")
    (out / "collision").mkdir(parents=True)
    for link_name, link in links.items():
        pieces = []
        for mesh in _link_meshes(link, folder):
            pieces += convex_decomposition(mesh, decomposition)
        for element in link.findall("collision") + link.findall("inertial"):
            link.remove(element)
        for element in link.findall("visual"):  # Visuals keep the user's meshes.
            m = element.find("geometry/mesh")
            if m is not None:
                m.set("filename", str((folder / m.get("filename")).resolve()))
        for k, piece in enumerate(pieces):
            path = out / "collision" / f"{link_name}_{k}.obj"
            path.write_bytes(geo.write_obj(piece, crease_angle_deg=0.0))
            collision = ET.SubElement(link, "collision", name=f"collision_{k}")
            mesh = ET.SubElement(
                ET.SubElement(collision, "geometry"), "mesh", filename=f"collision/{path.name}"
            )
            ET.SubElement(mesh, "drake:declare_convex")
        if pieces:
            _add_inertial(link, pieces, density)
    for joint in joints:
        if joint.type in ("revolute", "prismatic", "continuous"):
            _normalise_joint(joint)
    base_name = "base"
    if root == base_name:  # Free the name "base" for the new root at O.
        for element in robot.iter():
            if element.tag in ("parent", "child") and element.get("link") == root:
                element.set("link", "partnet_root")
        links[root].set("name", "partnet_root")
        root = "partnet_root"
    ET.SubElement(robot, "link", name=base_name)
    fixed = ET.SubElement(robot, "joint", name="base_to_partnet", type="fixed")
    rpy = geo.rotation_to_rpy(X_OR[:3, :3])
    ET.SubElement(
        fixed, "origin", xyz=" ".join(f"{v:.6f}" for v in X_OR[:3, 3]), rpy=" ".join(f"{v:.6f}" for v in rpy)
    )
    ET.SubElement(fixed, "parent", link=base_name)
    ET.SubElement(fixed, "child", link=root)
    tree.write(out / "model.urdf", encoding="unicode")
    _, links, joints = parse_urdf(out / "model.urdf")
    meta_file = folder / "meta.json"
    category = (
        json.loads(meta_file.read_text()).get("model_cat", "External") if meta_file.exists() else "External"
    )
    meta = derive_metadata(name, links, joints, folder, category=category, semantics=_semantics(folder))
    meta["model_file"] = "model.urdf"
    (out / "metadata.json").write_text(json.dumps(meta, indent=1) + "\n")


def _add_inertial(link, pieces, density):
    second = np.zeros((3, 3))
    props = []
    for piece in pieces:
        piece = piece.copy()
        piece.density = density
        props.append((piece.mass, np.asarray(piece.center_mass), np.asarray(piece.moment_inertia)))
    mass_total = sum(m for m, _, _ in props)
    com = sum(m * c for m, c, _ in props) / mass_total
    for m, c, I in props:
        d = c - com
        second += I + m * (d @ d * np.eye(3) - np.outer(d, d))
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "origin", xyz=" ".join(f"{v:.6f}" for v in com), rpy="0 0 0")
    ET.SubElement(inertial, "mass", value=f"{mass_total:.6f}")
    ET.SubElement(
        inertial,
        "inertia",
        ixx=f"{second[0, 0]:.8f}",
        ixy=f"{second[0, 1]:.8f}",
        ixz=f"{second[0, 2]:.8f}",
        iyy=f"{second[1, 1]:.8f}",
        iyz=f"{second[1, 2]:.8f}",
        izz=f"{second[2, 2]:.8f}",
    )


def _normalise_joint(joint: UrdfJoint):
    """Makes q = 0 closed and positive q open: if the closed limit (the one nearest 0) is
    the upper one, flip the axis and the limits. Adds damping if there is none."""
    element = joint.element
    limit = element.find("limit")
    if joint.type == "continuous":
        element.set("type", "revolute")
        limit = limit if limit is not None else ET.SubElement(element, "limit")
        limit.set("lower", "0")
        limit.set("upper", f"{2 * np.pi:.6f}")
    elif limit is not None and joint.upper <= 0.0 and joint.lower < 0.0:
        axis = element.find("axis")
        axis.set("xyz", " ".join(f"{-v:.6f}" for v in joint.axis))
        limit.set("lower", f"{-joint.upper:.6f}")
        limit.set("upper", f"{-joint.lower:.6f}")
    if element.find("dynamics") is None:
        ET.SubElement(element, "dynamics", damping=f"{DEFAULT_DAMPING}")
