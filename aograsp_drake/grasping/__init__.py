"""Grasp orientations, proposals and per-point baseline scorers (pure numpy/scipy, no pydrake).

- `orientations`: geometric 6-DoF parallel-jaw orientation at candidate cloud points
  (our replacement for Contact-GraspNet's orientations).
- `proposals`: per-point scores -> ranked, spatially spread SE(3) grasp proposals.
- `baselines`: the `rigid` and `random` per-point scorers and the scorer registry.
"""

from aograsp_drake.grasping.baselines import (
    PointScorer,
    RandomPointScorer,
    RigidGraspScorer,
    available_point_scorers,
    make_point_scorer,
    make_policy_scorer,
    register_point_scorer,
)
from aograsp_drake.grasping.orientations import (
    GraspOrientations,
    OrientationParams,
    compute_grasp_orientations,
)
from aograsp_drake.grasping.proposals import (
    RANKING,
    GraspProposal,
    ProposalParams,
    grasp_poses_in_world,
    propose_grasps,
)

__all__ = [
    "GraspOrientations",
    "GraspProposal",
    "OrientationParams",
    "PointScorer",
    "ProposalParams",
    "RandomPointScorer",
    "RigidGraspScorer",
    "available_point_scorers",
    "compute_grasp_orientations",
    "grasp_poses_in_world",
    "RANKING",
    "make_point_scorer",
    "make_policy_scorer",
    "propose_grasps",
    "register_point_scorer",
]
