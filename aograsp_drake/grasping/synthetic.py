"""Synthetic partial clouds of grasp-relevant parts, for tests and benchmarks (numpy only).

Each scene is sampled uniformly by area on its primitive surfaces, keeps the points a pinhole
camera at C's origin sees (front-facing and not occluded), and returns them in the camera
frame C (x right, y down, z forward) with exact outward normals (toward the camera) and a
per-point part label. Lengths in metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from aograsp_drake.grasping.handles import homogeneous_transform


@dataclass
class SyntheticCloud:
    points_C: np.ndarray  # (N, 3)
    normals_C: np.ndarray  # (N, 3), unit, toward the camera
    labels: np.ndarray  # (N,) int part label (scene-specific constants below)
    # Scene-specific ground truth, in C: e.g. the bar's axis or the door's thickness direction.
    truth: dict


# Part labels.
DOOR = 0
BAR = 1
STANDOFF = 2
FRONT_FACE = 0
SIDE_FACE = 1


def _cylinder_surface(rng, count, center, axis, radius, length):
    """Points and outward normals on a cylinder's lateral surface (no caps)."""
    axis = axis / np.linalg.norm(axis)
    u = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    angle = rng.uniform(0.0, 2.0 * np.pi, count)
    along = rng.uniform(-0.5 * length, 0.5 * length, count)
    normals = np.cos(angle)[:, None] * u + np.sin(angle)[:, None] * v
    return center + along[:, None] * axis + radius * normals, normals


def _ray_hits_cylinder(points, center, axis, radius, length):
    """Whether the segment camera-origin -> point (excluding its end) crosses the cylinder."""
    axis = axis / np.linalg.norm(axis)
    d = points
    w = -center
    d_perp = d - np.outer(d @ axis, axis)
    w_perp = w - (w @ axis) * axis
    a = np.einsum("nd,nd->n", d_perp, d_perp)
    b = 2.0 * d_perp @ w_perp
    c = w_perp @ w_perp - radius**2
    disc = b * b - 4.0 * a * c
    hit = np.zeros(len(points), dtype=bool)
    ok = (disc > 0.0) & (a > 1e-15)
    sqrt_disc = np.sqrt(np.where(ok, disc, 0.0))
    for sign in (-1.0, 1.0):
        t = (-b + sign * sqrt_disc) / np.where(ok, 2.0 * a, 1.0)
        along = (t[:, None] * d - center) @ axis
        hit |= ok & (t > 1e-6) & (t < 1.0 - 1e-4) & (np.abs(along) <= 0.5 * length)
    return hit


def _front_facing(points, normals):
    return np.einsum("nd,nd->n", normals, -points) > 0.0


def _finish(rng, points, normals, labels, n_points, position_noise, truth):
    if len(points) > n_points:
        keep = rng.choice(len(points), n_points, replace=False)
        points, normals, labels = points[keep], normals[keep], labels[keep]
    if position_noise > 0.0:
        points = points + rng.normal(0.0, position_noise, points.shape)
    return SyntheticCloud(points, normals, labels, truth)


def door_with_bar_handle(
    rng: np.random.Generator,
    vertical: bool = False,
    n_points: int = 4096,
    door_distance: float = 0.8,
    door_half_size: float = 0.2,
    bar_radius: float = 0.012,
    bar_length: float = 0.14,
    bar_offset: float = 0.045,
    standoff_radius: float = 0.006,
    handle_center_xy: tuple[float, float] = (0.06, 0.04),
    position_noise: float = 0.0,
) -> SyntheticCloud:
    """A flat door facing the camera with a cylindrical bar handle on two standoffs.

    The bar's axis lies `bar_offset` in front of the door surface (toward the camera),
    horizontal (along x_C) or vertical (along y_C). truth: bar_axis_C, bar_center_C, door_z.
    """
    cx, cy = handle_center_xy
    bar_axis = np.array([0.0, 1.0, 0.0]) if vertical else np.array([1.0, 0.0, 0.0])
    bar_center = np.array([cx, cy, door_distance - bar_offset])
    standoff_axis = np.array([0.0, 0.0, 1.0])
    standoff_centers = [
        bar_center + s * 0.4 * bar_length * bar_axis + np.array([0.0, 0.0, 0.5 * bar_offset])
        for s in (-1.0, 1.0)
    ]

    # Oversample by area, then keep what the camera sees.
    density = 4.0 * n_points / (2.0 * door_half_size) ** 2
    door_count = int(density * (2.0 * door_half_size) ** 2)
    door_points = np.column_stack(
        [
            rng.uniform(-door_half_size, door_half_size, door_count) + cx,
            rng.uniform(-door_half_size, door_half_size, door_count) + cy,
            np.full(door_count, door_distance),
        ]
    )
    door_normals = np.tile([0.0, 0.0, -1.0], (door_count, 1))
    bar_count = int(density * 2.0 * np.pi * bar_radius * bar_length)
    bar_points, bar_normals = _cylinder_surface(rng, bar_count, bar_center, bar_axis, bar_radius, bar_length)
    standoff_count = int(density * 2.0 * np.pi * standoff_radius * bar_offset)
    standoff_parts = [
        _cylinder_surface(rng, standoff_count, c, standoff_axis, standoff_radius, bar_offset)
        for c in standoff_centers
    ]

    points = np.vstack([door_points, bar_points] + [p for p, _ in standoff_parts])
    normals = np.vstack([door_normals, bar_normals] + [n for _, n in standoff_parts])
    labels = np.concatenate(
        [np.full(door_count, DOOR), np.full(bar_count, BAR), np.full(2 * standoff_count, STANDOFF)]
    )
    visible = _front_facing(points, normals)
    # The bar occludes the door and the standoffs; the standoffs occlude the door.
    visible &= (labels == BAR) | ~_ray_hits_cylinder(points, bar_center, bar_axis, bar_radius, bar_length)
    for center in standoff_centers:
        visible &= (labels != DOOR) | ~_ray_hits_cylinder(
            points, center, standoff_axis, standoff_radius, bar_offset
        )
    inside_bar = np.linalg.norm(np.cross(points - bar_center, bar_axis), axis=1) < bar_radius
    visible &= ~((labels == STANDOFF) & inside_bar)
    truth = {"bar_axis_C": bar_axis, "bar_center_C": bar_center, "door_z": door_distance}
    return _finish(rng, points[visible], normals[visible], labels[visible], n_points, position_noise, truth)


