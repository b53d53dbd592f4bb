"""The AO-Grasp LeafSystem: a segmented partial cloud -> per-point scores and ranked 6-DoF grasps.

The point scorer is pluggable (`aograsp_drake.grasping.make_point_scorer`): `aograsp` (the
PointNet++ point predictor), `rigid` (geometric grasp quality only) or `random`, so every
policy runs through the same system and the same proposal code. Outputs are computed on
demand and cached by Drake per input value: a planner that pulls them once (at perception
time) renders and scores once.

Input ports:
    point_cloud_C: PointCloud with xyzs + normals, camera frame C.
    X_WC: RigidTransform of the camera frame in world.
Output ports:
    scores: np.ndarray (N,), in the cloud's point order.
    grasp_proposals: list[WorldGraspProposal], best first, empty when there is no cloud.
"""

import dataclasses as dc
import logging

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import Meshcat, Rgba
from pydrake.math import RigidTransform
from pydrake.perception import BaseField, Fields, PointCloud
from pydrake.systems.framework import LeafSystem, ValueProducer

from aograsp_drake.grasping import PointScorer, ProposalParams, propose_grasps

_logger = logging.getLogger(__name__)


@dc.dataclass
class WorldGraspProposal:
    """A grasp in world: the TCP pose, the pull direction in G, and where it came from."""

    X_WG: RigidTransform
    direction_of_motion_G: np.ndarray
    score: float
    quality: float
    point_index: int
    p_WPoint: np.ndarray
    # Other grasps at the same point, best first: (X_WG, direction_of_motion_G).
    alternatives: tuple = ()


@dc.dataclass
class ProposalResult:
    scores: np.ndarray
    proposals: list


class GraspProposer(LeafSystem):
    def __init__(
        self,
        scorer: PointScorer,
        params: ProposalParams | None = None,
        seed: int = 0,
        meshcat: Meshcat | None = None,
    ):
        """`params`: how scores become ranked grasps (defaults: `ProposalParams()`)."""
        LeafSystem.__init__(self)
        self._scorer = scorer
        self._params = params or ProposalParams()
        self._seed = int(seed)
        self._meshcat = meshcat
        self._cloud = self.DeclareAbstractInputPort(
            "point_cloud_C", AbstractValue.Make(PointCloud(0, Fields(BaseField.kXYZs | BaseField.kNormals)))
        )
        self._X_WC = self.DeclareAbstractInputPort("X_WC", AbstractValue.Make(RigidTransform()))
        self._result = self.DeclareCacheEntry(
            description="scores and proposals",
            value_producer=ValueProducer(
                allocate=lambda: AbstractValue.Make(ProposalResult(np.zeros(0), [])), calc=self._calc_result
            ),
            prerequisites_of_calc={self.all_input_ports_ticket()},
        )
        ticket = {self._result.ticket()}
        self.DeclareAbstractOutputPort(
            "scores", lambda: AbstractValue.Make(np.zeros(0)), self._calc_scores, prerequisites_of_calc=ticket
        )
        self.DeclareAbstractOutputPort(
            "grasp_proposals",
            lambda: AbstractValue.Make([]),
            self._calc_proposals,
            prerequisites_of_calc=ticket,
        )

    def params(self) -> ProposalParams:
        return self._params

    def _calc_result(self, context, value) -> None:
        cloud: PointCloud = self._cloud.Eval(context)
        X_WC: RigidTransform = self._X_WC.Eval(context)
        points_C = cloud.xyzs().T.astype(np.float64)
        if len(points_C) == 0:
            value.set_value(ProposalResult(np.zeros(0), []))
            return
        normals_C = cloud.normals().T.astype(np.float64)
        scores = np.asarray(self._scorer.score_points(points_C, normals_C, np.random.default_rng(self._seed)))
        proposals_C = propose_grasps(points_C, normals_C, scores, **self._params.as_kwargs())
        proposals = [
            WorldGraspProposal(
                X_WG=X_WC @ RigidTransform(proposal.X_CG),
                direction_of_motion_G=np.asarray(proposal.direction_of_motion_G, float),
                score=float(proposal.score),
                quality=float(proposal.quality),
                point_index=int(proposal.point_index),
                p_WPoint=X_WC @ points_C[proposal.point_index],
                alternatives=tuple(
                    (X_WC @ RigidTransform(X_CG), np.asarray(direction_G, float))
                    for X_CG, _, direction_G in proposal.alternatives
                ),
            )
            for proposal in proposals_C
        ]
        value.set_value(ProposalResult(scores, proposals))
        if self._meshcat is not None:
            self._show(points_C, scores, X_WC, proposals)

    def _calc_scores(self, context, output) -> None:
        output.set_value(self._result.Eval(context).scores)

    def _calc_proposals(self, context, output) -> None:
        output.set_value(self._result.Eval(context).proposals)

    def _show(self, points_C, scores, X_WC, proposals) -> None:
        """The heatmap (blue = 0 to red = 1) and the top-k TCP frames in Meshcat."""
        cloud = PointCloud(len(points_C), Fields(BaseField.kXYZs | BaseField.kRGBs))
        cloud.mutable_xyzs()[:] = _transform(X_WC, points_C).T
        s = np.clip(scores, 0.0, 1.0)
        rgb = np.stack([255 * s, 64 * (1 - np.abs(2 * s - 1)), 255 * (1 - s)])
        cloud.mutable_rgbs()[:] = rgb.astype(np.uint8)
        self._meshcat.SetObject("/aograsp/heatmap", cloud, point_size=0.006)
        self._meshcat.Delete("/aograsp/proposals")
        for i, proposal in enumerate(proposals):
            path = f"/aograsp/proposals/{i}"
            _add_triad(self._meshcat, path, proposal.X_WG, opacity=1.0 if i == 0 else 0.4)


def _transform(X_WC: RigidTransform, points_C: np.ndarray) -> np.ndarray:
    return (X_WC.rotation().matrix() @ points_C.T).T + X_WC.translation()


def _add_triad(
    meshcat: Meshcat,
    path: str,
    X_WG: RigidTransform,
    length: float = 0.06,
    radius: float = 0.003,
    opacity: float = 1.0,
):
    """Three thin cylinders (x red, y green, z blue): Meshcat has no SetTriad."""
    from pydrake.geometry import Cylinder
    from pydrake.math import RollPitchYaw

    meshcat.SetTransform(path, X_WG)
    for axis, rpy, color in (
        ("x", [0, np.pi / 2, 0], Rgba(1, 0, 0, opacity)),
        ("y", [np.pi / 2, 0, 0], Rgba(0, 1, 0, opacity)),
        ("z", [0, 0, 0], Rgba(0, 0, 1, opacity)),
    ):
        offset = {"x": [length / 2, 0, 0], "y": [0, length / 2, 0], "z": [0, 0, length / 2]}[axis]
        meshcat.SetObject(f"{path}/{axis}", Cylinder(radius, length), color)
        meshcat.SetTransform(f"{path}/{axis}", RigidTransform(RollPitchYaw(rpy), offset))
