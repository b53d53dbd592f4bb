"""Small geometry helpers for the object generator: primitive meshes, poses, OBJ writing.

Pure numpy / trimesh / manifold3d (no pydrake), so objects can be generated anywhere.
All meshes here are `trimesh.Trimesh` with vertices in the object frame O unless a name
says otherwise.
"""

from __future__ import annotations

import io

import manifold3d
import numpy as np
import trimesh

# Tessellation of round primitives in visual meshes. Fixed so output bytes never change.
CYLINDER_SECTIONS = 32
SPHERE_SUBDIVISIONS = 2


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def rotation_from_axes(x_axis, y_axis) -> np.ndarray:
    """R whose columns are x, y and z = x × y (x and y must be orthonormal)."""
    x_axis, y_axis = unit(x_axis), unit(y_axis)
    return np.column_stack([x_axis, y_axis, np.cross(x_axis, y_axis)])


def rotation_z_to(axis) -> np.ndarray:
    """A rotation taking local +z to `axis` (used for cylinders, whose axis is local z)."""
    z = unit(axis)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = unit(np.cross(helper, z))
    return np.column_stack([x, np.cross(z, x), z])


def rotation_to_rpy(R) -> np.ndarray:
    """SDFormat roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix."""
    R = np.asarray(R, dtype=float)
    pitch = np.arctan2(-R[2, 0], np.hypot(R[0, 0], R[1, 0]))
    if np.hypot(R[0, 0], R[1, 0]) < 1e-9:  # Gimbal lock: put everything into roll.
        roll = np.arctan2(-R[1, 2], R[1, 1])
        yaw = 0.0
    else:
        roll = np.arctan2(R[2, 1], R[2, 2])
        yaw = np.arctan2(R[1, 0], R[0, 0])
    rpy = np.array([roll, pitch, yaw])
    rpy[np.abs(rpy) < 1e-12] = 0.0  # Avoid "-0" in files.
    return rpy


def homogeneous(R, p) -> np.ndarray:
    X = np.eye(4)
    X[:3, :3] = R
    X[:3, 3] = p
    return X


def box_mesh(size, R=np.eye(3), p=np.zeros(3)) -> trimesh.Trimesh:
    return trimesh.creation.box(extents=np.asarray(size, float), transform=homogeneous(R, p))


def cylinder_mesh(radius, length, R=np.eye(3), p=np.zeros(3)) -> trimesh.Trimesh:
    return trimesh.creation.cylinder(
        radius=radius, height=length, sections=CYLINDER_SECTIONS, transform=homogeneous(R, p)
    )


def sphere_mesh(radius, p=np.zeros(3)) -> trimesh.Trimesh:
    mesh = trimesh.creation.icosphere(subdivisions=SPHERE_SUBDIVISIONS, radius=radius)
    mesh.apply_translation(p)
    return mesh


def to_manifold(mesh: trimesh.Trimesh) -> manifold3d.Manifold:
    return manifold3d.Manifold(
        manifold3d.Mesh(
            vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
            tri_verts=np.asarray(mesh.faces, dtype=np.uint32),
        )
    )


def from_manifold(manifold: manifold3d.Manifold) -> trimesh.Trimesh:
    out = manifold.to_mesh()
    return trimesh.Trimesh(
        vertices=np.asarray(out.vert_properties[:, :3], dtype=float),
        faces=np.asarray(out.tri_verts, dtype=np.int64),
        process=False,
    )


def subtract(mesh: trimesh.Trimesh, cutters: list[trimesh.Trimesh]) -> trimesh.Trimesh:
    """Boolean difference (manifold3d); used for pockets cut into door panels."""
    result = to_manifold(mesh)
    for cutter in cutters:
        result = result - to_manifold(cutter)
    return from_manifold(result)


def superellipse_ring(radii, exponent, n, phase_noise=None) -> np.ndarray:
    """n points (2D) of a superellipse |x/a|^e + |y/b|^e = 1, optionally with radial noise."""
    theta = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    c, s = np.cos(theta), np.sin(theta)
    r = (np.abs(c) ** exponent + np.abs(s) ** exponent) ** (-1.0 / exponent)
    if phase_noise is not None:
        r = r * phase_noise(theta)
    return np.column_stack([radii[0] * r * c, radii[1] * r * s])


