"""Candidate 6-DoF grasps X_OG on an object's surface in one joint state (numpy + trimesh).

Positions: uniform over the whole surface (every part alike: whether a part is movable never
decides what is kept; labels come only from simulation), plus extra density along sharp
edges (door and lid rims, panel edges, handle outlines) and around the metadata handles, where
positives are rare under uniform sampling.

Orientations (G as in docs/conventions.md: +z_G approach, +y_G closing axis):
- `aligned`: approach along the inward normal, fingers closing across the local thin
  direction (across a bar, across a panel's thickness at an edge), a little roll jitter;
- `random`: approach along the inward normal tilted by up to `max_tilt_deg` in a random
  direction, random roll (teaches which orientations fail);
- `pinch`: fingers closing along the normal, approach within the tangent plane (grips a thin
  panel or flap from its side);
- `handle`: the metadata handle frame (approach -normal, close across the grip), jittered
  along the grip, in position and roll.
The TCP goes at the surface point moved along the approach by `push_in_range` (pushed in, the
pads' centres straddle thin parts; a little out, fingertips pinch protruding parts); the *grasp
point* recorded for the heatmap is the surface point itself, where the cloud's points are.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
import trimesh
from scipy.spatial import cKDTree

SOURCES = ("uniform", "edge", "part_edge", "handle_region", "handle")
ORIENTATIONS = ("aligned", "random", "pinch", "handle")


@dc.dataclass
class SamplingConfig:
    """How candidate grasps are drawn for one object state."""

    num_grasps: int = 300
    # Shares of the position sources (renormalised over the sources an object has).
    uniform_fraction: float = 0.3
    edge_fraction: float = 0.2  # sharp mesh edges
    part_edge_fraction: float = 0.25  # rims of the metadata parts' boxes (door, lid edges)
    handle_fraction: float = 0.25  # half from the handle frames, half on the surface around them
    # Shares of the orientation modes for surface (uniform / edge / handle-region) points.
    aligned_fraction: float = 0.5
    pinch_fraction: float = 0.2  # the rest: random
    max_tilt_deg: float = 30.0
    aligned_roll_jitter_deg: float = 10.0
    # TCP offset along the approach from the surface point (m): positive pushes it in, negative
    # leaves a stand-off (fingertip pinches of protruding parts).
    push_in_range: tuple = (-0.01, 0.015)
    # Edges: adjacent faces meeting at more than this angle.
    edge_angle_deg: float = 45.0
    # Edge grasps: TCP moved from the edge across the panel by up to this (m), about the
    # thickness of doors and lids, so the pads straddle the panel.
    edge_inset_max: float = 0.035
    # Around a handle: surface points within this distance of its centre.
    handle_region_radius: float = 0.06
    handle_position_jitter: float = 0.008
    handle_roll_jitter_deg: float = 15.0
    # Density of the surface samples the thin direction is estimated from (points per m^2,
    # capped), and how many of them make a neighbourhood.
    dense_points_per_m2: float = 40000.0
    max_dense_points: int = 60000
    neighbourhood_size: int = 24


@dc.dataclass
class GraspCandidates:
    X_OG: np.ndarray  # (T, 4, 4)
    p_OS: np.ndarray  # (T, 3) the surface (grasp) point of each candidate
    source: np.ndarray  # (T,) str, one of SOURCES
    orientation: np.ndarray  # (T,) str, one of ORIENTATIONS

    def __len__(self) -> int:
        return self.X_OG.shape[0]


def _normalise(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def _any_perpendicular(n: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each row of n (N, 3)."""
    helper = np.where(np.abs(n[:, 2:3]) < 0.9, [[0.0, 0.0, 1.0]], [[1.0, 0.0, 0.0]])
    return _normalise(np.cross(helper, n))


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rows of v rotated by `angle` about the unit rows of `axis` (Rodrigues, vectorised)."""
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    return v * c + np.cross(axis, v) * s + axis * np.sum(axis * v, axis=1, keepdims=True) * (1 - c)


def frames_from_axes(p_OG: np.ndarray, z_G: np.ndarray, y_hint: np.ndarray) -> np.ndarray:
    """(N, 4, 4) poses with approach z_G and closing axis y_hint made perpendicular to it."""
    z_G = _normalise(z_G)
    y_G = y_hint - z_G * np.sum(y_hint * z_G, axis=1, keepdims=True)
    degenerate = np.linalg.norm(y_G, axis=1) < 1e-6
    y_G[degenerate] = _any_perpendicular(z_G[degenerate])
    y_G = _normalise(y_G)
    x_G = np.cross(y_G, z_G)
    X = np.zeros((p_OG.shape[0], 4, 4))
    X[:, :3, 0], X[:, :3, 1], X[:, :3, 2], X[:, :3, 3] = x_G, y_G, z_G, p_OG
    X[:, 3, 3] = 1.0
    return X


def thin_directions(
    query_points: np.ndarray, normals: np.ndarray, dense_points: np.ndarray, k: int
) -> np.ndarray:
    """Per query point, the tangent direction across which the local surface is thinnest: the
    tangent direction perpendicular to the neighbourhood's longest principal axis (across a
    bar, across a panel's thickness at its rim). Arbitrary on isotropic patches."""
    k = min(k, dense_points.shape[0])
    _, neighbours = cKDTree(dense_points).query(query_points, k=k)
    local = dense_points[neighbours.reshape(len(query_points), k)]
    local = local - local.mean(axis=1, keepdims=True)
    covariance = np.einsum("nki,nkj->nij", local, local) / k
    _, vectors = np.linalg.eigh(covariance)
    longest = vectors[:, :, 2]
    across = np.cross(normals, longest)
    weak = np.linalg.norm(across, axis=1) < 1e-3  # the long axis lies along the normal
    across[weak] = _any_perpendicular(normals[weak])
    return _normalise(across)


