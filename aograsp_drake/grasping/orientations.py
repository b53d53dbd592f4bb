"""Geometric 6-DoF parallel-jaw grasp orientations at candidate points of a partial cloud.

Our replacement for the Contact-GraspNet orientations the AO-Grasp paper uses (CGN's weights
are unavailable and non-commercially licensed). Local geometry decides the orientation; the
point scorer (network or baseline) decides where to grasp.

Frames and conventions (docs/conventions.md, dimensions from `gripper_geometry`):
- Inputs are in the camera optical frame C (x right, y down, z forward): `points_C` (N, 3)
  and `normals_C` (N, 3), the normals pointing toward the camera (a normal with n . p > 0 is
  flipped; a zero normal is replaced by the reversed camera ray).
- Output grasps are the gripper TCP frame G expressed in C: `R_CG` (K, 3, 3) with columns
  [x_G, y_G, z_G], proper (det +1), and `p_CG` (K, 3).
  - z_G, the approach (palm -> fingertips), points into the surface (z_G . n < 0), or along
    it for the 90-degree edge approach, never out of it;
  - y_G is the closing axis (fingers move along +-y_G, left pad at +y_G);
  - x_G = y_G x z_G, across the pad width;
  - the G origin is the midpoint between the pad faces' centres.

Algorithm, for all candidates at once (numpy arrays over candidates x approaches x
neighbours; the only Python loops run over chunks of candidates and over the few in-plane
angles):
1. Approach options per candidate point p with normal n: the inward normal -n (blended toward
   the camera ray by `camera_ray_blend`), -n tilted toward the part's interior by each of
   `approach_tilts_deg` (an edge is best grasped from beside it: an open door's edge from
   the front face), and the camera ray itself. Approaches that come from behind the surface
   as seen from the camera are rejected: the camera saw nothing there, and the arm reaches
   in from the camera's side.
2. Closing-axis anchor per approach, from the neighbours within `pca_radius` and within a
   depth slab along the approach (so a door 45 mm behind a bar handle does not dilute the
   bar), in the plane perpendicular to the approach: the major axis of
       (second moment of the projected normals) + w (I - unit-trace spatial covariance).
   The spatial term is the PCA vote for the direction of LEAST extent; the normal term votes
   for the direction the normals vary most, which is across a cylinder and across an edge
   and stays reliable on a thin part with few points. Either way: across a bar, across a
   door's thickness.
3. In-plane rotations theta in [0, pi) about the approach, starting at the anchor (y_G and
   -y_G give the same grasp up to a flip of x_G, so pi suffices), each scored for the fully
   open gripper (pad faces at +-opening/2) after centring the TCP along y_G on the material
   between the fingers (`center_between_pads`):
   - clearance: cloud points inside the finger boxes (pad + finger plate, from the palm face
     to the fingertip) or the housing box behind the palm (extended by `approach_sweep` for
     the approach path) are collisions: factor exp(-collisions / collision_tolerance_points);
   - width: the extent along y_G of the material between the fingers must stay below the
     usable opening (opening - 2 width_margin): factor 1 - (width / usable)^4, 0 beyond;
   - support: at least `min_support_points` points at pad level between the pads;
   - antipodality: a surface facing each pad at pad depth (full credit for a normal within
     `contact_full_deg` of +-y_G on that side, none beyond `contact_cone_deg`); partial
     clouds often show one side only, so it is a soft factor (1 - antipodal_weight with no
     facing surface, 1 with both);
   - a per-approach prior preferring the plain normal approach when it is clear.
   The best rotation wins; `anchor_preference * sin(theta)^2` is subtracted when choosing,
   so the anchor wins unless another angle is clearly better.
4. TCP: p_CG = p + grasp_depth * z_G + (centring shift) * y_G.

`quality` in [0, 1] is the chosen grasp's product of the factors above (0: no collision-free,
width-feasible grasp found); `width` is the object width between the fingers there (m).

Known limits: the collision check sees only cloud points within `collision_radius` of the
candidate (and at most its `max_neighbours` nearest: about 7 cm in a 4096-point view of a
half-metre object, enough for the unshifted fingers) and treats the cloud as a surface: a
finger that ends up inside a solid behind a visible face, with no points in its box, is not
detected.
"""

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from aograsp_drake import gripper_geometry as gg
from aograsp_drake.settings_checks import range_problems

