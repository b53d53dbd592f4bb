"""Per-point grasp scores -> ranked, spatially spread 6-DoF grasp proposals.

As in the authors' pipeline, the highest-scoring points (a candidate pool, 200 by default)
become grasp points; our geometric orientation module (`orientations`) gives each its gripper
pose. Proposals are ranked by score x geometric quality (`RANKING`; the point is actionable and
the grasp there holds; ties broken by score), thinned by greedy 3-D non-maximum suppression on
the TCP positions, and the best `top_k` are returned. `ranking="score"` ranks by score alone
(ties broken by quality), as the authors rank their points.

Why the product: on every 4th training-split state (110 clouds, top-1 from a 64-point pool, the
floating-gripper protocol) the shipped AO-Grasp weights succeed in 45/110 ranked by
score x quality against 36/110 by score (`missed`, the gripper closing on nothing: 25 vs 46),
and the rigid baseline in 23/110 against 22/110: the product helps an under-confident point
scorer and does not hurt a geometric one.

Each proposal carries the direction of motion for actuation as in the paper: the surface
normal at the grasp point pointing away from the object (toward the camera), expressed in G.
"""

from dataclasses import dataclass, field, fields

import numpy as np

from aograsp_drake.grasping.handles import homogeneous_transform
from aograsp_drake.grasping.orientations import (
    OrientationParams,
    clean_normals,
    compute_grasp_orientations,
)
from aograsp_drake.settings_checks import range_problems

RANKING = "score_x_quality"
RANKINGS = (RANKING, "score")
# Wider than a handle's protrusion (2-4 cm), so the mean normal around a point on the handle
# is dominated by the door or drawer front behind it; 8 cm rather than 5 starts more pulls the
# opening way on the validation suites (README, "tried" table of 2026-12-22); at 12 cm some
# open doors' pulls start the closing way instead.
PART_NORMAL_RADIUS = 0.08
# An alternative grasp approaches at least this far (20°) from the grasps already offered at
# its point: the camera-ray option of a face seen head-on is the normal approach again.
_DISTINCT_APPROACH_COS = float(np.cos(np.deg2rad(20.0)))


@dataclass
class ProposalParams:
    """How `propose_grasps` turns scores into ranked grasps (the scenario's `proposals:`)."""

    top_k: int = 30  # how many proposals (the planner tries them in order)
    nms_radius: float = 0.03  # m between proposals' TCP positions
    candidate_pool: int = 200  # how many of the highest-scoring points get an orientation
    min_quality: float = 0.0  # drop candidates of lower geometric quality (0 keeps all)
    ranking: str = RANKING  # "score_x_quality" or "score"
    part_normal_radius: float = PART_NORMAL_RADIUS  # m, see propose_grasps
    # Flip a direction of motion that points toward the centroid of the object's cloud (the
    # cosine between them above this; >= 1: never): a part opens away from the rest of the
    # object, and the camera-facing normal of an open door's or lid's inner face points back at
    # the body, so pulling along it shuts the part. A centroid almost across the pull says
    # little (a box flap opened past vertical opens slightly toward the box's centre).
    away_from_object_cos: float = 0.25
    # Each proposal also carries the best grasps of its point's other approach options (up to
    # this many, of at least alternative_quality_ratio of its quality), best first, so that a
    # planner whose arm cannot take a highly scored point's grasp tries another grasp there
    # before a lower-scored point. 0: none.
    max_alternatives: int = 2
    alternative_quality_ratio: float = 0.5
    # The gripper orientation search at each candidate point (orientations.py).
    orientation: OrientationParams = field(default_factory=OrientationParams)

    def problems(self) -> list[str]:
        """The settings `propose_grasps` cannot run with, each naming its field."""
        problems = range_problems(
            self,
            positive=("top_k", "candidate_pool", "part_normal_radius"),
            non_negative=("nms_radius", "max_alternatives"),
            # away_from_object_cos >= 1: never flip.
            at_least={"away_from_object_cos": -1.0},
            within={"min_quality": (0.0, 1.0), "alternative_quality_ratio": (0.0, 1.0)},
        )
        if self.ranking not in RANKINGS:
            problems.append(f"ranking: must be one of {', '.join(RANKINGS)}, got {self.ranking!r}")
        return problems + [f"orientation.{p}" for p in self.orientation.problems()]

    def as_kwargs(self) -> dict:
        """`propose_grasps`'s keyword arguments."""
        kwargs = {f.name: getattr(self, f.name) for f in fields(self)}
        kwargs["orientation_params"] = kwargs.pop("orientation")
        return kwargs


