"""Grasp proposals from per-point scores, and the `rigid` / `random` baseline scorers."""

import numpy as np
import pytest

from aograsp_drake.grasping import (
    GraspProposal,
    RandomPointScorer,
    RigidGraspScorer,
    available_point_scorers,
    baselines,
    grasp_poses_in_world,
    make_point_scorer,
    propose_grasps,
    register_point_scorer,
    synthetic,
)


@pytest.fixture(scope="module")
def bar_scene():
    return synthetic.door_with_bar_handle(np.random.default_rng(5), n_points=2048)


@pytest.fixture(scope="module")
def rigid_scores(bar_scene):
    return make_point_scorer("rigid").score_points(
        bar_scene.points_C, bar_scene.normals_C, np.random.default_rng(0)
    )


def _smooth_scores(cloud, center_C, length=0.05):
    """A made-up score field peaking at center_C (a stand-in for network scores)."""
    return np.exp(-np.sum((cloud.points_C - center_C) ** 2, axis=1) / length**2)


def test_nms_spreads_proposals_and_top_k_is_respected(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"], length=0.1)
    for top_k, nms_radius in [(10, 0.03), (5, 0.06), (3, 0.0)]:
        proposals = propose_grasps(
            bar_scene.points_C, bar_scene.normals_C, scores, top_k=top_k, nms_radius=nms_radius
        )
        assert len(proposals) == top_k
        positions = np.array([proposal.p_CG for proposal in proposals])
        distances = np.linalg.norm(positions[:, None] - positions[None], axis=-1)
        off_diagonal = distances[~np.eye(len(proposals), dtype=bool)]
        assert off_diagonal.min() >= nms_radius
    # Without NMS the smooth peak would put them all within a few mm of each other.
    clustered = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=10, nms_radius=0.0)
    spread = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=10)
    assert np.ptp([p.p_CG for p in spread], axis=0).max() > np.ptp([p.p_CG for p in clustered], axis=0).max()


def test_proposals_are_sorted_by_score_times_quality_or_by_score(bar_scene):
    rng = np.random.default_rng(6)
    # Few distinct score levels force ties that quality must break.
    scores = np.round(rng.uniform(0.0, 1.0, len(bar_scene.points_C)), 1)
    proposals = propose_grasps(
        bar_scene.points_C, bar_scene.normals_C, scores, top_k=20, nms_radius=0.01, ranking="score"
    )
    keys = [(proposal.score, proposal.quality) for proposal in proposals]
    assert keys == sorted(keys, reverse=True)
    by_product = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=20, nms_radius=0.01)
    keys = [(proposal.score * proposal.quality, proposal.score) for proposal in by_product]
    assert keys == sorted(keys, reverse=True)
    # The product lets a clearly better grasp at a slightly lower score win: the orders differ.
    assert [p.point_index for p in by_product] != [p.point_index for p in proposals]
    with pytest.raises(ValueError, match="ranking"):
        propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, ranking="quality")
    # Proposals come from the candidate pool: the 200 highest-scoring points.
    pool_floor = np.sort(scores)[-200]
    assert all(proposal.score >= pool_floor for proposal in proposals)
    assert all(scores[proposal.point_index] == proposal.score for proposal in proposals)


def test_candidate_pool_limits_where_proposals_come_from(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"])
    proposals = propose_grasps(
        bar_scene.points_C, bar_scene.normals_C, scores, top_k=10, candidate_pool=3, nms_radius=0.0
    )
    assert len(proposals) == 3
    assert {p.point_index for p in proposals} == set(np.argsort(-scores)[:3].tolist())


def test_a_grasp_on_the_handle_pulls_along_the_door_normal_not_the_bars_side(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"], length=0.02)
    door_normal_C = np.array([0.0, 0.0, -1.0])  # the door faces the camera
    on_handle = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=5)
    local = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=5, part_normal_radius=0.0)
    for part, own in zip(on_handle, local):
        assert part.point_index == own.point_index
        # radius 0: the grasp point's own normal, unchanged.
        normal_C = bar_scene.normals_C[own.point_index]
        np.testing.assert_allclose(
            own.direction_of_motion_G, own.X_CG[:3, :3].T @ (normal_C / np.linalg.norm(normal_C)), atol=1e-9
        )
        motion_C = part.X_CG[:3, :3] @ part.direction_of_motion_G
        assert motion_C @ door_normal_C > 0.9
    # The bar's sides and top give some local normals far from the door's.
    local_C = [p.X_CG[:3, :3] @ p.direction_of_motion_G for p in local]
    assert min(m @ door_normal_C for m in local_C) < min(
        (p.X_CG[:3, :3] @ p.direction_of_motion_G) @ door_normal_C for p in on_handle
    )