# Gripper volumes in G, derived once from the single source of truth.
FINGER_HALF_WIDTH = max(gg.PAD_SIZE[0], gg.FINGER_SIZE[0]) / 2  # along x_G
FINGER_THICKNESS = gg.PAD_SIZE[1] + gg.FINGER_SIZE[1]  # along y_G, outward from the pad face
FINGERTIP_Z = max(gg.FINGER_Z_CENTER + gg.FINGER_SIZE[2] / 2, gg.PAD_SIZE[2] / 2)
PALM_Z = gg.PALM_FACE_Z
PAD_HALF_WIDTH = gg.PAD_SIZE[0] / 2
PAD_HALF_LENGTH = gg.PAD_SIZE[2] / 2  # pads are centred on z_G = 0 (the TCP)
HOUSING_HALF_X = gg.HOUSING_SIZE[0] / 2
HOUSING_HALF_Y = gg.HOUSING_SIZE[1] / 2
HOUSING_DEPTH = gg.HOUSING_SIZE[2]

# Approach option kinds, as reported in GraspOrientations.approach_kind.
APPROACH_NORMAL = 0  # -n (blended toward the camera ray), or -n tilted toward the interior
APPROACH_CAMERA_RAY = 1

# Far-away stand-in for "no neighbour" slots of the fixed-size KD-tree query: it lies outside
# every gripper box, so masks need not test validity separately.
_SENTINEL_DISTANCE = 1.0e3
# Added to excluded entries in masked min/max: far beyond any coordinate, sentinel included.
_EXCLUDED_OFFSET = 1.0e7
# Elements of the (candidates, approaches, neighbours) arrays per chunk: small enough to stay
# in cache during the rotation search, large enough to amortise numpy's per-call overhead.
_CHUNK_ELEMENTS = 250_000


@dataclass
class OrientationParams:
    """Tuning of `compute_grasp_orientations` (lengths in m, angles in degrees); the scenario's
    `proposals: orientation:`."""

    pca_radius: float = 0.04
    # Depth slab (along the approach, from the grasp point) whose neighbours enter the PCA.
    pca_depth_front: float = 0.02
    pca_depth_back: float = 0.04
    # Weight of the spatial least-extent vote against the normal-variation vote (see step 2).
    spatial_pca_weight: float = 0.5
    collision_radius: float = 0.10
    max_neighbours: int = 384
    camera_ray_blend: float = 0.0  # 0: approach = -n; 1: approach = camera ray
    approach_tilts_deg: list[float] = field(default_factory=lambda: [0.0, 90.0])
    approach_tilt_priors: list[float] = field(default_factory=lambda: [1.0, 0.9])
    camera_approach_prior: float = 0.9  # 0 disables the camera-ray approach option
    # Approaches whose cosine with the camera ray is below this come from behind the surface.
    min_approach_view_cos: float = -0.2
    num_inplane_angles: int = 12
    grasp_depth: float = 0.0  # push the TCP this far along the approach past the grasp point
    opening: float = gg.MAX_OPENING
    center_between_pads: bool = True
    max_center_shift: float = 0.03
    collision_margin: float = 0.003
    collision_tolerance_points: float = 1.0
    min_support_points: int = 2
    width_margin: float = 0.005  # per side: usable width = opening - 2 * width_margin
    antipodal_weight: float = 0.4
    # A surface facing a pad counts fully within contact_full_deg of the closing axis, not at
    # all beyond contact_cone_deg (a pinch across a 45-degree corner slips).
    contact_full_deg: float = 15.0
    contact_cone_deg: float = 40.0
    contact_radius: float = 0.025  # in the approach plane, where contact normals are looked for
    approach_sweep: float = 0.05  # extra housing length behind the palm for the approach path
    # Quality given up per sin^2 of the in-plane angle away from the PCA closing axis.
    anchor_preference: float = 0.15

    def __post_init__(self):
        problems = self.problems()
        if problems:
            raise ValueError(problems[0])

    def problems(self) -> list[str]:
        """What makes these settings unusable, one line each (the scenario loader sets fields
        after construction, so it asks again)."""
        problems = []
        if len(self.approach_tilts_deg) != len(self.approach_tilt_priors):
            problems.append(
                "approach_tilts_deg: must have as many entries as approach_tilt_priors, "
                f"got {len(self.approach_tilts_deg)} and {len(self.approach_tilt_priors)}"
            )
        if not 0.0 < self.opening <= gg.MAX_OPENING:
            problems.append(f"opening: must be within (0, {gg.MAX_OPENING}], got {self.opening}")
        if not self.approach_tilts_deg and self.camera_approach_prior <= 0.0:
            problems.append("approach_tilts_deg: empty and camera_approach_prior 0: no approach option")
        if not all(prior >= 0 for prior in self.approach_tilt_priors):
            problems.append(f"approach_tilt_priors: must be >= 0, got {self.approach_tilt_priors}")
        # grasp_depth is signed (< 0: the TCP stops short of the grasp point).
        return problems + range_problems(
            self,
            positive=("pca_radius", "collision_radius", "contact_radius"),
            non_negative=(
                "pca_depth_front",
                "pca_depth_back",
                "camera_approach_prior",
                "max_center_shift",
                "collision_margin",
                "collision_tolerance_points",
                "min_support_points",
                "width_margin",
                "approach_sweep",
                "anchor_preference",
            ),
            at_least={"max_neighbours": 1, "num_inplane_angles": 1},
            within={
                "camera_ray_blend": (0.0, 1.0),
                "spatial_pca_weight": (0.0, 1.0),
                "min_approach_view_cos": (-1.0, 1.0),
                "antipodal_weight": (0.0, 1.0),
                "contact_full_deg": (0.0, 90.0),
                "contact_cone_deg": (0.0, 90.0),
            },
        )