@dataclass
class GraspProposal:
    """One grasp in the camera frame C (frame G per docs/conventions.md)."""

    X_CG: np.ndarray  # (4, 4) pose of the gripper TCP frame G in C
    point_index: int  # index of the grasp point in the input cloud
    score: float  # the point scorer's score at the grasp point
    quality: float  # geometric grasp quality in [0, 1]
    direction_of_motion_G: np.ndarray  # (3,) unit: surface normal away from the object, in G
    width: float  # estimated object width between the fingers, m
    # Other grasps at the same point, best first: (X_CG (4, 4), quality, direction_of_motion_G).
    alternatives: tuple = ()

    @property
    def R_CG(self) -> np.ndarray:
        return self.X_CG[:3, :3]

    @property
    def p_CG(self) -> np.ndarray:
        return self.X_CG[:3, 3]

    def X_WG(self, X_WC) -> np.ndarray:
        """This grasp's pose in the world, given the camera pose X_WC (4x4 or RigidTransform)."""
        return _as_matrix4(X_WC) @ self.X_CG


def _as_matrix4(X) -> np.ndarray:
    """A 4x4 homogeneous matrix from a numpy array or anything with GetAsMatrix4()."""
    if hasattr(X, "GetAsMatrix4"):
        X = X.GetAsMatrix4()
    X = np.asarray(X, dtype=np.float64)
    if X.shape != (4, 4):
        raise ValueError(f"expected a 4x4 pose, got shape {X.shape}")
    return X


def grasp_poses_in_world(proposals: list[GraspProposal], X_WC) -> np.ndarray:
    """X_WG (K, 4, 4) of each proposal given the camera pose X_WC.

    The direction of motion is expressed in G, so it needs no transformation.
    """
    if not proposals:
        return np.zeros((0, 4, 4))
    X_CG = np.stack([proposal.X_CG for proposal in proposals])
    return np.einsum("ij,kjl->kil", _as_matrix4(X_WC), X_CG)


def _greedy_nms(positions: np.ndarray, radius: float, max_keep: int) -> np.ndarray:
    """Indices (into positions, which are sorted best first) kept by greedy 3-D NMS."""
    if radius <= 0.0:
        return np.arange(min(max_keep, len(positions)))
    distances = np.linalg.norm(positions[:, None, :] - positions[None, :, :], axis=-1)
    suppressed = np.zeros(len(positions), dtype=bool)
    kept = []
    # At most candidate_pool (~200) iterations of a vectorised row update: cheap.
    for i in range(len(positions)):
        if suppressed[i]:
            continue
        kept.append(i)
        if len(kept) == max_keep:
            break
        suppressed |= distances[i] < radius
    return np.array(kept, dtype=np.int64)


def part_surface_normals(
    points_C: np.ndarray, normals_C: np.ndarray, indices: np.ndarray, radius: float
) -> np.ndarray:
    """Unit outward normals (K, 3) of the part's surface at points_C[indices]: the mean of the
    camera-facing normals within `radius` of each point, so that a grasp on a handle bar pulls
    along the door's normal rather than along the bar's side or top (the local normal there is
    sideways, and pulling sideways moves neither a hinged door nor a drawer). Where the mean
    cancels out (< 0.1 of unit length) or radius <= 0, the point's own normal."""
    if radius <= 0.0 or len(indices) == 0:
        return clean_normals(points_C[indices], normals_C[indices])
    unit_C = clean_normals(points_C, normals_C)
    own_C = unit_C[indices]
    near = np.linalg.norm(points_C[indices, None, :] - points_C[None, :, :], axis=-1) < radius  # (K, N)
    mean_C = near.astype(np.float64) @ unit_C / near.sum(axis=1, keepdims=True)
    length = np.linalg.norm(mean_C, axis=1, keepdims=True)
    return np.where(length >= 0.1, mean_C / np.maximum(length, 1e-12), own_C)


