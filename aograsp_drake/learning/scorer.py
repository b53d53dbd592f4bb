"""The `aograsp` point scorer: the PointNet++ point predictor behind the scorer interface of
`aograsp_drake.grasping` (score_points(points_C, normals_C, rng) -> (N,) scores).
No pydrake here.
"""

from pathlib import Path

import numpy as np
import torch

from aograsp_drake.learning.checkpoint import CheckpointError, load_pointscore_checkpoint
from aograsp_drake.learning.preprocess import score_cloud
from aograsp_drake.paths import MODELS_DIR
from aograsp_drake.vocabulary import Policy

SHIPPED_CHECKPOINT = MODELS_DIR / "aograsp" / "pointscore.pt"


def resolve_checkpoint(path: str | Path | None) -> Path:
    """`path`, or the shipped weights when None/empty; a clear error when there is neither."""
    if path:
        return Path(path)
    if not SHIPPED_CHECKPOINT.is_file():
        raise CheckpointError(
            f"no shipped AO-Grasp weights at {SHIPPED_CHECKPOINT} yet: pass a checkpoint "
            "(--checkpoint PATH, or policy.checkpoint in the scenario), e.g. a run of "
            "`python -m aograsp_drake.train` or the authors' 770-network.pth"
        )
    return SHIPPED_CHECKPOINT


class AOGraspNetworkScorer:
    """Scores with the network; the cloud is used in its own order (no shuffle), so the same
    cloud gives the same scores."""

    name = Policy.AOGRASP.value

    def __init__(self, model, metadata: dict | None = None, shuffle_like_reference: bool = False):
        self.model = model.eval()
        self.metadata = metadata or {}
        self.shuffle_like_reference = shuffle_like_reference

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None, **kwargs) -> "AOGraspNetworkScorer":
        model, metadata = load_pointscore_checkpoint(resolve_checkpoint(path), map_location="cpu")
        return cls(model, metadata, **kwargs)

    def score_points(
        self, points_C: np.ndarray, normals_C: np.ndarray, rng: np.random.Generator | None = None
    ) -> np.ndarray:
        points_C = np.asarray(points_C, dtype=np.float64).reshape(-1, 3)
        if len(points_C) == 0:
            return np.zeros(0)
        # One thread: on a shared 2-core machine torch's second thread stalls more than it helps.
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            return score_cloud(
                self.model, points_C, shuffle_like_reference=self.shuffle_like_reference
            ).astype(np.float64)
        finally:
            torch.set_num_threads(threads)