def sharp_edge_samples(mesh: trimesh.Trimesh, count: int, angle_deg: float, rng: np.random.Generator):
    """(points, normals of the two faces (count, 2, 3)) uniformly along the mesh's sharp edges,
    or None when it has none."""
    if count <= 0 or len(mesh.face_adjacency) == 0:
        return None
    sharp = mesh.face_adjacency_angles > np.radians(angle_deg)
    if not sharp.any():
        return None
    edges = mesh.face_adjacency_edges[sharp]
    faces = mesh.face_adjacency[sharp]
    a, b = mesh.vertices[edges[:, 0]], mesh.vertices[edges[:, 1]]
    lengths = np.linalg.norm(b - a, axis=1)
    chosen = rng.choice(len(edges), size=count, p=lengths / lengths.sum())
    t = rng.uniform(size=(count, 1))
    points = a[chosen] + t * (b[chosen] - a[chosen])
    face_normals = mesh.face_normals[faces[chosen]]  # (count, 2, 3)
    return points, face_normals


def _surface_samples(mesh: trimesh.Trimesh, count: int, rng: np.random.Generator):
    points, faces = trimesh.sample.sample_surface(mesh, count, seed=int(rng.integers(2**31)))
    return np.asarray(points), np.asarray(mesh.face_normals[faces])