def propose_grasps(
    points_C: np.ndarray,
    normals_C: np.ndarray,
    scores: np.ndarray,
    top_k: int = ProposalParams.top_k,
    nms_radius: float = ProposalParams.nms_radius,
    candidate_pool: int = ProposalParams.candidate_pool,
    orientation_params: OrientationParams | None = None,
    min_quality: float = ProposalParams.min_quality,
    ranking: str = ProposalParams.ranking,
    part_normal_radius: float = ProposalParams.part_normal_radius,
    away_from_object_cos: float = ProposalParams.away_from_object_cos,
    max_alternatives: int = ProposalParams.max_alternatives,
    alternative_quality_ratio: float = ProposalParams.alternative_quality_ratio,
) -> list[GraspProposal]:
    """Up to top_k grasp proposals, best first (`ranking`: highest score x quality, then score;
    or "score": highest score, then quality).

    points_C, normals_C: (N, 3) in the camera frame, normals toward the camera; scores (N,).
    candidate_pool: how many of the highest-scoring points get an orientation.
    nms_radius: proposals' TCP positions are at least this far apart (m).
    min_quality: drop candidates whose geometric quality is below this (0 keeps all, as the
    authors keep every matched grasp).
    part_normal_radius: the direction of motion is the mean outward normal of the points within
    this radius of the grasp point (m; 0: the grasp point's own normal).
    away_from_object_cos: flip the direction of motion where its cosine to the direction from
    the TCP to the cloud's centroid exceeds this (>= 1: never).
    max_alternatives, alternative_quality_ratio: see `ProposalParams`.
    An empty cloud (or top_k <= 0) gives an empty list.
    """
    if ranking not in RANKINGS:
        raise ValueError(f"ranking must be one of {RANKINGS}, got {ranking!r}")
    points_C = np.asarray(points_C, dtype=np.float64).reshape(-1, 3)
    normals_C = np.asarray(normals_C, dtype=np.float64).reshape(-1, 3)
    scores = np.asarray(scores, dtype=np.float64).reshape(-1)
    if len(scores) != len(points_C):
        raise ValueError(f"{len(scores)} scores for {len(points_C)} points")
    if len(points_C) == 0 or top_k <= 0 or candidate_pool <= 0:
        return []

    # Points with a NaN/inf score (or coordinate) never become grasps.
    usable = np.flatnonzero(np.isfinite(scores) & np.isfinite(points_C).all(axis=1))
    if len(usable) == 0:
        return []
    pool_size = min(candidate_pool, len(usable))
    pool = usable[np.argpartition(-scores[usable], pool_size - 1)[:pool_size]]
    orientations = compute_grasp_orientations(points_C, normals_C, pool, orientation_params)

    pool_scores = scores[pool]
    # np.lexsort sorts by the last key first.
    if ranking == "score":
        order = np.lexsort((-orientations.quality, -pool_scores))
    else:
        order = np.lexsort((-pool_scores, -(pool_scores * orientations.quality)))
    order = order[orientations.quality[order] >= min_quality]
    kept = order[_greedy_nms(orientations.p_CG[order], nms_radius, top_k)]

    # Direction of motion: the outward normal n_C of the part's surface, expressed in G (R_GC n_C).
    direction_C = part_surface_normals(points_C, normals_C, pool[kept], part_normal_radius)
    if away_from_object_cos < 1.0 and len(kept):
        to_centroid_C = points_C[usable].mean(axis=0) - orientations.p_CG[kept]
        to_centroid_C /= np.maximum(np.linalg.norm(to_centroid_C, axis=1, keepdims=True), 1e-12)
        toward = np.einsum("ki,ki->k", direction_C, to_centroid_C) > away_from_object_cos
        direction_C = np.where(toward[:, None], -direction_C, direction_C)
    direction_G = np.einsum("kji,kj->ki", orientations.R_CG[kept], direction_C)
    alternatives = _alternative_grasps(
        orientations, kept, direction_C, max_alternatives, alternative_quality_ratio
    )
    proposals = []
    for row, i in enumerate(kept):
        X_CG = homogeneous_transform(orientations.R_CG[i], orientations.p_CG[i])
        proposals.append(
            GraspProposal(
                X_CG=X_CG,
                point_index=int(pool[i]),
                score=float(pool_scores[i]),
                quality=float(orientations.quality[i]),
                direction_of_motion_G=direction_G[row],
                width=float(orientations.width[i]),
                alternatives=alternatives[row],
            )
        )
    return proposals


def _alternative_grasps(orientations, kept, direction_C, max_alternatives: int, quality_ratio: float) -> list:
    """Per kept candidate: its other approach options' grasps, best first (see ProposalParams)."""
    if max_alternatives <= 0:
        return [()] * len(kept)
    rows = []
    for row, i in enumerate(kept):
        quality = orientations.option_quality[i]
        usable = (quality > 0.0) & (quality >= quality_ratio * orientations.quality[i])
        approaches_C = [orientations.R_CG[i][:, 2]]
        grasps = []
        for a in np.argsort(-quality, kind="stable"):
            if len(grasps) == max_alternatives:
                break
            approach_C = orientations.option_R_CG[i, a][:, 2]
            if not usable[a] or max(approach_C @ taken for taken in approaches_C) > _DISTINCT_APPROACH_COS:
                continue
            approaches_C.append(approach_C)
            X_CG = homogeneous_transform(orientations.option_R_CG[i, a], orientations.option_p_CG[i, a])
            grasps.append((X_CG, float(quality[a]), X_CG[:3, :3].T @ direction_C[row]))
        rows.append(tuple(grasps))
    return rows