def test_proposal_fields(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"])
    proposals = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=5)
    assert proposals and all(isinstance(p, GraspProposal) for p in proposals)
    for proposal in proposals:
        X_CG = proposal.X_CG
        assert X_CG.shape == (4, 4)
        np.testing.assert_allclose(X_CG[3], [0.0, 0.0, 0.0, 1.0])
        np.testing.assert_allclose(X_CG[:3, :3].T @ X_CG[:3, :3], np.eye(3), atol=1e-9)
        assert np.linalg.det(X_CG[:3, :3]) == pytest.approx(1.0)
        # Direction of motion: unit, the part's outward surface normal around the grasp point, in G.
        assert np.linalg.norm(proposal.direction_of_motion_G) == pytest.approx(1.0)
        # Pulling away from the surface: mostly back along the approach (-z_G).
        assert proposal.direction_of_motion_G[2] < -0.5
        assert 0.0 <= proposal.quality <= 1.0
        assert 0.0 < proposal.width < 0.085
        # The TCP stays within the centring shift of the grasp point.
        assert np.linalg.norm(proposal.p_CG - bar_scene.points_C[proposal.point_index]) < 0.031


def test_world_transform(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"])
    proposals = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=4)
    angle = 0.3
    X_WC = np.eye(4)
    X_WC[:3, :3] = [
        [np.cos(angle), 0.0, np.sin(angle)],
        [0.0, 1.0, 0.0],
        [-np.sin(angle), 0.0, np.cos(angle)],
    ]
    X_WC[:3, 3] = [1.0, -0.5, 1.2]
    X_WG = grasp_poses_in_world(proposals, X_WC)
    assert X_WG.shape == (4, 4, 4)
    for proposal, pose in zip(proposals, X_WG):
        np.testing.assert_allclose(pose, X_WC @ proposal.X_CG)
        np.testing.assert_allclose(proposal.X_WG(X_WC), pose)

    class FakeRigidTransform:  # anything with GetAsMatrix4(), e.g. pydrake's RigidTransform
        def GetAsMatrix4(self):
            return X_WC

    np.testing.assert_allclose(grasp_poses_in_world(proposals, FakeRigidTransform()), X_WG)
    assert grasp_poses_in_world([], X_WC).shape == (0, 4, 4)
    with pytest.raises(ValueError):
        grasp_poses_in_world(proposals, np.eye(3))


def test_empty_tiny_and_degenerate_inputs():
    assert propose_grasps(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0)) == []
    points_C = np.array([[0.0, 0.0, 0.8], [0.05, 0.0, 0.8], [0.0, 0.05, 0.8]])
    normals_C = np.tile([0.0, 0.0, -1.0], (3, 1))
    tiny = propose_grasps(points_C, normals_C, np.array([0.2, 0.9, 0.5]), top_k=10)
    assert 1 <= len(tiny) <= 3
    assert tiny[0].point_index == 1  # best score first
    assert propose_grasps(points_C, normals_C, np.full(3, np.nan)) == []
    with_nan = propose_grasps(points_C, normals_C, np.array([np.nan, 0.1, 0.2]), nms_radius=0.0)
    assert sorted(p.point_index for p in with_nan) == [1, 2]
    assert propose_grasps(points_C, normals_C, np.ones(3), top_k=0) == []
    with pytest.raises(ValueError):
        propose_grasps(points_C, normals_C, np.ones(2))


def test_min_quality_drops_infeasible_grasps(bar_scene):
    scores = np.random.default_rng(7).uniform(size=len(bar_scene.points_C))
    all_grasps = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=50, nms_radius=0.0)
    feasible = propose_grasps(
        bar_scene.points_C, bar_scene.normals_C, scores, top_k=50, nms_radius=0.0, min_quality=0.3
    )
    assert any(p.quality < 0.3 for p in all_grasps)  # random points hit the flat door
    assert feasible and all(p.quality >= 0.3 for p in feasible)