def _orient_surface_grasps(points, normals, closing, rng, config: SamplingConfig):
    """Poses and orientation names for surface points with outward normals and a preferred
    closing direction (tangent)."""
    n = len(points)
    mode = rng.choice(
        3,
        size=n,
        p=[
            config.aligned_fraction,
            config.pinch_fraction,
            1.0 - config.aligned_fraction - config.pinch_fraction,
        ],
    )
    approach = -normals
    y_hint = closing.copy()
    # aligned: roll jitter about the approach.
    aligned = mode == 0
    roll = np.radians(config.aligned_roll_jitter_deg) * rng.uniform(-1, 1, size=n)
    y_hint[aligned] = _rotate(closing[aligned], approach[aligned], roll[aligned])
    # random: tilt the approach about a random tangent axis, random roll.
    random = mode == 2
    tangent = _rotate(_any_perpendicular(normals), normals, rng.uniform(0, 2 * np.pi, size=n))
    tilt = np.radians(config.max_tilt_deg) * np.sqrt(rng.uniform(size=n))
    approach[random] = _rotate(approach[random], tangent[random], tilt[random])
    y_hint[random] = _rotate(
        _any_perpendicular(approach[random]),
        _normalise(approach[random]),
        rng.uniform(0, 2 * np.pi, size=random.sum()),
    )
    # pinch: close along the normal, approach in the tangent plane (toward a random side).
    pinch = mode == 1
    approach[pinch] = tangent[pinch]
    y_hint[pinch] = normals[pinch]
    push = rng.uniform(*config.push_in_range, size=n)
    # Aligned/random: along the approach; pinch: into the panel, below the surface (never out).
    offset = _normalise(approach) * push[:, None]
    offset[pinch] = -normals[pinch] * np.abs(push[pinch, None])
    X_OG = frames_from_axes(points + offset, approach, y_hint)
    names = np.array(["aligned", "pinch", "random"])[mode]
    return X_OG, names


def _split_counts(total: int, shares: dict[str, float]) -> dict[str, int]:
    shares = {k: v for k, v in shares.items() if v > 0}
    norm = sum(shares.values())
    counts = {k: int(np.floor(total * v / norm)) for k, v in shares.items()}
    first = next(iter(counts))
    counts[first] += total - sum(counts.values())
    return counts


