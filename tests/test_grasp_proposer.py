"""The AO-Grasp LeafSystem alone: an empty cloud gives no proposal; proposals land in world."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.perception import BaseField, Fields, PointCloud

from aograsp_drake.grasping import ProposalParams, make_point_scorer
from aograsp_drake.grasping.synthetic import door_with_bar_handle
from aograsp_drake.systems.grasp_proposer import GraspProposer


def _cloud(points: np.ndarray, normals: np.ndarray) -> PointCloud:
    cloud = PointCloud(len(points), Fields(BaseField.kXYZs | BaseField.kNormals))
    cloud.mutable_xyzs()[:] = points.T
    cloud.mutable_normals()[:] = normals.T
    return cloud


def _evaluate(system, cloud: PointCloud, X_WC: RigidTransform):
    context = system.CreateDefaultContext()
    system.GetInputPort("point_cloud_C").FixValue(context, AbstractValue.Make(cloud))
    system.GetInputPort("X_WC").FixValue(context, AbstractValue.Make(X_WC))
    return system.GetOutputPort("scores").Eval(context), system.GetOutputPort("grasp_proposals").Eval(context)


def test_empty_cloud_gives_no_proposal():
    system = GraspProposer(make_point_scorer("random"))
    scores, proposals = _evaluate(system, _cloud(np.zeros((0, 3)), np.zeros((0, 3))), RigidTransform())
    assert len(scores) == 0 and proposals == []


def test_proposals_are_in_world_and_ranked():
    synthetic = door_with_bar_handle(np.random.default_rng(0), n_points=1024)
    points_C, normals_C = synthetic.points_C, synthetic.normals_C
    X_WC = RigidTransform(RollPitchYaw(0.3, -0.2, 1.0), [0.5, -0.2, 1.1])
    system = GraspProposer(make_point_scorer("random"), ProposalParams(top_k=5), seed=3)
    scores, proposals = _evaluate(system, _cloud(points_C, normals_C), X_WC)
    assert len(scores) == len(points_C)
    assert 1 <= len(proposals) <= 5
    ranked = [p.score * p.quality for p in proposals]  # grasping.proposals.RANKING
    assert ranked == sorted(ranked, reverse=True)
    for proposal in proposals:
        np.testing.assert_allclose(proposal.p_WPoint, X_WC @ points_C[proposal.point_index], atol=1e-9)
        # The TCP sits near its grasp point (the orientation module may centre it between the pads).
        assert np.linalg.norm(proposal.X_WG.translation() - proposal.p_WPoint) < 0.04
