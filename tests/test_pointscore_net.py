"""PointScoreNet: size, shapes, determinism, and equality with a literal transcription of the
authors' forward pass (NCHW modules, brute-force index ops)."""

from pathlib import Path

import numpy as np
import pytest
import torch
from test_pointnet2_ops import ball_query_reference, fps_reference, three_nn_reference
from torch.nn import functional as F

from aograsp_drake.learning.pointscore_net import PointScoreNet
from aograsp_drake.learning.preprocess import prepare_cloud, reference_permutation, score_cloud
from aograsp_drake.learning.scorer import AOGraspNetworkScorer

# 0.98 M, counted by hand from the spec's layer tables (SA 352,512; FP 593,792; fc 16,640; head 16,641).
EXPECTED_PARAMETERS = 979_585


pytestmark = pytest.mark.usefixtures("single_torch_thread")


def randomise_batch_norms(model: torch.nn.Module, seed: int = 0) -> None:
    """Non-trivial BN statistics and affine terms, so that folding them is actually tested."""
    generator = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for module in model.modules():
            if isinstance(module, torch.nn.modules.batchnorm._BatchNorm):
                c = module.num_features
                module.running_mean.copy_(torch.randn(c, generator=generator) * 0.1)
                module.running_var.copy_(torch.rand(c, generator=generator) + 0.5)
                module.weight.copy_(torch.rand(c, generator=generator) + 0.5)
                module.bias.copy_(torch.randn(c, generator=generator) * 0.1)


def object_like_cloud(n: int, seed: int = 0) -> np.ndarray:
    """A front face and a side face of a box, ~1 m from the camera (camera frame, metres)."""
    rng = np.random.default_rng(seed)
    front = np.stack([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.4, 0.4, n), np.full(n, 1.0)], axis=1)
    side = rng.random(n) < 0.3
    front[side, 0] = 0.3
    front[side, 2] = rng.uniform(1.0, 1.4, side.sum())
    return front + rng.normal(scale=0.002, size=front.shape)