def sample_grasps(
    surface_O: trimesh.Trimesh,
    handles_O: list[dict],
    rng: np.random.Generator,
    config: SamplingConfig | None = None,
    part_boxes_O: list | None = None,
) -> GraspCandidates:
    """`config.num_grasps` candidates on `surface_O` (the object's surface in its joint state,
    frame O). `handles_O`: dicts with `center`, `normal`, `grasp_axis`, `length` already moved
    with their parts (see `posed_handles`); `part_boxes_O`: (X_OB 4x4, size (3,)) boxes of the
    parts in the state (see `posed_part_boxes`), whose rims get extra density."""
    part_boxes_O = part_boxes_O or []
    config = config or SamplingConfig()
    area = float(surface_O.area)
    num_dense = int(min(config.max_dense_points, max(2000, area * config.dense_points_per_m2)))
    dense_points, dense_normals = _surface_samples(surface_O, num_dense, rng)
    dense_tree = cKDTree(dense_points)

    has_edges = len(surface_O.face_adjacency) > 0 and bool(
        (surface_O.face_adjacency_angles > np.radians(config.edge_angle_deg)).any()
    )
    shares = {
        "uniform": config.uniform_fraction,
        "edge": config.edge_fraction if has_edges else 0.0,
        "part_edge": config.part_edge_fraction if part_boxes_O else 0.0,
        "handle": 0.5 * config.handle_fraction if handles_O else 0.0,
        "handle_region": 0.5 * config.handle_fraction if handles_O else 0.0,
    }
    counts = _split_counts(config.num_grasps, shares)

    poses, surface_points, sources, orientations = [], [], [], []
    # Uniform: a random subset of the dense samples (already uniform by area).
    if counts.get("uniform", 0):
        chosen = rng.choice(num_dense, size=counts["uniform"], replace=num_dense < counts["uniform"])
        points, normals = dense_points[chosen], dense_normals[chosen]
        closing = thin_directions(points, normals, dense_points, config.neighbourhood_size)
        X, names = _orient_surface_grasps(points, normals, closing, rng, config)
        poses.append(X), surface_points.append(points), orientations.append(names)
        sources.append(np.full(len(points), "uniform"))
    if counts.get("edge", 0):
        points, face_normals = sharp_edge_samples(surface_O, counts["edge"], config.edge_angle_deg, rng)
        # Approach into one of the two faces, closing across toward the other's normal (a
        # door's rim: approach the thickness face, close across front and back).
        which = rng.integers(2, size=len(points))
        normals = face_normals[np.arange(len(points)), which]
        closing = face_normals[np.arange(len(points)), 1 - which]
        closing = closing - normals * np.sum(closing * normals, axis=1, keepdims=True)
        X, names = _orient_surface_grasps(points, normals, closing, rng, config)
        # The edge point is a corner of the panel's cross-section: move the TCP back across
        # the thickness (toward the panel's inside) so the pads can straddle it.
        across = rng.uniform(0.0, config.edge_inset_max, size=len(points))
        X[:, :3, 3] -= _normalise(closing) * across[:, None]
        poses.append(X), surface_points.append(points), orientations.append(names)
        sources.append(np.full(len(points), "edge"))
    if counts.get("part_edge", 0):
        X, points = _part_edge_grasps(part_boxes_O, counts["part_edge"], rng, config)
        poses.append(X), surface_points.append(points)
        (
            orientations.append(np.full(len(points), "aligned")),
            sources.append(np.full(len(points), "part_edge")),
        )
    if counts.get("handle_region", 0):
        centres = np.array([h["center"] for h in handles_O], float)
        near = dense_tree.query_ball_point(centres, r=config.handle_region_radius)
        pool = np.unique(np.concatenate([np.asarray(ix, dtype=np.int64) for ix in near]))
        if pool.size:
            chosen = rng.choice(pool, size=counts["handle_region"])
            points, normals = dense_points[chosen], dense_normals[chosen]
            closing = thin_directions(points, normals, dense_points, config.neighbourhood_size)
            X, names = _orient_surface_grasps(points, normals, closing, rng, config)
            poses.append(X), surface_points.append(points), orientations.append(names)
            sources.append(np.full(len(points), "handle_region"))
        else:
            counts["handle"] += counts["handle_region"]
    if counts.get("handle", 0):
        n = counts["handle"]
        which = rng.integers(len(handles_O), size=n)
        centre = np.array([handles_O[i]["center"] for i in which], float)
        normal = _normalise(np.array([handles_O[i]["normal"] for i in which], float))
        axis = _normalise(np.array([handles_O[i]["grasp_axis"] for i in which], float))
        length = np.array([handles_O[i]["length"] for i in which], float)
        along = rng.uniform(-0.4, 0.4, size=n) * length
        p = centre + axis * along[:, None] + rng.normal(0.0, config.handle_position_jitter, size=(n, 3))
        approach = -normal
        y_hint = _rotate(
            np.cross(normal, axis),
            approach,
            np.radians(config.handle_roll_jitter_deg) * rng.standard_normal(n),
        )
        poses.append(frames_from_axes(p, approach, y_hint))
        # The grip's surface point: the nearest surface sample to the jittered TCP.
        _, nearest = dense_tree.query(p)
        surface_points.append(dense_points[nearest])
        orientations.append(np.full(n, "handle")), sources.append(np.full(n, "handle"))

    X_OG = np.concatenate(poses)
    order = rng.permutation(len(X_OG))  # mix sources so any prefix is representative
    return GraspCandidates(
        X_OG=X_OG[order],
        p_OS=np.concatenate(surface_points)[order],
        source=np.concatenate(sources)[order].astype("<U16"),
        orientation=np.concatenate(orientations)[order].astype("<U16"),
    )


