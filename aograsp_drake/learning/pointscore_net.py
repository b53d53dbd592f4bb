"""The AO-Grasp point-score network: PointNet++ single-scale segmentation backbone + score head.

The module tree mirrors the authors' `Model_PointScore` (attribute names, layer order, shapes)
so that their published state dict, minus its `siamese_pointnet.*` training-only copy, loads
with `strict=True`; see ../shared/aograsp_checkpoint_format.md (our copy of the facts) and
`checkpoint.py`. Input: (B, N, 3) float32 camera-frame points in metres, already mean-centred.
"""

from collections.abc import Sequence
from typing import NamedTuple

import torch
from torch import nn
from torch.nn import functional as F

from aograsp_drake.learning import pointnet2_ops as ops

FEATURE_DIM = 128
DEFAULT_RADII = (0.1, 0.2, 0.4, 0.8)
DEFAULT_NSAMPLES = (32, 32, 32, 32)
DEFAULT_DROPOUT = 0.3
# Centres per set-abstraction level and the MLP widths after the grouped input.
SA_NPOINTS = (1024, 256, 64, 16)
SA_MLPS = ((3, 32, 32, 64), (64, 64, 64, 128), (128, 128, 128, 256), (256, 256, 256, 512))
# FP_modules[i] in module order (index 0 is the finest level, applied last).
FP_MLPS = ((128 + 3, 128, 128, 128), (256 + 64, 256, 128), (256 + 128, 256, 256), (512 + 256, 256, 256))


def _shared_mlp(channels: Sequence[int]) -> nn.Sequential:
    """1×1 Conv2d (no bias) → BatchNorm2d → ReLU per layer: the reference `build_shared_mlp`.

    The modules are kept (rather than nn.Linear) because they define the checkpoint's key names
    and weight shapes (out, in, 1, 1); `_PointwiseStack` evaluates them on point-major data.
    """
    layers: list[nn.Module] = []
    for c_in, c_out in zip(channels[:-1], channels[1:]):
        layers += [
            nn.Conv2d(c_in, c_out, kernel_size=1, bias=False),
            nn.BatchNorm2d(c_out),
            nn.ReLU(inplace=True),
        ]
    return nn.Sequential(*layers)


def _batch_norm_last_dim(bn: nn.modules.batchnorm._BatchNorm, x: torch.Tensor) -> torch.Tensor:
    """`bn` over the channels of a point-major x (..., C), with nn.BatchNorm's exact semantics
    (batch statistics and running-average updates in training, running statistics in eval)."""
    momentum = bn.momentum
    if bn.training and bn.track_running_stats:
        bn.num_batches_tracked.add_(1)
        if momentum is None:  # cumulative moving average, as nn.BatchNorm does
            momentum = 1.0 / float(bn.num_batches_tracked)
    use_batch_stats = bn.training or not bn.track_running_stats
    flat = F.batch_norm(
        x.reshape(-1, x.shape[-1]),
        bn.running_mean,
        bn.running_var,
        bn.weight,
        bn.bias,
        use_batch_stats,
        0.0 if momentum is None else momentum,
        bn.eps,
    )
    return flat.view(x.shape)


# Rows (points or centre×neighbour pairs) per inference chunk: keeps each layer's activations to
# a few MiB (4096 rows × <= 256 channels) rather than a whole SA level's (32768 rows at level 0).
_INFERENCE_CHUNK_ROWS = 4096