def centred_tensor(points: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(prepare_cloud(points).points)[None]


def reference_forward(model: PointScoreNet, xyz: torch.Tensor) -> torch.Tensor:
    """The authors' PointNet2SemSegSSG + PointScore forward, module by module, in their layout."""
    backbone = model.pointnet2
    points = xyz[0].numpy()
    level_xyz = [points]
    level_features = [torch.from_numpy(points.T.copy())[None]]  # (1, C, N)
    for sa in backbone.SA_modules:
        current = level_xyz[-1]
        centres = current[fps_reference(current, sa.npoint)]
        idx = torch.from_numpy(ball_query_reference(current, centres, sa.radius, sa.nsample))
        grouped_xyz = (
            torch.from_numpy(current.T.copy())[:, idx] - torch.from_numpy(centres.T.copy())[:, :, None]
        )
        grouped = torch.cat([grouped_xyz, level_features[-1][0][:, idx]], dim=0)[None]  # (1, 3 + C, M, K)
        level_features.append(F.max_pool2d(sa.mlps[0](grouped), kernel_size=[1, sa.nsample]).squeeze(-1))
        level_xyz.append(centres)
    features = level_features[-1]
    for level in reversed(range(len(backbone.FP_modules))):
        dist, idx = three_nn_reference(level_xyz[level], level_xyz[level + 1])
        inverse = 1.0 / (torch.from_numpy(dist) + 1e-8)
        weight = inverse / inverse.sum(dim=1, keepdim=True)
        interpolated = (features[0][:, torch.from_numpy(idx)] * weight[None]).sum(-1)[None]
        stacked = torch.cat([interpolated, level_features[level]], dim=1).unsqueeze(-1)
        features = backbone.FP_modules[level].mlp(stacked).squeeze(-1)
    per_point = backbone.fc_layer(features).permute(0, 2, 1)
    head = model.point_score
    return torch.sigmoid(head.mlp2(head.dropout(F.leaky_relu(head.mlp1(per_point))))).squeeze(-1)


def test_parameter_count():
    model = PointScoreNet()
    count = sum(p.numel() for p in model.parameters() if p.requires_grad)
    assert count == EXPECTED_PARAMETERS
    assert abs(count - 0.98e6) < 0.005e6


def test_output_shapes_and_range():
    model = PointScoreNet().eval()
    xyz = centred_tensor(object_like_cloud(1500))
    with torch.inference_mode():
        features = model.point_features(xyz)
        scores = model.scores_from_features(features)
    assert features.shape == (1, 1500, 128)
    assert scores.shape == (1, 1500) and scores.dtype == torch.float32
    assert torch.isfinite(scores).all() and (scores > 0).all() and (scores < 1).all()
    torch.testing.assert_close(scores, model(xyz), rtol=0, atol=0)


def test_eval_forward_equals_reference_transcription():
    model = PointScoreNet().eval()
    randomise_batch_norms(model)
    xyz = centred_tensor(object_like_cloud(1200, seed=1))
    with torch.inference_mode():
        torch.testing.assert_close(model(xyz), reference_forward(model, xyz), rtol=1e-4, atol=2e-5)


def test_train_forward_equals_reference_transcription_and_updates_statistics():
    # dropout 0 so both paths are deterministic; BN uses batch statistics in both. Batch-statistic
    # BN amplifies float32 rounding (~7e-5 on the scores; the two paths agree to 1e-8 in float64).
    torch.manual_seed(0)
    model = PointScoreNet(dropout_p=0.0).train()
    twin = PointScoreNet(dropout_p=0.0).train()
    twin.load_state_dict(model.state_dict())
    xyz = centred_tensor(object_like_cloud(1100, seed=2))
    torch.testing.assert_close(model(xyz), reference_forward(twin, xyz), rtol=1e-3, atol=3e-4)
    for key, value in model.state_dict().items():
        torch.testing.assert_close(value, twin.state_dict()[key], rtol=1e-4, atol=1e-5, msg=key)
    assert int(model.state_dict()["pointnet2.fc_layer.1.num_batches_tracked"]) == 1


def test_gradients_reach_every_parameter():
    model = PointScoreNet().train()
    model(centred_tensor(object_like_cloud(1100, seed=3))).mean().backward()
    assert all(p.grad is not None and torch.isfinite(p.grad).all() for p in model.parameters())


def test_dropout_only_in_training():
    model = PointScoreNet()
    randomise_batch_norms(model)
    xyz = centred_tensor(object_like_cloud(1100, seed=4))
    features = model.eval().point_features(xyz).detach()
    model.train()
    assert not torch.equal(model.scores_from_features(features), model.scores_from_features(features))
    model.eval()
    assert torch.equal(model.scores_from_features(features), model.scores_from_features(features))


def test_batch_equals_single_clouds():
    model = PointScoreNet().eval()
    randomise_batch_norms(model)
    clouds = torch.cat([centred_tensor(object_like_cloud(1100, seed=s)) for s in (5, 6)])
    with torch.inference_mode():
        together = model(clouds)
        for b in range(2):
            torch.testing.assert_close(together[b], model(clouds[b : b + 1])[0], rtol=1e-5, atol=1e-6)


def test_batch_over_two_threads_equals_one_thread_and_keeps_grad_mode():
    # With 2 torch threads an inference batch runs as groups of clouds on a thread pool.
    model = PointScoreNet().eval()
    randomise_batch_norms(model)
    clouds = torch.cat([centred_tensor(object_like_cloud(1100, seed=s)) for s in (8, 9, 10)])
    with torch.inference_mode():
        one_thread = model(clouds)
    torch.set_num_threads(2)
    try:
        with torch.inference_mode():
            two_threads = model(clouds)
            from_features = model.scores_from_features(model.point_features(clouds))
        with torch.no_grad():
            no_grad = model(clouds)
        assert torch.get_num_threads() == 2  # restored
    finally:
        torch.set_num_threads(1)
    assert two_threads.is_inference() and not no_grad.requires_grad and not no_grad.is_inference()
    torch.testing.assert_close(two_threads, one_thread, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(no_grad, one_thread, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(from_features, one_thread, rtol=1e-5, atol=1e-6)


def test_score_cloud_is_deterministic_and_in_input_order():
    model = PointScoreNet()
    randomise_batch_norms(model)
    model.train()
    points = object_like_cloud(1100, seed=7)
    first = score_cloud(model, points, shuffle_like_reference=True)
    assert model.training  # restored
    np.testing.assert_array_equal(first, score_cloud(model, points, shuffle_like_reference=True))
    assert first.shape == (1100,) and first.dtype == np.float32

    # Scores refer to input points: the network saw points[order], so feeding that order
    # directly (no shuffle) must reproduce the same per-point scores.
    order = reference_permutation(len(points))
    np.testing.assert_array_equal(score_cloud(model, points[order])[np.argsort(order)], first)
    # And the shuffle changes what the network computes (order-dependent sampling).
    assert not np.array_equal(score_cloud(model, points), first)


def test_reference_permutation_is_the_authors_global_shuffle():
    points = np.random.default_rng(8).normal(size=(500, 3))
    saved = np.random.get_state()
    try:
        shuffled = points.copy()
        np.random.seed(0)
        np.random.shuffle(shuffled)
    finally:
        np.random.set_state(saved)
    np.testing.assert_array_equal(points[reference_permutation(500)], shuffled)


def test_prepare_cloud_centres_in_float64_and_validates():
    points = object_like_cloud(300, seed=9)
    prepared = prepare_cloud(points, shuffle_like_reference=True)
    np.testing.assert_array_equal(
        prepared.points, (points - points.mean(0))[prepared.order].astype(np.float32)
    )
    np.testing.assert_allclose(prepared.mean_C, points.mean(0))
    centred = (points - points.mean(0)).astype(np.float32)
    np.testing.assert_array_equal(prepared.to_input_order(prepared.points), centred)
    with pytest.raises(ValueError, match="non-finite"):
        prepare_cloud(np.array([[0.0, 0.0, np.nan]]))
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        prepare_cloud(np.zeros((4, 2)))


REFERENCE_SCORES = Path(__file__).parent / "data" / "pointscore_reference_scores.npz"
# The weights those scores were stored with (the default before the recipe's model replaced it).
REFERENCE_WEIGHTS = Path(__file__).parents[1] / "models" / "aograsp" / "seven_stages.pt"


def reference_logits(model: PointScoreNet, points: np.ndarray, shuffle: bool) -> np.ndarray:
    """The head's pre-sigmoid output per input point: the reference weights score these boxes
    ~1e-3, where an absolute score tolerance says little, so the logits are compared too."""
    prepared = prepare_cloud(points, shuffle_like_reference=shuffle)
    head = model.point_score
    with torch.inference_mode():
        features = model.point_features(torch.from_numpy(prepared.points)[None])
        logits = head.mlp2(F.leaky_relu(head.mlp1(features), negative_slope=0.01))[0, :, 0]
    return prepared.to_input_order(logits.numpy())


def test_reference_weights_reproduce_stored_scores():
    """Scores of the seven-stage weights (the shipped default until the recipe's model) on
    three 4096-point clouds (the last in the authors' shuffled order), stored from the
    implementation before the speed work of issue 20 (commit 5099bf8): any change to sampling,
    grouping or the layers' arithmetic beyond float rounding shows here, at batch 1 and batched."""
    reference = np.load(REFERENCE_SCORES)
    model = AOGraspNetworkScorer.from_checkpoint(REFERENCE_WEIGHTS).model
    clouds = [object_like_cloud(4096, seed) for seed in range(3)]
    shuffles = (False, False, True)
    for cloud, shuffle, scores, logits in zip(clouds, shuffles, reference["scores"], reference["logits"]):
        np.testing.assert_allclose(
            score_cloud(model, cloud, shuffle_like_reference=shuffle), scores, atol=1e-5, rtol=0
        )
        np.testing.assert_allclose(reference_logits(model, cloud, shuffle), logits, atol=1e-4, rtol=0)
    batch = torch.from_numpy(np.stack([prepare_cloud(cloud).points for cloud in clouds[:2]]))
    with torch.inference_mode():
        batched = model(batch).numpy()
    np.testing.assert_allclose(batched, reference["scores"][:2], atol=1e-5, rtol=0)
