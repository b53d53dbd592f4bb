"""The authors' inference preprocessing, and scoring a cloud with results in input order.

Reference procedure (see ../shared/aograsp_checkpoint_format.md): subtract the cloud's mean
(computed in float64: the authors' Open3D points are float64), optionally shuffle the points
with `np.random.seed(0); np.random.shuffle(points)`, cast to float32, run in eval mode.

The shuffle matters because sampling and grouping depend on point order (FPS starts at index 0,
ball query keeps the first hits in index order), so reproducing the authors' numbers on their
clouds needs their order. We express it as a permutation from a private RandomState with the
same seed (the same Mersenne-Twister stream the global np.random.seed sets, without touching
global state) and map the scores back through it.
"""

from dataclasses import dataclass

import numpy as np
import torch

from aograsp_drake.learning.pointscore_net import PointScoreNet


@dataclass(frozen=True)
class PreparedCloud:
    """A cloud ready for the network.

    points: (N, 3) float32, centred, in network order: points[i] = centred input[order[i]].
    order: (N,) int64 permutation applied to the input (identity when not shuffled).
    mean_C: (3,) float64 mean that was subtracted, in the input's frame (camera frame C).
    """

    points: np.ndarray
    order: np.ndarray
    mean_C: np.ndarray

    def to_input_order(self, values: np.ndarray) -> np.ndarray:
        """Per-point values (N, ...) in network order -> the same values in input order."""
        restored = np.empty_like(values)
        restored[self.order] = values
        return restored


def reference_permutation(num_points: int, seed: int = 0) -> np.ndarray:
    """The order `np.random.seed(seed); np.random.shuffle(points)` puts N points in:
    shuffled = points[reference_permutation(N, seed)]."""
    return np.random.RandomState(seed).permutation(num_points)


def prepare_cloud(points_C: np.ndarray, shuffle_like_reference: bool = False, seed: int = 0) -> PreparedCloud:
    """Centre a (N, 3) cloud (metres, camera frame) and optionally shuffle it like the authors."""
    points = np.asarray(points_C, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) == 0:
        raise ValueError(f"points_C must be a non-empty (N, 3) array, got shape {points.shape}")
    if not np.isfinite(points).all():
        raise ValueError("points_C contains non-finite values (invalid depth pixels must be removed first)")
    mean_C = points.mean(axis=0)
    centred = points - mean_C
    order = reference_permutation(len(points), seed) if shuffle_like_reference else np.arange(len(points))
    return PreparedCloud(points=centred[order].astype(np.float32), order=order, mean_C=mean_C)


def score_cloud(
    model: PointScoreNet, points_C: np.ndarray, shuffle_like_reference: bool = False, seed: int = 0
) -> np.ndarray:
    """Grasp-likelihood score of every point of a (N, 3) camera-frame cloud: (N,) float32 in
    the input's order, whatever order the network saw.

    Runs in eval mode under torch.inference_mode (the model's previous mode is restored), so the
    same input gives bitwise the same scores.
    """
    prepared = prepare_cloud(points_C, shuffle_like_reference, seed)
    device = next(model.parameters()).device
    was_training = model.training
    model.eval()
    try:
        with torch.inference_mode():
            scores = model(torch.from_numpy(prepared.points).to(device).unsqueeze(0))[0]
    finally:
        model.train(was_training)
    return prepared.to_input_order(scores.cpu().numpy())