def _part_edge_grasps(boxes, count, rng, config: SamplingConfig):
    """Grasps on the rims of part boxes: a point on one of a box's 12 edges (chosen by
    length), approach into one of the edge's two faces, closing along the other face's normal,
    the TCP inset across the panel by 20-80 % of the box's extent along the closing axis
    (capped by edge_inset_max), so thin panels get centred pinches and thick ones collide."""
    edges = []  # (start, direction (unit), length, face normal a, face normal b, extent along b)
    for X_OB, size in boxes:
        R, p, half = X_OB[:3, :3], X_OB[:3, 3], 0.5 * np.asarray(size, float)
        for axis in range(3):
            others = [a for a in range(3) if a != axis]
            for sa in (-1.0, 1.0):
                for sb in (-1.0, 1.0):
                    corner = np.zeros(3)
                    corner[axis] = -half[axis]
                    corner[others[0]], corner[others[1]] = sa * half[others[0]], sb * half[others[1]]
                    n_a, n_b = sa * R[:, others[0]], sb * R[:, others[1]]
                    edges.append(
                        (
                            R @ corner + p,
                            R[:, axis],
                            2 * half[axis],
                            n_a,
                            n_b,
                            2 * half[others[1]],
                            2 * half[others[0]],
                        )
                    )
    start = np.array([e[0] for e in edges])
    direction = np.array([e[1] for e in edges])
    length = np.array([e[2] for e in edges])
    chosen = rng.choice(len(edges), size=count, p=length / length.sum())
    swap = rng.integers(2, size=count).astype(bool)
    n_a = np.array([e[3] for e in edges])[chosen]
    n_b = np.array([e[4] for e in edges])[chosen]
    extent_b = np.array([e[5] for e in edges])[chosen]  # the box's size along n_b
    extent_a = np.array([e[6] for e in edges])[chosen]
    approach_normal = np.where(swap[:, None], n_b, n_a)
    closing = np.where(swap[:, None], n_a, n_b)
    extent = np.where(swap, extent_a, extent_b)
    along = rng.uniform(0.05, 0.95, size=count) * length[chosen]
    on_edge = start[chosen] + direction[chosen] * along[:, None]
    inset = np.minimum(rng.uniform(0.2, 0.8, size=count) * extent, config.edge_inset_max)
    p_surface = on_edge - closing * inset[:, None]  # on the rim face
    push = rng.uniform(*config.push_in_range, size=count)
    roll = np.radians(config.aligned_roll_jitter_deg) * rng.uniform(-1, 1, size=count)
    approach = -approach_normal
    X_OG = frames_from_axes(p_surface + approach * push[:, None], approach, _rotate(closing, approach, roll))
    return X_OG, p_surface


def posed_part_boxes(metadata: dict, joint_positions: dict) -> list:
    """(X_OB 4x4, size (3,)) of each part's closed bbox moved with its joint."""
    joints = {j["name"]: j for j in metadata["joints"]}
    boxes = []
    for part in metadata["parts"]:
        if "bbox" not in part:
            continue
        lo, hi = np.asarray(part["bbox"]["min"], float), np.asarray(part["bbox"]["max"], float)
        X_OB = np.eye(4)
        X_OB[:3, 3] = 0.5 * (lo + hi)
        motion = part_motion(joints[part["joint"]], joint_positions.get(part["joint"], 0.0))
        boxes.append((motion @ X_OB, hi - lo))
    return boxes


def part_motion(joint: dict, q: float) -> np.ndarray:
    """4x4 rigid motion (in O) of the part on a metadata joint moved from closed to q (a part
    whose parent is the base)."""
    axis = np.asarray(joint["axis"], float)
    axis = axis / np.linalg.norm(axis)
    X = np.eye(4)
    if joint["type"] == "prismatic":
        X[:3, 3] = axis * q
        return X
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    R = np.eye(3) + np.sin(q) * K + (1.0 - np.cos(q)) * K @ K
    origin = np.asarray(joint["origin"], float)
    X[:3, :3], X[:3, 3] = R, origin - R @ origin
    return X


def posed_handles(metadata: dict, joint_positions: dict) -> list[dict]:
    """The metadata handles moved with their parts to the given joint state."""
    joints = {j["name"]: j for j in metadata["joints"]}
    handles = []
    for part in metadata["parts"]:
        X = part_motion(joints[part["joint"]], joint_positions.get(part["joint"], 0.0))
        R, p = X[:3, :3], X[:3, 3]
        for handle in part["handles"]:
            handles.append(
                dict(
                    handle,
                    center=(R @ np.asarray(handle["center"], float) + p).tolist(),
                    normal=(R @ np.asarray(handle["normal"], float)).tolist(),
                    grasp_axis=(R @ np.asarray(handle["grasp_axis"], float)).tolist(),
                )
            )
    return handles