@dataclass
class GraspOrientations:
    """Best grasp per candidate; all arrays share the candidate axis K."""

    candidate_indices: np.ndarray  # (K,) int, indices into the input cloud
    R_CG: np.ndarray  # (K, 3, 3)
    p_CG: np.ndarray  # (K, 3) TCP positions
    quality: np.ndarray  # (K,) in [0, 1]
    width: np.ndarray  # (K,) object width between the fingers, m
    approach_kind: np.ndarray  # (K,) APPROACH_NORMAL or APPROACH_CAMERA_RAY
    approach_tilt_deg: np.ndarray  # (K,) tilt from -n toward the interior (nan for camera ray)
    collisions: np.ndarray  # (K,) cloud points inside the gripper boxes at the chosen grasp
    # The best grasp of every approach option (A of them, `_approach_option_table`'s order),
    # the chosen one among them: what a planner falls back on when the arm cannot take it.
    option_R_CG: np.ndarray  # (K, A, 3, 3)
    option_p_CG: np.ndarray  # (K, A, 3)
    option_quality: np.ndarray  # (K, A)

    def __len__(self) -> int:
        return len(self.candidate_indices)

    @property
    def approach_C(self) -> np.ndarray:
        return self.R_CG[:, :, 2]

    @property
    def closing_axis_C(self) -> np.ndarray:
        return self.R_CG[:, :, 1]

    @staticmethod
    def empty() -> "GraspOrientations":
        return GraspOrientations(
            candidate_indices=np.zeros(0, dtype=np.int64),
            R_CG=np.zeros((0, 3, 3)),
            p_CG=np.zeros((0, 3)),
            quality=np.zeros(0),
            width=np.zeros(0),
            approach_kind=np.zeros(0, dtype=np.int64),
            approach_tilt_deg=np.zeros(0),
            collisions=np.zeros(0, dtype=np.int64),
            option_R_CG=np.zeros((0, 0, 3, 3)),
            option_p_CG=np.zeros((0, 0, 3)),
            option_quality=np.zeros((0, 0)),
        )


def _normalize(v: np.ndarray, eps: float = 1e-12) -> tuple[np.ndarray, np.ndarray]:
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.maximum(norm, eps), norm[..., 0]


