"""Camera-viewpoint and joint-state samplers with the AO-Grasp paper's ranges (pure numpy).

Viewpoints: yaw within ±60° (120° in all) about the object's vertical axis around its front
(+x of O), elevation within a 10° band, distance 1.0–1.5 m from the bounding-box centre
(pushed back only as far as needed to keep the whole object in view), camera looking at
that centre. Poses are X_OC (4×4) in Drake's camera convention: x right, y down, z forward.
"""

from __future__ import annotations

import numpy as np

YAW_RANGE_DEG = (-60.0, 60.0)
# The camera sits a little above the object centre looking slightly down (a person or a
# robot-mounted camera in front of the object); the paper's 10° pitch band is around it.
ELEVATION_RANGE_DEG = (10.0, 20.0)
DISTANCE_RANGE = (1.0, 1.5)
DEFAULT_FOV_Y = np.radians(45.0)
DEFAULT_ASPECT = 4.0 / 3.0


def look_at(p_OC, p_OT, up_O=(0.0, 0.0, 1.0)) -> np.ndarray:
    """X_OC of a camera at p_OC looking at p_OT (z_C forward, x_C right, y_C down)."""
    p_OC, p_OT = np.asarray(p_OC, float), np.asarray(p_OT, float)
    z_C = p_OT - p_OC
    z_C /= np.linalg.norm(z_C)
    x_C = np.cross(z_C, np.asarray(up_O, float))
    x_C /= np.linalg.norm(x_C)
    y_C = np.cross(z_C, x_C)
    X_OC = np.eye(4)
    X_OC[:3, :3] = np.column_stack([x_C, y_C, z_C])
    X_OC[:3, 3] = p_OC
    return X_OC


def viewing_direction(yaw, elevation) -> np.ndarray:
    """Unit vector from the target to the camera: yaw about +z from +x, elevation up."""
    return np.array([np.cos(elevation) * np.cos(yaw), np.cos(elevation) * np.sin(yaw), np.sin(elevation)])


def fit_distance(bbox_O, direction, fov_y=DEFAULT_FOV_Y, aspect=DEFAULT_ASPECT, margin=0.9):
    """Smallest distance from the bbox centre along `direction` that keeps every bbox corner
    inside the image, using `margin` of the half-field of view."""
    bbox_O = np.asarray(bbox_O, float)
    centre = bbox_O.mean(axis=0)
    X_OC = look_at(centre + direction, centre)
    R_OC = X_OC[:3, :3]
    corners = np.array(
        [[bbox_O[i, 0], bbox_O[j, 1], bbox_O[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    )
    q_C = (corners - centre) @ R_OC  # Corner offsets in camera axes (z_C toward the target).
    tan_y = np.tan(fov_y / 2) * margin
    tan_x = tan_y * aspect
    # A corner at depth d + q_z must satisfy |q_x| <= tan_x (d + q_z) and the same for y.
    needed = np.maximum(np.abs(q_C[:, 0]) / tan_x, np.abs(q_C[:, 1]) / tan_y) - q_C[:, 2]
    return float(needed.max())


def sample_camera_pose(
    rng: np.random.Generator,
    bbox_O,
    yaw_range_deg=YAW_RANGE_DEG,
    elevation_range_deg=ELEVATION_RANGE_DEG,
    distance_range=DISTANCE_RANGE,
    fov_y=DEFAULT_FOV_Y,
    aspect=DEFAULT_ASPECT,
) -> np.ndarray:
    """A random X_OC looking at the centre of `bbox_O` ([[min xyz], [max xyz]] in O; use
    `posed_bbox(metadata, joint_state)` so that open parts stay in view too)."""
    yaw = np.radians(rng.uniform(*yaw_range_deg))
    elevation = np.radians(rng.uniform(*elevation_range_deg))
    distance = rng.uniform(*distance_range)
    direction = viewing_direction(yaw, elevation)
    distance = max(distance, fit_distance(bbox_O, direction, fov_y, aspect))
    centre = np.asarray(bbox_O, float).mean(axis=0)
    return look_at(centre + distance * direction, centre)


def box_corners(bbox) -> np.ndarray:
    """The 8 corners (8, 3) of an axis-aligned box [[min xyz], [max xyz]]."""
    bbox = np.asarray(bbox, float)
    return np.array([[bbox[i, 0], bbox[j, 1], bbox[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])


def posed_bbox(metadata: dict, joint_state: dict | None = None) -> np.ndarray:
    """Bounding box ([[min], [max]] in O) of the object in a joint state: each movable
    part's closed box moved by its joint (rotated about / slid along the axis), joined
    with the closed object's box. Conservative (boxes of moved boxes)."""
    bbox = np.array([metadata["bbox"]["min"], metadata["bbox"]["max"]], float)
    if not joint_state:
        return bbox
    joints = {j["name"]: j for j in metadata["joints"]}
    points = [box_corners(bbox)]
    for part in metadata["parts"]:
        q = joint_state.get(part["joint"], 0.0)
        if not q or "bbox" not in part:
            continue
        joint = joints[part["joint"]]
        corners = box_corners([part["bbox"]["min"], part["bbox"]["max"]])
        axis, origin = np.asarray(joint["axis"], float), np.asarray(joint["origin"], float)
        if joint["type"] == "prismatic":
            points.append(corners + q * axis)
            continue
        r = corners - origin
        c, s = np.cos(q), np.sin(q)
        rotated = r * c + np.cross(axis, r) * s + np.outer(r @ axis, axis) * (1 - c)
        points.append(rotated + origin)
    points = np.vstack(points)
    return np.array([points.min(axis=0), points.max(axis=0)])


def closed_joint_state(metadata: dict) -> dict[str, float]:
    return {j["name"]: float(j["closed_position"]) for j in metadata["joints"]}


def sample_open_joint_state(
    metadata: dict, rng: np.random.Generator, min_fraction=0.1, open_probability=0.5, headroom=None
) -> dict[str, float]:
    """An open state: a random non-empty set of movable joints, each uniform in
    [min_fraction, 1] of its range; the others closed. `headroom` (joint type -> rad or m)
    keeps an opened joint at least that far below its upper limit (never below its lower one):
    one opened to its stop cannot be opened further. The same draws with or without it."""
    joints = metadata["joints"]
    state = closed_joint_state(metadata)
    if not joints:
        return state
    chosen = rng.uniform(size=len(joints)) < open_probability
    if not chosen.any():
        chosen[rng.integers(len(joints))] = True
    fractions = rng.uniform(min_fraction, 1.0, size=len(joints))
    for joint, open_it, fraction in zip(joints, chosen, fractions):
        if open_it:
            lower, upper = joint["lower"], joint["upper"]
            q = lower + fraction * (upper - lower)
            if headroom:
                q = max(lower, min(q, upper - headroom.get(joint["type"], 0.0)))
            state[joint["name"]] = float(q)
    return state


def sample_joint_state(
    metadata: dict, rng: np.random.Generator, closed_probability=0.1, **kwargs
) -> dict[str, float]:
    """Closed with `closed_probability` (the paper: 1 closed + 9 open states per instance),
    else `sample_open_joint_state`."""
    if rng.uniform() < closed_probability:
        return closed_joint_state(metadata)
    return sample_open_joint_state(metadata, rng, **kwargs)