def climbing_hold_mesh(rng: np.random.Generator, footprint, height, flare, textured: bool):
    """A climbing hold in its local frame H: base on the plane x = 0, protruding along +x.

    The hold flares outward (outer rim larger than the base) so fingers find an undercut,
    and its outline is irregular (low-frequency radial noise). Returns (visual_mesh,
    convex_hull_mesh). The smooth hold's visual is its own convex hull; the textured one
    carries random bumps of a few millimetres, and its collider is the hull of the bumps.
    """
    harmonics = rng.uniform(-1.0, 1.0, size=(3, 2)) * np.array([[0.10], [0.06], [0.04]])
    phase = rng.uniform(0.0, 2.0 * np.pi, size=3)

    def noise(theta):
        k = np.arange(2, 5)[:, None]
        return 1.0 + np.sum(
            harmonics[:, :1] * np.cos(k * theta + phase[:, None]) + harmonics[:, 1:] * np.sin(k * theta),
            axis=0,
        )

    # Profile: (depth fraction along +x, radial scale): narrow base, wide belly, domed top.
    profile = np.array(
        [
            [0.00, 1.00],
            [0.15, 1.00 + 0.5 * flare],
            [0.40, 1.0 + flare],
            [0.65, 1.0 + flare],
            [0.82, 0.85 + 0.7 * flare],
            [0.93, 0.6],
            [1.00, 0.25],
        ]
    )
    ring = superellipse_ring(footprint, 2.4, 36, noise)
    # Slight asymmetric lean so the dome is not centred on the base.
    lean = rng.uniform(-0.15, 0.15, size=2) * np.asarray(footprint)
    points = [np.column_stack([np.full(len(ring), h * height), ring * s + lean * h]) for h, s in profile]
    points = np.vstack(points)
    hull = trimesh.convex.convex_hull(points)
    if not textured:
        return hull, hull
    visual = hull.subdivide().subdivide()
    visual = trimesh.Trimesh(visual.vertices, visual.faces, process=True)
    n_bumps = 60
    centres = rng.normal(size=(n_bumps, 3))
    centres /= np.linalg.norm(centres, axis=1, keepdims=True)
    bump_height = rng.uniform(0.0015, 0.004, size=n_bumps)
    bump_width = rng.uniform(0.18, 0.35, size=n_bumps)  # In units of the unit sphere.
    centre_of_hull = hull.vertices.mean(axis=0)
    directions = visual.vertices - centre_of_hull
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    # Bumps live on the exposed surface only (not on the flat base at x = 0).
    exposed = visual.vertices[:, 0] > 0.003
    cos_dist = directions @ centres.T
    offsets = np.sum(bump_height * np.exp((cos_dist - 1.0) / (bump_width**2 / 2)), axis=1)
    offsets *= exposed
    normals = visual.vertex_normals
    vertices = visual.vertices + normals * offsets[:, None]
    visual = trimesh.Trimesh(vertices, visual.faces, process=False)
    return visual, trimesh.convex.convex_hull(vertices)


def mushroom_knob_mesh(stem_radius, stem_length, head_radius, head_thickness):
    """Knob in its local frame H (base at x = 0, protruding along +x): head hull only.

    The head is a rounded disc (convex); the stem is a separate cylinder.
    """
    theta = np.linspace(0.0, 2.0 * np.pi, CYLINDER_SECTIONS, endpoint=False)
    rings = []
    # Back of the head flat, front domed.
    for fraction, scale in [(0.0, 0.92), (0.12, 1.0), (0.55, 1.0), (0.8, 0.9), (1.0, 0.6)]:
        x = stem_length + fraction * head_thickness
        r = head_radius * scale
        rings.append(np.column_stack([np.full_like(theta, x), r * np.cos(theta), r * np.sin(theta)]))
    return trimesh.convex.convex_hull(np.vstack(rings))


def write_obj(mesh: trimesh.Trimesh, crease_angle_deg: float = 35.0) -> bytes:
    """OBJ bytes with normals, deterministic formatting, no material file.

    Corners whose vertex normal is within `crease_angle_deg` of the face normal are smooth;
    the others (box edges) take the face normal, so boxes look flat and holds look round.
    """
    vertices = np.asarray(mesh.vertices, dtype=float)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    face_normals = np.asarray(mesh.face_normals, dtype=float)
    vertex_normals = np.asarray(mesh.vertex_normals, dtype=float)
    corner_vertex_normals = vertex_normals[faces]  # (F, 3, 3)
    smooth = np.einsum("fcj,fj->fc", corner_vertex_normals, face_normals) > np.cos(
        np.radians(crease_angle_deg)
    )
    corner_normals = np.where(smooth[..., None], corner_vertex_normals, face_normals[:, None, :])
    corner_normals = np.round(corner_normals.reshape(-1, 3), 4) + 0.0  # "+ 0.0" kills -0.
    unique_normals, normal_index = np.unique(corner_normals, axis=0, return_inverse=True)
    normal_index = normal_index.reshape(-1, 3)
    out = io.StringIO()
    out.write("# aograsp_drake generated mesh\n")
    np.savetxt(out, np.round(vertices, 6) + 0.0, fmt="v %.6f %.6f %.6f")
    np.savetxt(out, unique_normals, fmt="vn %.4f %.4f %.4f")
    corners = np.stack([faces + 1, normal_index + 1], axis=-1).reshape(len(faces), 6)
    np.savetxt(out, corners, fmt="f %d//%d %d//%d %d//%d")
    return out.getvalue().encode("ascii")


def ray_distance(mesh: trimesh.Trimesh, origins, direction) -> np.ndarray:
    """Distance along `direction` from each origin to the first hit on `mesh` (inf if none)."""
    origins = np.atleast_2d(np.asarray(origins, dtype=float))
    directions = np.tile(unit(direction), (len(origins), 1))
    locations, index_ray, _ = mesh.ray.intersects_location(origins, directions, multiple_hits=True)
    distances = np.full(len(origins), np.inf)
    if len(index_ray):
        d = np.einsum("ij,ij->i", locations - origins[index_ray], directions[index_ray])
        valid = d > -1e-9
        np.minimum.at(distances, index_ray[valid], d[valid])
    return distances