def test_rigid_prefers_the_handle_over_the_flat_door(bar_scene, rigid_scores):
    assert rigid_scores.shape == (len(bar_scene.points_C),)
    assert np.all((rigid_scores >= 0.0) & (rigid_scores <= 1.0))
    offset = np.abs(bar_scene.points_C[:, :2] - bar_scene.truth["bar_center_C"][:2]).max(axis=1)
    door_middle = (bar_scene.labels == synthetic.DOOR) & (offset > 0.08) & (offset < 0.12)
    handle = bar_scene.labels == synthetic.BAR
    assert rigid_scores[handle].mean() > rigid_scores[door_middle].mean() + 0.5
    # Its top proposal grasps the handle.
    best = propose_grasps(bar_scene.points_C, bar_scene.normals_C, rigid_scores, top_k=1)[0]
    assert bar_scene.labels[best.point_index] == synthetic.BAR


def test_rigid_prefers_a_free_edge_over_the_face():
    cloud = synthetic.door_edge_slab(np.random.default_rng(8), n_points=1024)
    scores = RigidGraspScorer().score_points(cloud.points_C, cloud.normals_C)
    X_OC = np.linalg.inv(cloud.truth["X_CO"])
    x_O = (cloud.points_C @ X_OC[:3, :3].T + X_OC[:3, 3])[:, 0]
    face_middle = (cloud.labels == synthetic.FRONT_FACE) & (x_O < -0.1) & (x_O > -0.2)
    edge = cloud.labels == synthetic.SIDE_FACE
    assert scores[edge].mean() > scores[face_middle].mean() + 0.5


def test_rigid_subsampled_scoring_tracks_exact_scoring(bar_scene, rigid_scores):
    subsampled = RigidGraspScorer(max_evaluated_points=512).score_points(
        bar_scene.points_C, bar_scene.normals_C, np.random.default_rng(0)
    )
    assert subsampled.shape == rigid_scores.shape
    handle = bar_scene.labels == synthetic.BAR
    assert subsampled[handle].mean() > subsampled[~handle].mean() + 0.5
    assert np.corrcoef(subsampled, rigid_scores)[0, 1] > 0.6


def test_random_scorer_is_reproducible(bar_scene):
    scorer = make_point_scorer("random")
    first = scorer.score_points(bar_scene.points_C, bar_scene.normals_C, np.random.default_rng(42))
    again = scorer.score_points(bar_scene.points_C, bar_scene.normals_C, np.random.default_rng(42))
    other = scorer.score_points(bar_scene.points_C, bar_scene.normals_C, np.random.default_rng(43))
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    assert first.shape == (len(bar_scene.points_C),)
    assert np.all((first >= 0.0) & (first < 1.0))
    with pytest.raises(ValueError):
        scorer.score_points(bar_scene.points_C, bar_scene.normals_C, None)


def test_scorers_handle_empty_clouds():
    rng = np.random.default_rng(0)
    for name in ("rigid", "random"):
        assert make_point_scorer(name).score_points(np.zeros((0, 3)), np.zeros((0, 3)), rng).shape == (0,)


def test_registry(monkeypatch):
    monkeypatch.setattr(baselines, "_SCORER_FACTORIES", dict(baselines._SCORER_FACTORIES))
    assert {"rigid", "random"} <= set(available_point_scorers())
    assert isinstance(make_point_scorer("rigid"), RigidGraspScorer)
    assert isinstance(make_point_scorer("random"), RandomPointScorer)
    with pytest.raises(ValueError, match="rigid"):
        make_point_scorer("no-such-scorer")

    class ConstantScorer:
        name = "constant"

        def __init__(self, value=0.5):
            self.value = value

        def score_points(self, points_C, normals_C, rng):
            return np.full(len(points_C), self.value)

    register_point_scorer("constant", ConstantScorer)  # how `aograsp` plugs in: one line
    scorer = make_point_scorer("constant", value=0.25)
    assert isinstance(scorer, baselines.PointScorer)
    np.testing.assert_array_equal(scorer.score_points(np.zeros((3, 3)), np.zeros((3, 3)), None), 0.25)
    with pytest.raises(ValueError):
        register_point_scorer("constant", ConstantScorer)
    register_point_scorer("constant", ConstantScorer, overwrite=True)