class _PointwiseStack:
    """The (Conv 1×1 → BN → ReLU)* layers of one shared MLP, run on point-major data (..., C).

    A 1×1 convolution is a matrix product over the channel axis; done as F.linear on
    point-major rows it needs no layout conversion (mkldnn reorders NCHW on every call). In eval
    mode each BatchNorm is folded into its layer (scale = γ / sqrt(σ² + eps)), which saves two
    passes over the activations per layer and changes results only by float rounding; the
    inputs can then also be processed in cache-sized chunks. Batch statistics (training) need
    all rows at once, so then there is a single chunk.
    """

    def __init__(self, layers: nn.Sequential):
        modules = list(layers)
        self.pairs = list(zip(modules[0::3], modules[1::3]))
        self.batch_statistics = any(bn.training or not bn.track_running_stats for _, bn in self.pairs)
        self.folded = None
        if not self.batch_statistics:
            self.folded = []
            for conv, bn in self.pairs:
                scale = bn.weight * torch.rsqrt(bn.running_var + bn.eps)
                self.folded.append(
                    (conv.weight.flatten(1) * scale[:, None], bn.bias - bn.running_mean * scale)
                )

    def chunks(self, num_items: int, rows_per_item: int) -> list[slice]:
        """Slices of items (centres or points) to process at a time."""
        if self.batch_statistics:
            return [slice(0, num_items)]
        step = max(1, _INFERENCE_CHUNK_ROWS // max(1, rows_per_item))
        return [slice(start, start + step) for start in range(0, num_items, step)]

    def __call__(self, x: torch.Tensor, first_layer: int = 0) -> torch.Tensor:
        """x (..., C_in) -> (..., C_out); from layer `first_layer` on (eval only) when the
        caller has applied the earlier ones itself."""
        if self.folded is not None:
            for weight, bias in self.folded[first_layer:]:
                x = F.relu_(F.linear(x, weight, bias))
            return x
        assert first_layer == 0, "layers are only split off in eval mode"
        for conv, bn in self.pairs:
            x = F.relu_(_batch_norm_last_dim(bn, F.linear(x, conv.weight.flatten(1))))
        return x


class LevelGeometry(NamedTuple):
    """What one SA level and its matching FP level need to know about the points.

    points (B, N, 3) the level's input points; centres (B, M, 3) their FPS sample;
    neighbour_idx (B, M, nsample) ball-query indices into points; nn_idx, nn_weight (B, N, 3)
    each point's 3 nearest centres and inverse-distance weights.
    """

    points: torch.Tensor
    centres: torch.Tensor
    neighbour_idx: torch.Tensor
    nn_idx: torch.Tensor
    nn_weight: torch.Tensor


def _concat(pieces: list[torch.Tensor], dim: int) -> torch.Tensor:
    return pieces[0] if len(pieces) == 1 else torch.cat(pieces, dim=dim)


class SetAbstraction(nn.Module):
    """Ball-query grouping of [neighbour xyz − centre xyz, neighbour features] around given
    centres, shared MLP, max-pool over the neighbours."""

    def __init__(self, npoint: int, radius: float, nsample: int, mlp: Sequence[int]):
        super().__init__()
        self.npoint = npoint
        self.radius = radius
        self.nsample = nsample
        # A list of one MLP: the reference's multi-scale container, kept for the key names.
        self.mlps = nn.ModuleList([_shared_mlp([mlp[0] + 3, *mlp[1:]])])

    def forward(
        self, xyz: torch.Tensor, features: torch.Tensor, new_xyz: torch.Tensor, neighbour_idx: torch.Tensor
    ) -> torch.Tensor:
        """xyz (B, N, 3), features (B, N, C), centres (B, M, 3), neighbour_idx (B, M, K)
        -> features (B, M, C')."""
        mlp = _PointwiseStack(self.mlps[0])
        # One gather of [xyz, features] rows; the centre is then subtracted from the xyz part.
        table = torch.cat([xyz, features], dim=-1)
        if mlp.folded is not None and table.shape[-1] >= mlp.folded[0][0].shape[0]:
            return self._forward_projected_first(mlp, table, new_xyz, neighbour_idx)
        pieces = []
        for centres in mlp.chunks(new_xyz.shape[1], xyz.shape[0] * self.nsample):
            grouped = ops.gather_rows(table, neighbour_idx[:, centres])  # (B, m, K, 3 + C)
            grouped[..., :3] -= new_xyz[:, centres].unsqueeze(2)
            pieces.append(mlp(grouped).amax(dim=2))
        return _concat(pieces, dim=1)

    def _forward_projected_first(
        self, mlp: _PointwiseStack, table: torch.Tensor, new_xyz: torch.Tensor, neighbour_idx: torch.Tensor
    ) -> torch.Tensor:
        """Eval, first layer at least as wide in as out: the layer is linear, so
        W·[xyz_j − c, f_j] + b = (W·[xyz_j, f_j]) − (W_xyz·c − b). Projecting each point once and
        each centre once, then gathering the projections, does the layer's product on N + M rows
        instead of M·K (levels 1-3: ~9 % of the forward's FLOPs); float rounding differs only."""
        weight, bias = mlp.folded[0]
        projected = F.linear(table, weight)  # (B, N, C1)
        centre_terms = F.linear(new_xyz, weight[:, :3], -bias)  # (B, M, C1)
        pieces = []
        for centres in mlp.chunks(new_xyz.shape[1], table.shape[0] * self.nsample):
            grouped = ops.gather_rows(projected, neighbour_idx[:, centres])  # (B, m, K, C1)
            grouped -= centre_terms[:, centres].unsqueeze(2)
            pieces.append(mlp(F.relu_(grouped), first_layer=1).amax(dim=2))
        return _concat(pieces, dim=1)


class FeaturePropagation(nn.Module):
    """Three-NN inverse-distance interpolation from the coarser level, concatenated with the
    skip features of the finer level, then a shared MLP."""

    def __init__(self, mlp: Sequence[int]):
        super().__init__()
        self.mlp = _shared_mlp(mlp)

    def forward(
        self,
        fine_features: torch.Tensor,
        coarse_features: torch.Tensor,
        nn_idx: torch.Tensor,
        nn_weight: torch.Tensor,
    ) -> torch.Tensor:
        """(B, n, C_skip), (B, m, C), three-NN of the fine points among the coarse ones
        (B, n, 3) indices and weights -> (B, n, C')."""
        mlp = _PointwiseStack(self.mlp)
        pieces = []
        if mlp.folded is not None:
            # The first layer is linear and so is the interpolation: W_c·Σ w_k coarse_k =
            # Σ w_k (W_c·coarse_k), so the coarse features are projected on their m rows before
            # being interpolated to the n > m fine points (~12 % of the forward's FLOPs saved).
            weight, bias = mlp.folded[0]
            channels = coarse_features.shape[-1]
            projected = F.linear(coarse_features, weight[:, :channels])  # (B, m, C1)
            skip_weight = weight[:, channels:].contiguous()
            for points in mlp.chunks(fine_features.shape[1], fine_features.shape[0]):
                first = F.linear(fine_features[:, points], skip_weight, bias)
                first += ops.three_interpolate(projected, nn_idx[:, points], nn_weight[:, points])
                pieces.append(mlp(F.relu_(first), first_layer=1))
            return _concat(pieces, dim=1)
        for points in mlp.chunks(fine_features.shape[1], fine_features.shape[0]):
            interpolated = ops.three_interpolate(coarse_features, nn_idx[:, points], nn_weight[:, points])
            pieces.append(mlp(torch.cat([interpolated, fine_features[:, points]], dim=-1)))
        return _concat(pieces, dim=1)


class PointNet2Backbone(nn.Module):
    """PointNet++ SSG segmentation backbone: 4 SA levels, 4 FP levels, Conv1d-BN-ReLU tail."""

    def __init__(self, radii: Sequence[float] = DEFAULT_RADII, nsamples: Sequence[int] = DEFAULT_NSAMPLES):
        super().__init__()
        if len(radii) != len(SA_NPOINTS) or len(nsamples) != len(SA_NPOINTS):
            raise ValueError(f"need {len(SA_NPOINTS)} radii and nsamples, got {radii}, {nsamples}")
        self.SA_modules = nn.ModuleList(
            SetAbstraction(npoint, float(r), int(k), mlp)
            for npoint, r, k, mlp in zip(SA_NPOINTS, radii, nsamples, SA_MLPS)
        )
        self.FP_modules = nn.ModuleList(FeaturePropagation(mlp) for mlp in FP_MLPS)
        self.fc_layer = nn.Sequential(
            nn.Conv1d(128, FEATURE_DIM, kernel_size=1, bias=False),
            nn.BatchNorm1d(FEATURE_DIM),
            nn.ReLU(inplace=True),
        )

    @torch.no_grad()
    def geometry(self, xyz: torch.Tensor) -> list[LevelGeometry]:
        """Sampling and grouping of every SA level for centred clouds xyz (B, N, 3).

        Pure geometry, independent of the learned weights and not differentiated (like the
        reference's index ops), so it can be computed separately, e.g. in data-loading workers.
        It runs on the CPU (NumPy inside); the results are moved to xyz's device.
        """
        sa_modules = list(self.SA_modules)
        levels = ops.level_geometries(
            xyz,
            [sa.npoint for sa in sa_modules],
            [sa.radius for sa in sa_modules],
            [sa.nsample for sa in sa_modules],
        )
        levels = [
            LevelGeometry(points, centres, neighbour_idx, nn_idx, ops.inverse_distance_weights(nn_dist))
            for points, centres, neighbour_idx, nn_dist, nn_idx in levels
        ]
        if xyz.device.type != "cpu":
            levels = [LevelGeometry(*(tensor.to(xyz.device) for tensor in level)) for level in levels]
        return levels

    def features_from_geometry(self, xyz: torch.Tensor, levels: Sequence[LevelGeometry]) -> torch.Tensor:
        """The learned part: xyz (B, N, 3) centred and its `geometry` -> features (B, N, FEATURE_DIM).

        The input features are a copy of xyz, as in the reference (which feeds xyz twice).
        """
        level_features = [xyz]
        for sa, level in zip(self.SA_modules, levels):
            level_features.append(sa(level.points, level_features[-1], level.centres, level.neighbour_idx))
        features = level_features[-1]
        for i in reversed(range(len(self.FP_modules))):
            features = self.FP_modules[i](level_features[i], features, levels[i].nn_idx, levels[i].nn_weight)
        return _PointwiseStack(self.fc_layer)(features)

    def forward(self, xyz: torch.Tensor) -> torch.Tensor:
        """xyz (B, N, 3) centred -> per-point features (B, N, FEATURE_DIM)."""
        return self.features_from_geometry(xyz, self.geometry(xyz))


class PointScoreHead(nn.Module):
    """Linear → leaky ReLU → Dropout → Linear → sigmoid, per point."""

    def __init__(self, feature_dim: int = FEATURE_DIM, dropout_p: float = DEFAULT_DROPOUT):
        super().__init__()
        self.mlp1 = nn.Linear(feature_dim, feature_dim)
        self.mlp2 = nn.Linear(feature_dim, 1)
        self.dropout = nn.Dropout(dropout_p)

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """features (B, N, F) -> scores (B, N) in (0, 1)."""
        hidden = self.dropout(F.leaky_relu(self.mlp1(features), negative_slope=0.01))
        return torch.sigmoid(self.mlp2(hidden)).squeeze(-1)


class PointScoreNet(nn.Module):
    """Per-point grasp-likelihood scores for a mean-centred cloud (the AO-Grasp network).

    radii / nsamples are the ball-query hyperparameters per SA level (`pn_radius`,
    `pn_nsample` in the authors' conf.pth); they change no parameter shape.
    """

    def __init__(
        self,
        radii: Sequence[float] = DEFAULT_RADII,
        nsamples: Sequence[int] = DEFAULT_NSAMPLES,
        dropout_p: float = DEFAULT_DROPOUT,
    ):
        super().__init__()
        self.pointnet2 = PointNet2Backbone(radii, nsamples)
        self.point_score = PointScoreHead(FEATURE_DIM, dropout_p)

    @property
    def hyperparameters(self) -> dict:
        """The architecture settings that are not visible in the state dict (JSON-friendly)."""
        return {
            "pn_radius": [sa.radius for sa in self.pointnet2.SA_modules],
            "pn_nsample": [sa.nsample for sa in self.pointnet2.SA_modules],
            "feat_dim": FEATURE_DIM,
            "dropout_p": self.point_score.dropout.p,
        }

    def point_features(self, xyz: torch.Tensor) -> torch.Tensor:
        """xyz (B, N, 3) float32, mean-centred -> per-point features (B, N, 128).

        These are the backbone features the contrastive pre-training acts on.
        """
        if xyz.ndim != 3 or xyz.shape[-1] != 3:
            raise ValueError(f"xyz must be (B, N, 3), got {tuple(xyz.shape)}")
        return _in_cloud_groups(self.pointnet2, xyz, self.training)

    def scores_from_features(self, features: torch.Tensor) -> torch.Tensor:
        """Per-point features (B, N, 128) -> scores (B, N) in (0, 1)."""
        return self.point_score(features)

    def _scores(self, xyz: torch.Tensor) -> torch.Tensor:
        return self.scores_from_features(self.pointnet2(xyz))

    def forward(self, xyz: torch.Tensor) -> torch.Tensor:
        """xyz (B, N, 3) float32, mean-centred -> scores (B, N) in (0, 1)."""
        if xyz.ndim != 3 or xyz.shape[-1] != 3:
            raise ValueError(f"xyz must be (B, N, 3), got {tuple(xyz.shape)}")
        return _in_cloud_groups(self._scores, xyz, self.training)


def _in_cloud_groups(function, xyz: torch.Tensor, training: bool) -> torch.Tensor:
    """function(xyz) for a batch of clouds; without gradients, in eval mode, with T > 1 torch
    threads and more than one cloud on the CPU: as T batched calls on groups of clouds at once,
    each on one thread (every output row depends on its own cloud alone, so the result is the
    same up to float rounding).

    torch's own intra-op threads meet at a barrier after every operator; on a shared machine a
    descheduled thread stalls the other at each of the forward's hundreds of operators (batch 16
    at 2 threads on the loaded 2-core development machine: 220-840 ms per cloud that way, 39-79
    ms as groups, benchmarks/predict_speed.py).
    Independent groups never wait for each other. Batch statistics (training) and gradients
    need the whole batch in one graph, so they take the plain call.
    """
    threads = torch.get_num_threads()
    if training or torch.is_grad_enabled() or threads < 2 or len(xyz) < 2 or xyz.device.type != "cpu":
        return function(xyz)
    inference = torch.is_inference_mode_enabled()

    def run(group: torch.Tensor) -> torch.Tensor:
        # Grad mode and torch's thread count are per thread: the pool threads take the caller's.
        torch.set_num_threads(1)
        with torch.inference_mode() if inference else torch.no_grad():
            return function(group)

    groups = torch.tensor_split(xyz, min(threads, len(xyz)))
    torch.set_num_threads(1)
    try:
        return torch.cat(list(ops.thread_pool(len(groups)).map(run, groups)))
    finally:
        torch.set_num_threads(threads)