def door_edge_slab(
    rng: np.random.Generator,
    n_points: int = 4096,
    thickness: float = 0.02,
    view_angle_deg: float = 40.0,
    distance: float = 0.8,
    face_width: float = 0.3,
    face_height: float = 0.4,
    position_noise: float = 0.0,
) -> SyntheticCloud:
    """The free vertical edge of a slab door, seen from the front and to the side.

    Object frame O: the slab fills x in [-face_width, 0], y in [-h/2, h/2], z in [-t, 0];
    front face z = 0 (normal +z_O), side (edge) face x = 0 (normal +x_O). The camera looks at
    the edge's middle from `distance`, yawed `view_angle_deg` from the front toward the side,
    so both faces are visible. truth: thickness_axis_C (the slab normal), edge_axis_C,
    edge_center_C, X_CO.
    """
    yaw = np.deg2rad(view_angle_deg)
    target_O = np.array([0.0, 0.0, -0.5 * thickness])
    camera_O = target_O + distance * np.array([np.sin(yaw), 0.0, np.cos(yaw)])
    z_C = (target_O - camera_O) / np.linalg.norm(target_O - camera_O)
    y_C = np.array([0.0, -1.0, 0.0])  # image "down" is -y_O
    x_C = np.cross(y_C, z_C)
    R_OC = np.column_stack([x_C, y_C, z_C])
    R_CO = R_OC.T

    front_area = face_width * face_height
    side_area = thickness * face_height
    density = 2.0 * n_points / (front_area + side_area)
    front_count = int(density * front_area)
    side_count = int(density * side_area)
    front_O = np.column_stack(
        [
            rng.uniform(-face_width, 0.0, front_count),
            rng.uniform(-0.5 * face_height, 0.5 * face_height, front_count),
            np.zeros(front_count),
        ]
    )
    side_O = np.column_stack(
        [
            np.zeros(side_count),
            rng.uniform(-0.5 * face_height, 0.5 * face_height, side_count),
            rng.uniform(-thickness, 0.0, side_count),
        ]
    )
    points_O = np.vstack([front_O, side_O])
    normals_O = np.vstack(
        [np.tile([0.0, 0.0, 1.0], (front_count, 1)), np.tile([1.0, 0.0, 0.0], (side_count, 1))]
    )
    labels = np.concatenate([np.full(front_count, FRONT_FACE), np.full(side_count, SIDE_FACE)])
    points_C = (points_O - camera_O) @ R_OC  # R_CO @ (p_O - p_OC), row-wise
    normals_C = normals_O @ R_OC
    visible = _front_facing(points_C, normals_C)  # convex slab: no occlusion
    X_CO = homogeneous_transform(R_CO, -R_CO @ camera_O)
    truth = {
        "thickness_axis_C": R_CO @ np.array([0.0, 0.0, 1.0]),
        "edge_axis_C": R_CO @ np.array([0.0, 1.0, 0.0]),
        "edge_center_C": R_CO @ (target_O - camera_O),
        "X_CO": X_CO,
    }
    return _finish(
        rng, points_C[visible], normals_C[visible], labels[visible], n_points, position_noise, truth
    )