def _open_door_seen_from_inside(rng, n_body=1500, n_door=800):
    """A cabinet front (plane z = 1 m in C, facing the camera) and a door swung 90° out on its
    right, seen from its inner side: the door's camera-facing normal (-x) points back at the
    cabinet, while the door opens toward +x."""
    body = np.column_stack(
        [rng.uniform(-0.2, 0.2, n_body), rng.uniform(-0.2, 0.2, n_body), np.full(n_body, 1.0)]
    )
    door = np.column_stack(
        [np.full(n_door, 0.25), rng.uniform(-0.2, 0.2, n_door), rng.uniform(0.6, 1.0, n_door)]
    )
    points_C = np.vstack([body, door])
    normals_C = np.vstack([np.tile([0.0, 0.0, -1.0], (n_body, 1)), np.tile([-1.0, 0.0, 0.0], (n_door, 1))])
    free_edge_C = np.array([0.25, 0.0, 0.62])
    return points_C, normals_C, free_edge_C


def test_a_direction_of_motion_toward_the_rest_of_the_object_is_flipped():
    points_C, normals_C, free_edge_C = _open_door_seen_from_inside(np.random.default_rng(3))
    scores = np.exp(-np.sum((points_C - free_edge_C) ** 2, axis=1) / 0.03**2)
    flipped = propose_grasps(points_C, normals_C, scores, top_k=3)
    as_seen = propose_grasps(points_C, normals_C, scores, top_k=3, away_from_object_cos=1.0)
    assert len(flipped) == len(as_seen) == 3
    for away, seen in zip(flipped, as_seen):
        assert away.point_index == seen.point_index
        motion_C = away.X_CG[:3, :3] @ away.direction_of_motion_G
        seen_C = seen.X_CG[:3, :3] @ seen.direction_of_motion_G
        assert seen_C[0] < -0.9  # the inner face's normal: back toward the cabinet
        assert motion_C[0] > 0.9  # away from it, the way the door opens


def test_alternatives_are_the_points_other_approaches_best_first(bar_scene):
    scores = _smooth_scores(bar_scene, bar_scene.truth["bar_center_C"], length=0.1)
    plain = propose_grasps(bar_scene.points_C, bar_scene.normals_C, scores, top_k=6, max_alternatives=0)
    assert all(p.alternatives == () for p in plain)
    proposals = propose_grasps(
        bar_scene.points_C,
        bar_scene.normals_C,
        scores,
        top_k=6,
        max_alternatives=2,
        alternative_quality_ratio=0.3,
    )
    # The alternatives change nothing about the proposals themselves.
    for a, b in zip(plain, proposals, strict=True):
        np.testing.assert_array_equal(a.X_CG, b.X_CG)
    assert any(p.alternatives for p in proposals)
    for proposal in proposals:
        qualities = [quality for _, quality, _ in proposal.alternatives]
        assert len(qualities) <= 2 and qualities == sorted(qualities, reverse=True)
        for X_CG, quality, direction_G in proposal.alternatives:
            R = X_CG[:3, :3]
            np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
            assert quality >= 0.3 * proposal.quality and quality > 0.0
            # Another approach at the same point, pulling the same way in C.
            assert R[:, 2] @ proposal.R_CG[:, 2] < np.cos(np.deg2rad(20.0))
            assert np.linalg.norm(X_CG[:3, 3] - bar_scene.points_C[proposal.point_index]) < 0.031
            np.testing.assert_allclose(
                R @ direction_G, proposal.R_CG @ proposal.direction_of_motion_G, atol=1e-9
            )


def test_the_orientation_settings_of_proposal_params_reach_the_orientation_search(bar_scene, rigid_scores):
    from aograsp_drake.grasping import OrientationParams, ProposalParams

    def first_grasp(orientation):
        kwargs = ProposalParams(top_k=1, orientation=orientation).as_kwargs()
        return propose_grasps(bar_scene.points_C, bar_scene.normals_C, rigid_scores, **kwargs)[0]

    flush = first_grasp(OrientationParams(center_between_pads=False))
    deeper = first_grasp(OrientationParams(center_between_pads=False, grasp_depth=0.02))
    assert deeper.point_index == flush.point_index
    # The TCP moves 2 cm along the approach z_G, nothing else.
    np.testing.assert_allclose(deeper.p_CG - flush.p_CG, 0.02 * flush.R_CG[:, 2], atol=1e-9)