def _any_perpendicular(a: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit vector in a (..., 3)."""
    helper = np.zeros_like(a)
    near_x = np.abs(a[..., 0]) > 0.9
    helper[..., 0] = ~near_x
    helper[..., 1] = near_x
    return _normalize(np.cross(a, helper))[0]


def clean_normals(points_C: np.ndarray, normals_C: np.ndarray) -> np.ndarray:
    """Unit normals pointing toward the camera (C's origin); degenerate ones -> -camera ray."""
    ray_C = _normalize(points_C)[0]
    unit_C, norm = _normalize(normals_C)
    unit_C = np.where((norm < 1e-9)[:, None], -ray_C, unit_C)
    facing_away = np.einsum("nd,nd->n", unit_C, points_C) > 0.0
    return np.where(facing_away[:, None], -unit_C, unit_C)


def _approach_option_table(params: OrientationParams):
    """Per approach option: prior (A,), kind (A,), tilt in degrees (A,; nan for the ray)."""
    priors = list(params.approach_tilt_priors)
    kinds = [APPROACH_NORMAL] * len(params.approach_tilts_deg)
    tilts = list(params.approach_tilts_deg)
    if params.camera_approach_prior > 0.0:
        priors.append(params.camera_approach_prior)
        kinds.append(APPROACH_CAMERA_RAY)
        tilts.append(np.nan)
    return np.array(priors), np.array(kinds, dtype=np.int64), np.array(tilts, dtype=np.float64)


def _approach_options(normal_C, ray_C, interior_C, params):
    """Unit approach directions (K, A, 3), in the order of `_approach_option_table`."""
    inward = _normalize((1.0 - params.camera_ray_blend) * -normal_C + params.camera_ray_blend * ray_C)[0]
    options = []
    for tilt_deg in params.approach_tilts_deg:
        tilt = np.deg2rad(tilt_deg)
        base = inward if tilt_deg == 0.0 else -normal_C
        options.append(_normalize(np.cos(tilt) * base + np.sin(tilt) * interior_C)[0])
    if params.camera_approach_prior > 0.0:
        options.append(ray_C)
    return np.stack(options, axis=1)


def _masked_extent(values: np.ndarray, mask: np.ndarray):
    """Min and max of values over the last axis where mask holds, and whether any does.

    Offsetting excluded entries far away is several times faster than np.where on large
    randomly masked arrays.
    """
    offset = (~mask) * np.float32(_EXCLUDED_OFFSET)
    return (values + offset).min(axis=-1), (values - offset).max(axis=-1), mask.any(axis=-1)


def _count(mask: np.ndarray) -> np.ndarray:
    """Number of True entries along the last axis (uint8 view: faster than bool sum)."""
    return mask.view(np.uint8).sum(axis=-1, dtype=np.int32)


@dataclass
class _LocalGeometry:
    """Neighbours of a chunk of candidates in each approach's PCA-aligned frame.

    Arrays are (K, A, L'): coordinates along b1 (the closing-axis anchor), b2 and the
    approach z (from the TCP), and the neighbours' normals along b1 and b2. L' keeps only
    neighbours within the gripper's depth range.
    """

    coord_1: np.ndarray
    coord_2: np.ndarray
    z_G: np.ndarray
    normal_1: np.ndarray
    normal_2: np.ndarray
    approach_C: np.ndarray  # (K, A, 3)
    b1_C: np.ndarray  # (K, A, 3)
    b2_C: np.ndarray  # (K, A, 3), b1 x b2 = approach
    view_ok: np.ndarray  # (K, A) the approach comes from the camera's side


def _local_geometry(points_ext, normals_ext, n_points, tree, candidates, params):
    p_C = points_ext[candidates]
    normal_C = normals_ext[candidates]
    ray_C, ray_length = _normalize(p_C)
    ray_C = np.where((ray_length < 1e-9)[:, None], -normal_C, ray_C)  # a point at the lens
    num_neighbours = min(params.max_neighbours, n_points)
    dist, neighbours = tree.query(p_C, k=num_neighbours, distance_upper_bound=params.collision_radius)
    dist = dist.reshape(len(candidates), num_neighbours)
    neighbours = neighbours.reshape(len(candidates), num_neighbours)
    offsets_C = points_ext[neighbours] - p_C[:, None, :]  # (K, L, 3)
    neighbour_normals_C = normals_ext[neighbours]
    in_pca_ball = dist <= params.pca_radius  # missing slots have dist = inf

    # Interior direction in the tangent plane, for the tilted (edge) approaches. Over a convex
    # edge the normals turn outward, so minus their mean tangential part points from the edge
    # into the face; with little normal variation, fall back to where the nearby surface lies
    # (the neighbours' centroid), then to any tangent.
    ball_count = np.maximum(in_pca_ball.sum(axis=1), 1)[:, None]

    def tangential(vectors_C):
        return vectors_C - np.einsum("kd,kd->k", vectors_C, normal_C)[:, None] * normal_C

    mean_normal_C = np.einsum("kl,kld->kd", in_pca_ball, neighbour_normals_C) / ball_count
    from_normals_C, normal_turn = _normalize(-tangential(mean_normal_C))
    centroid_offset_C = np.einsum("kl,kld->kd", in_pca_ball, offsets_C) / ball_count
    from_centroid_C, centroid_shift = _normalize(tangential(centroid_offset_C))
    interior_C = np.where((centroid_shift < 1e-3)[:, None], _any_perpendicular(normal_C), from_centroid_C)
    interior_C = np.where((normal_turn > 0.05)[:, None], from_normals_C, interior_C)

    approach_C = _approach_options(normal_C, ray_C, interior_C, params)
    view_ok = np.einsum("kad,kd->ka", approach_C, ray_C) >= params.min_approach_view_cos

    # Per approach, an arbitrary in-plane basis (u, v, approach). Projections as one batched
    # matmul (much faster than the equivalent einsum): (K, 3A, 3) @ (K, 3, L) -> (K, 3A, L).
    u_C = _any_perpendicular(approach_C)
    v_C = np.cross(approach_C, u_C)
    bases32 = np.concatenate([u_C, v_C, approach_C], axis=1).astype(np.float32)
    num_approaches = approach_C.shape[1]
    coord_u, coord_v, depth = np.split(bases32 @ offsets_C.astype(np.float32).transpose(0, 2, 1), 3, axis=1)
    normal_u, normal_v = np.split(
        bases32[:, : 2 * num_approaches] @ neighbour_normals_C.astype(np.float32).transpose(0, 2, 1),
        2,
        axis=1,
    )

    # Closing-axis anchor from neighbours in the PCA ball and a depth slab along the approach.
    in_slab = (
        in_pca_ball[:, None, :]
        & (depth >= -params.pca_depth_front)
        & (depth <= FINGERTIP_Z + params.grasp_depth + params.pca_depth_back)
    )
    weight = in_slab.astype(np.float32)
    slab_count = np.maximum(weight.sum(axis=-1), 1.0)
    # Spatial second moments in the approach plane, normalised to unit trace.
    mean_u = (weight * coord_u).sum(-1) / slab_count
    mean_v = (weight * coord_v).sum(-1) / slab_count
    du = coord_u - mean_u[..., None]
    dv = coord_v - mean_v[..., None]
    spatial_uu = (weight * du * du).sum(-1)
    spatial_vv = (weight * dv * dv).sum(-1)
    spatial_uv = (weight * du * dv).sum(-1)
    spatial_trace = np.maximum(spatial_uu + spatial_vv, 1e-12)
    # Normals projected on the approach plane vary most ACROSS a bar or an edge (a
    # cylinder's normals are all perpendicular to its axis; an edge's two faces' normals are
    # perpendicular to the edge). Unlike the spatial spread, this stays reliable with the
    # few points a thin part gets. Not normalised: normals parallel to the approach (a flat
    # face seen head-on) carry no direction and leave the decision to the spatial term.
    normal_uu = (weight * normal_u * normal_u).sum(-1) / slab_count
    normal_vv = (weight * normal_v * normal_v).sum(-1) / slab_count
    normal_uv = (weight * normal_u * normal_v).sum(-1) / slab_count
    # Closing axis = major axis of  normal tensor + w (I - spatial tensor): I - S swaps the
    # spatial major and minor axes, so the spatial term votes for the least extent.
    w_spatial = np.float32(params.spatial_pca_weight)
    tensor_uu = normal_uu + w_spatial * (1.0 - spatial_uu / spatial_trace)
    tensor_vv = normal_vv + w_spatial * (1.0 - spatial_vv / spatial_trace)
    tensor_uv = normal_uv - w_spatial * spatial_uv / spatial_trace
    closing_angle = 0.5 * np.arctan2(2.0 * tensor_uv, tensor_uu - tensor_vv)
    cos_phi = np.cos(closing_angle).astype(np.float64)
    sin_phi = np.sin(closing_angle).astype(np.float64)
    b1_C = cos_phi[..., None] * u_C + sin_phi[..., None] * v_C
    b2_C = -sin_phi[..., None] * u_C + cos_phi[..., None] * v_C
    c32, s32 = cos_phi.astype(np.float32)[..., None], sin_phi.astype(np.float32)[..., None]
    coord_1 = c32 * coord_u + s32 * coord_v
    coord_2 = -s32 * coord_u + c32 * coord_v
    normal_1 = c32 * normal_u + s32 * normal_v
    normal_2 = -s32 * normal_u + c32 * normal_v
    z_G = depth - np.float32(params.grasp_depth)

    # Only neighbours within the gripper's depth range along the approach can touch it (the
    # door behind a handle cannot): move them to the front of the neighbour axis and drop the
    # rest before the angle search multiplies the work.
    relevant = (
        (z_G >= PALM_Z - HOUSING_DEPTH - params.approach_sweep - params.collision_margin)
        & (z_G <= FINGERTIP_Z + params.collision_margin)
        & np.isfinite(dist)[:, None, :]
    )
    relevant_count = relevant.sum(axis=-1)
    kept = max(int(relevant_count.max()), 1)
    if kept < relevant.shape[-1]:
        order = np.argsort(~relevant, axis=-1, kind="stable")[..., :kept]
        coord_1, coord_2, z_G, normal_1, normal_2 = (
            np.take_along_axis(values, order, axis=-1)
            for values in (coord_1, coord_2, z_G, normal_1, normal_2)
        )
        # Slots past a row's own count hold irrelevant points: push them out of every box.
        z_G[np.arange(kept) >= relevant_count[..., None]] = np.float32(_SENTINEL_DISTANCE)
    return _LocalGeometry(coord_1, coord_2, z_G, normal_1, normal_2, approach_C, b1_C, b2_C, view_ok)


@dataclass
class _RotationScore:
    quality: np.ndarray  # (K, A)
    width: np.ndarray
    shift: np.ndarray  # TCP shift along y_G that centres it on the material
    collisions: np.ndarray


def _score_rotation(
    geometry: _LocalGeometry,
    z_bands,
    cos_t: float,
    sin_t: float,
    priors: np.ndarray,
    params: OrientationParams,
) -> _RotationScore:
    """Score the in-plane rotation y_G = cos b1 + sin b2 for every candidate and approach."""
    z_between, z_pads, z_fingers, z_housing, contact_disc = z_bands
    cos_t, sin_t = np.float32(cos_t), np.float32(sin_t)
    # x_G = sin b1 - cos b2 (so that x_G = y_G x z_G).
    y_G = cos_t * geometry.coord_1 + sin_t * geometry.coord_2
    abs_x_G = np.abs(sin_t * geometry.coord_1 - cos_t * geometry.coord_2)
    half_open = np.float32(params.opening / 2)
    margin = np.float32(params.collision_margin)
    between_fingers_xz = (abs_x_G <= FINGER_HALF_WIDTH) & z_between

    shift = np.zeros(y_G.shape[:-1], dtype=np.float32)
    if params.center_between_pads:
        y_low, y_high, any_between = _masked_extent(y_G, between_fingers_xz & (np.abs(y_G) < half_open))
        shift = np.where(
            any_between,
            np.clip(0.5 * (y_low + y_high), -params.max_center_shift, params.max_center_shift),
            0.0,
        ).astype(np.float32)
        y_G -= shift[..., None]
    abs_y_G = np.abs(y_G)
    inside_opening = abs_y_G < half_open

    y_low, y_high, has_material = _masked_extent(y_G, between_fingers_xz & inside_opening)
    width = np.where(has_material, y_high - y_low, 0.0)
    support = _count((abs_x_G <= PAD_HALF_WIDTH) & inside_opening & z_pads)

    finger_hits = _count(
        (abs_x_G <= FINGER_HALF_WIDTH + margin)
        & (abs_y_G >= half_open - margin)
        & (abs_y_G <= half_open + FINGER_THICKNESS + margin)
        & z_fingers
    )
    housing_hits = _count(
        (abs_x_G <= HOUSING_HALF_X + margin) & (abs_y_G <= HOUSING_HALF_Y + margin) & z_housing
    )
    collisions = finger_hits + housing_hits

    # Antipodality: a surface facing each pad, at pad depth; full credit within
    # contact_full_deg of the closing axis, none beyond contact_cone_deg. The evidence region
    # is a disc about the grasp point, the same for every rotation: a rotating strip would
    # catch different points of a sparse cloud and reward angles for that alone.
    normal_y = cos_t * geometry.normal_1 + sin_t * geometry.normal_2
    contact_strip = contact_disc & inside_opening
    # Best alignment with +y_G among points left of centre, with -y_G right of centre.
    _, left_alignment, _ = _masked_extent(normal_y, contact_strip & (y_G > 0))
    _, right_alignment, _ = _masked_extent(-normal_y, contact_strip & (y_G < 0))
    cos_outer = np.cos(np.deg2rad(params.contact_cone_deg))
    cos_inner = np.cos(np.deg2rad(params.contact_full_deg))
    contact_credit = np.clip((left_alignment - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0) + np.clip(
        (right_alignment - cos_outer) / (cos_inner - cos_outer), 0.0, 1.0
    )
    antipodal = 1.0 - params.antipodal_weight + 0.5 * params.antipodal_weight * contact_credit

    # Width: flat well below the opening (a 20 mm and a 30 mm part grasp equally well), then
    # falling to 0 at the usable opening.
    usable_opening = params.opening - 2.0 * params.width_margin
    width_term = np.clip(1.0 - (width / usable_opening) ** 4, 0.0, 1.0)
    support_term = np.minimum(1.0, support / max(params.min_support_points, 1))
    quality = (
        priors[None, :]
        * geometry.view_ok
        * np.exp(-collisions / params.collision_tolerance_points)
        * support_term
        * width_term
        * antipodal
    )
    return _RotationScore(np.clip(quality, 0.0, 1.0), width, shift, collisions)


def _evaluate_chunk(points_ext, normals_ext, n_points, tree, candidates, params):
    """Best grasp for each candidate of one chunk (see the module docstring)."""
    geometry = _local_geometry(points_ext, normals_ext, n_points, tree, candidates, params)
    priors, kinds, tilts = _approach_option_table(params)
    margin = params.collision_margin
    z = geometry.z_G
    # Depth bands along z_G and the contact-evidence disc, computed once for all rotations.
    z_bands = (
        (z >= PALM_Z) & (z <= FINGERTIP_Z),
        np.abs(z) <= PAD_HALF_LENGTH,
        (z >= PALM_Z - margin) & (z <= FINGERTIP_Z + margin),
        (z < PALM_Z) & (z >= PALM_Z - HOUSING_DEPTH - params.approach_sweep),
        (
            (geometry.coord_1**2 + geometry.coord_2**2 <= params.contact_radius**2)
            & (np.abs(z) <= PAD_HALF_LENGTH)
        ),
    )

    num_k, num_a = geometry.view_ok.shape
    best_selection = np.full((num_k, num_a), -np.inf)
    best_angle = np.zeros((num_k, num_a))
    best = _RotationScore(*(np.zeros((num_k, num_a)) for _ in range(4)))
    # A loop over the few rotations (not over candidates): each step works on (K, A, L)
    # arrays small enough to stay in cache.
    for theta in np.arange(params.num_inplane_angles) * (np.pi / params.num_inplane_angles):
        score = _score_rotation(geometry, z_bands, np.cos(theta), np.sin(theta), priors, params)
        # Prefer the anchor unless another angle is clearly better (clearance, contacts).
        selection = score.quality - params.anchor_preference * np.sin(theta) ** 2
        better = selection > best_selection
        best_selection = np.where(better, selection, best_selection)
        best_angle = np.where(better, theta, best_angle)
        for name in ("quality", "width", "shift", "collisions"):
            setattr(best, name, np.where(better, getattr(score, name), getattr(best, name)))

    # Every approach option's best grasp (K, A, ...); the chosen option's is the grasp.
    angle = best_angle[..., None]
    z_axis = geometry.approach_C.astype(np.float64)
    y_axis = np.cos(angle) * geometry.b1_C + np.sin(angle) * geometry.b2_C
    # The in-plane basis comes from float32 neighbourhood statistics: re-orthonormalise in
    # float64 so that R_CG is a rotation to machine precision (downstream code inverts it).
    y_axis = _normalize(y_axis - np.einsum("kad,kad->ka", y_axis, z_axis)[..., None] * z_axis)[0]
    x_axis = np.cross(y_axis, z_axis)
    option_R_CG = np.stack([x_axis, y_axis, z_axis], axis=-1)
    option_p_CG = (
        points_ext[candidates][:, None, :]
        + params.grasp_depth * z_axis
        + best.shift.astype(np.float64)[..., None] * y_axis
    )
    option_quality = best.quality.astype(np.float64)
    best_a = np.argmax(best_selection, axis=1)
    rows = np.arange(num_k)
    return (
        option_R_CG[rows, best_a],
        option_p_CG[rows, best_a],
        option_quality[rows, best_a],
        best.width[rows, best_a].astype(np.float64),
        kinds[best_a],
        tilts[best_a],
        best.collisions[rows, best_a],
        option_R_CG,
        option_p_CG,
        option_quality,
    )


def compute_grasp_orientations(
    points_C: np.ndarray,
    normals_C: np.ndarray,
    candidate_indices: np.ndarray | None = None,
    params: OrientationParams | None = None,
    kdtree: cKDTree | None = None,
) -> GraspOrientations:
    """Best parallel-jaw grasp at each candidate point (all points when indices are None).

    points_C, normals_C: (N, 3) in the camera frame; normals toward the camera.
    kdtree: an optional prebuilt cKDTree of points_C, to share across calls on one cloud.
    """
    params = params or OrientationParams()
    points_C = np.asarray(points_C, dtype=np.float64).reshape(-1, 3)
    normals_C = np.asarray(normals_C, dtype=np.float64).reshape(-1, 3)
    if points_C.shape != normals_C.shape:
        raise ValueError(f"points {points_C.shape} and normals {normals_C.shape} differ")
    n_points = len(points_C)
    if candidate_indices is None:
        candidate_indices = np.arange(n_points)
    candidate_indices = np.asarray(candidate_indices, dtype=np.int64).reshape(-1)
    if n_points == 0 or len(candidate_indices) == 0:
        return GraspOrientations.empty()
    if candidate_indices.min() < 0 or candidate_indices.max() >= n_points:
        raise IndexError("candidate index out of range of the cloud")

    # Non-finite points (should a caller pass them) are parked far away: never neighbours.
    finite = np.isfinite(points_C).all(axis=1)
    if not finite.all():
        points_C = np.where(finite[:, None], points_C, _SENTINEL_DISTANCE)
        normals_C = np.where(finite[:, None], normals_C, 0.0)
        kdtree = None
    tree = kdtree if kdtree is not None else cKDTree(points_C)
    points_ext = np.vstack([points_C, np.full((1, 3), _SENTINEL_DISTANCE)])
    normals_ext = np.vstack([clean_normals(points_C, normals_C), np.zeros((1, 3))])

    num_approaches = len(params.approach_tilts_deg) + (params.camera_approach_prior > 0.0)
    per_candidate = num_approaches * min(params.max_neighbours, n_points)
    chunk = max(1, _CHUNK_ELEMENTS // per_candidate)
    parts = [
        _evaluate_chunk(
            points_ext, normals_ext, n_points, tree, candidate_indices[start : start + chunk], params
        )
        for start in range(0, len(candidate_indices), chunk)
    ]
    columns = (np.concatenate(column) for column in zip(*parts))
    R_CG, p_CG, quality, width, kinds, tilts, collisions, option_R_CG, option_p_CG, option_quality = columns
    quality = np.where(finite[candidate_indices], quality, 0.0)  # no grasp at a NaN point
    option_quality = np.where(finite[candidate_indices, None], option_quality, 0.0)
    return GraspOrientations(
        candidate_indices=candidate_indices,
        R_CG=R_CG,
        p_CG=p_CG,
        quality=quality,
        width=width,
        approach_kind=kinds.astype(np.int64),
        approach_tilt_deg=tilts.astype(np.float64),
        collisions=collisions.astype(np.int64),
        option_R_CG=option_R_CG,
        option_p_CG=option_p_CG,
        option_quality=option_quality,
    )
