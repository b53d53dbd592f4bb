"""Per-point grasp scorers that share one interface, and their registry.

A scorer maps a cloud to one score per point in [0, 1]:
    scorer.score_points(points_C, normals_C, rng) -> scores (N,)
- `rigid`: geometric grasp quality only (finger clearance, object width across the closing
  axis, pad support, antipodal contact normals; see `orientations`), with no notion of
  actionability. Our stand-in for the paper's Contact-GraspNet baseline: like a rigid-object
  grasp planner it prefers thin, protruding features and free edges (handles, door edges)
  over flat faces, whether or not grasping them can open anything.
- `random`: uniform random scores, i.e. random points on the cloud.
The network scorer registers itself as `aograsp`, e.g.
    register_point_scorer("aograsp", AOGraspNetworkScorer)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol, runtime_checkable

import numpy as np
from scipy.spatial import cKDTree

from aograsp_drake.grasping.orientations import OrientationParams, compute_grasp_orientations
from aograsp_drake.vocabulary import Policy


@runtime_checkable
class PointScorer(Protocol):
    name: str

    def score_points(
        self, points_C: np.ndarray, normals_C: np.ndarray, rng: np.random.Generator
    ) -> np.ndarray:
        """Scores (N,) in [0, 1] for points_C (N, 3) with normals_C (N, 3), camera frame."""
        ...


class RigidGraspScorer:
    """Score = best geometric grasp quality at the point (no actionability).

    max_evaluated_points: evaluate the orientation search on at most this many points (a
    random subset drawn from rng) and give every other point the score of its nearest
    evaluated point; None evaluates all points exactly.
    """

    name = Policy.RIGID.value

    def __init__(
        self, orientation_params: OrientationParams | None = None, max_evaluated_points: int | None = None
    ):
        self.orientation_params = orientation_params or OrientationParams()
        self.max_evaluated_points = max_evaluated_points

    def score_points(
        self, points_C: np.ndarray, normals_C: np.ndarray, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        points_C = np.asarray(points_C, dtype=np.float64).reshape(-1, 3)
        normals_C = np.asarray(normals_C, dtype=np.float64).reshape(-1, 3)
        n_points = len(points_C)
        if n_points == 0:
            return np.zeros(0)
        tree = cKDTree(points_C)
        evaluated = np.arange(n_points)
        if self.max_evaluated_points is not None and n_points > self.max_evaluated_points:
            rng = rng if rng is not None else np.random.default_rng(0)
            evaluated = np.sort(rng.choice(n_points, self.max_evaluated_points, replace=False))
        quality = compute_grasp_orientations(
            points_C, normals_C, evaluated, self.orientation_params, kdtree=tree
        ).quality
        if len(evaluated) == n_points:
            return quality
        _, nearest = cKDTree(points_C[evaluated]).query(points_C)
        return quality[nearest]


class RandomPointScorer:
    """Uniform random scores in [0, 1): the grasp point is a random point of the cloud."""

    name = Policy.RANDOM.value

    def score_points(
        self, points_C: np.ndarray, normals_C: np.ndarray, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        if rng is None:
            raise ValueError("the random scorer needs an explicit rng for reproducibility")
        return rng.uniform(0.0, 1.0, len(np.asarray(points_C).reshape(-1, 3)))


_SCORER_FACTORIES: dict[str, Callable[..., PointScorer]] = {
    RigidGraspScorer.name: RigidGraspScorer,
    RandomPointScorer.name: RandomPointScorer,
}


def register_point_scorer(name: str, factory: Callable[..., PointScorer], overwrite: bool = False) -> None:
    """Make `make_point_scorer(name, **kwargs)` call factory(**kwargs)."""
    if name in _SCORER_FACTORIES and not overwrite:
        raise ValueError(f"point scorer {name!r} is already registered")
    _SCORER_FACTORIES[name] = factory


def available_point_scorers() -> tuple[str, ...]:
    return tuple(sorted(_SCORER_FACTORIES))


def make_point_scorer(name: str, **kwargs) -> PointScorer:
    """A new scorer by registry name ('rigid', 'random', and whatever else is registered)."""
    try:
        factory = _SCORER_FACTORIES[name]
    except KeyError:
        raise ValueError(
            f"unknown point scorer {name!r}; available: {', '.join(available_point_scorers())}"
        ) from None
    return factory(**kwargs)


# `rigid` runs the geometric search on this many random points and propagates it to the rest
# by nearest neighbour: a quarter of the orientation searches of a 4096-point cloud.
RIGID_EVALUATED_POINTS = 1024


def make_policy_scorer(name: str, checkpoint: str | None = None) -> PointScorer:
    """The scorer a policy name stands for, configured as the runner, the evaluation and the
    predict CLI all use it. `aograsp` loads `checkpoint` (None: the shipped weights) and raises
    `learning.checkpoint.CheckpointError` (a ValueError) for a missing or incompatible file."""
    if name == Policy.AOGRASP:
        from aograsp_drake.learning.scorer import AOGraspNetworkScorer

        return AOGraspNetworkScorer.from_checkpoint(checkpoint or None)
    if checkpoint:
        raise ValueError(f"policy {name!r} takes no checkpoint")
    if name == Policy.RIGID:
        return make_point_scorer(Policy.RIGID, max_evaluated_points=RIGID_EVALUATED_POINTS)
    return make_point_scorer(name)
