"""The project's names, spelled once: episode and trial outcomes, and policy names.

String enums, so a record's `outcome` compares equal to (and serialises as) its plain name.
No pydrake here.
"""

import enum


class Outcome(enum.StrEnum):
    """How an arm episode or a floating-gripper trial ended."""

    SUCCESS = "success"
    # The arm episode's reasons (scoring.py).
    NO_POINTS = "no_points"  # the segmentation gave no cloud
    NO_FEASIBLE_GRASP = "no_feasible_grasp"  # no proposal has a collision-free IK solution
    MISSED = "missed"  # the gripper closed on nothing
    SLIPPED = "slipped"  # contact with the part was lost during the actuation
    NOT_ACTUATED = "not_actuated"  # held, but the joint did not move enough
    CLOSED_INSTEAD = "closed_instead"  # held, and the part moved toward closed, not open
    INCOMPLETE = "incomplete"  # the episode ended before the actuation started
    HOLD_ONLY = "hold_only"  # an episode without a planner: the arm only held its posture
    # The floating-gripper protocol's own (floating_gripper.py).
    COLLISION = "collision"  # the open gripper penetrates the object at spawn
    ERROR = "error"  # the trial raised; its message says what
    # The sim protocol's own (eval/sim.py).
    NO_PROPOSAL = "no_proposal"  # the policy proposed no grasp on the cloud


# The outcomes each protocol can give, in report order.
EPISODE_OUTCOMES = (
    Outcome.SUCCESS,
    Outcome.NO_POINTS,
    Outcome.NO_FEASIBLE_GRASP,
    Outcome.MISSED,
    Outcome.SLIPPED,
    Outcome.NOT_ACTUATED,
    Outcome.CLOSED_INSTEAD,
    Outcome.INCOMPLETE,
)
TRIAL_OUTCOMES = (
    Outcome.SUCCESS,
    Outcome.COLLISION,
    Outcome.MISSED,
    Outcome.SLIPPED,
    Outcome.NOT_ACTUATED,
    Outcome.CLOSED_INSTEAD,
    Outcome.ERROR,
)


class PathFailure(enum.StrEnum):
    """Why `motion_planning.plan_joint_path` found no path."""

    START_IN_COLLISION = "start_in_collision"
    GOAL_IN_COLLISION = "goal_in_collision"
    PLANNING_TIMEOUT = "planning_timeout"


class SkipReason(enum.StrEnum):
    """Why the planner passed over a grasp proposal (`PlanState.skipped`)."""

    UNREACHABLE = "unreachable"  # no IK solution for the pre-grasp or the grasp pose
    COLLISION = "collision"  # the arm or the open gripper meets the known scene
    # With the perceived scene as obstacles (planner.cloud_obstacles):
    GRASP_COLLISION = "grasp_collision"  # the pre-grasp or grasp posture meets the seen scene
    APPROACH_COLLISION = "approach_collision"  # the straight approach does
    NO_PATH = "no_path"  # no collision-free path to the pre-grasp (start or goal blocked)
    PLANNING_TIMEOUT = PathFailure.PLANNING_TIMEOUT.value  # the path search spent its budget or time


class Policy(enum.StrEnum):
    """The grasp-point scorers an episode can run (`policy.name` of a scenario)."""

    AOGRASP = "aograsp"  # the PointNet++ point predictor
    RIGID = "rigid"  # geometric grasp quality only
    RANDOM = "random"


POLICIES = tuple(Policy)
# The sim protocol only: the dataset's own pseudo-ground-truth heatmap as the point scores, i.e.
# a perfect point predictor with our orientations -- the ceiling of the pipeline.
ORACLE = "oracle"
