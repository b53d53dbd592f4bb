"""Collision-free joint paths for the Panda in a `PlanningWorld`, and their timing.

`plan_joint_path` takes the straight joint-space segment when Drake's dense edge check passes,
else runs OMPL's RRT-Connect in the 7-D joint box (states checked by `world.config_free`,
motions by `world.edge_free`: Drake's own dense check in C++, every `edge_step_size`), then
shortens the path by random shortcuts that are themselves edge-checked. A query that cannot be
solved returns a reason string, never raises: `start_in_collision`, `goal_in_collision`,
`planning_timeout` (the search's work budget or its wall-clock cap ran out). The searches
stop on work done, not on time (a budget of checked postures, an edge counting as the postures
it samples), so a rerun plans the same path however loaded the machine is; the wall clock only
caps a query as a safety net. A start that the perceived scene occupies (the arm stands where
the camera's voxels and the occupied depth behind them say the object is, as an open door's
underside does next to the hand at home) can be left along an unchecked first edge to the
nearest free posture within `start_escape_radius`, as MoveIt's start-state fixing does: the arm
is there, so the scene is wrong there, not the arm.

`time_parameterize` times the waypoints with a synchronised trapezoidal velocity profile per
segment (rest at each waypoint), within per-joint velocity and acceleration limits. Not Toppra:
Toppra needs a smooth path, and a spline through the waypoints leaves the straight segments
that were collision-checked; resting at the few waypoints that survive shortcutting keeps the
executed path exactly the checked one.
"""

from __future__ import annotations

import dataclasses as dc
import time

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from aograsp_drake.planning_world import NUM_ARM_JOINTS, PlanningWorld
from aograsp_drake.robot_models import PANDA_ACCELERATION_LIMITS, PANDA_VELOCITY_LIMITS
from aograsp_drake.vocabulary import PathFailure

START_IN_COLLISION = PathFailure.START_IN_COLLISION
GOAL_IN_COLLISION = PathFailure.GOAL_IN_COLLISION
PLANNING_TIMEOUT = PathFailure.PLANNING_TIMEOUT

# OMPL's process-wide seed (any positive value; see `_reset_ompl_random`).
_OMPL_SEED = 1
# Postures the searches of one query may check in all: the largest single search of a run of
# the wide validation suite checked 1333 (2026-12-25), so three such searches fit.
DEFAULT_SEARCH_BUDGET = 6000


@dc.dataclass
class JointPath:
    """A collision-free joint path: consecutive waypoints are joined by checked straight edges."""

    waypoints: np.ndarray  # (K, 7), waypoints[0] = q_start, waypoints[-1] = q_goal exactly
    method: str  # "straight" or "rrt_connect"
    planning_time_s: float
    raw_waypoints: int  # waypoints of the planner's path before shortcutting
    search_checks: int = 0  # postures the RRT-Connect searches checked (edges by their samples)

    def length(self) -> float:
        return float(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1).sum())


def _checked_q(world: PlanningWorld, q: np.ndarray, name: str) -> np.ndarray:
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (NUM_ARM_JOINTS,):
        raise ValueError(f"{name} must have {NUM_ARM_JOINTS} joint angles, got shape {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError(f"{name} must be finite, got {q}")
    outside = np.flatnonzero((q < world.q_lower) | (q > world.q_upper))
    if outside.size:
        i = outside[0]
        raise ValueError(
            f"{name}[{i}] = {q[i]:.4f} is outside the joint limits [{world.q_lower[i]:.4f}, {world.q_upper[i]:.4f}]"
        )
    return q


def plan_joint_path(
    world: PlanningWorld,
    q_start: np.ndarray,
    q_goal: np.ndarray,
    timeout_s: float = 5.0,
    seed: int = 0,
    shortcut_iterations: int = 100,
    num_searches: int = 3,
    start_escape_radius: float = 0.0,
    search_budget: int = DEFAULT_SEARCH_BUDGET,
) -> JointPath | str:
    """A collision-free path from `q_start` to `q_goal`, or the reason there is none.

    Up to `num_searches` RRT-Connect searches run one after the other until they have checked
    `search_budget` postures in all (an edge counts the postures its dense check samples), and
    the shortest shortcut path is kept: one search's path can wander far in the joint box
    (measured on the test query: 2 to 7 rad after shortcutting, against 1 rad straight). Each
    found path gets `shortcut_iterations` random shortcuts. `seed` drives the shortcuts and
    OMPL's sampler: the same query with the same seed gives the same path, whatever the process
    planned before and however busy the machine is, unless `timeout_s` (wall clock, the whole
    query) cuts the searches first.
    With `start_escape_radius` > 0 (rad per joint), a start in collision is left along an
    unchecked edge to the nearest free posture sampled within that box, and the path is planned
    from there (`escape_start`); waypoints[0] is still `q_start`.
    Non-finite or out-of-limit ends are a ValueError: the caller's bug, not a planning outcome.
    """
    if not (timeout_s > 0 and np.isfinite(timeout_s)):
        raise ValueError(f"timeout_s must be positive, got {timeout_s}")
    if not int(search_budget) > 0:
        raise ValueError(f"search_budget must be positive, got {search_budget}")
    t0 = time.perf_counter()
    q_start = _checked_q(world, q_start, "q_start")
    q_goal = _checked_q(world, q_goal, "q_goal")
    rng = np.random.default_rng(seed)
    escaped_from = None
    if not world.config_free(q_start):
        q_free = escape_start(world, q_start, start_escape_radius, rng) if start_escape_radius > 0 else None
        if q_free is None:
            return START_IN_COLLISION
        escaped_from, q_start = q_start, q_free
    if not world.config_free(q_goal):
        return GOAL_IN_COLLISION
    budget = _SearchBudget(int(search_budget), t0 + timeout_s, world.edge_step_size)
    path = _plan_from_free_start(
        world, q_start, q_goal, budget, t0, rng, seed, shortcut_iterations, num_searches
    )
    if isinstance(path, JointPath) and escaped_from is not None:
        path.waypoints = np.vstack([escaped_from, path.waypoints])
    return path


def escape_start(
    world: PlanningWorld, q_start: np.ndarray, radius: float, rng: np.random.Generator, samples: int = 32
) -> np.ndarray | None:
    """The free posture nearest to `q_start` among `samples` random ones in each of four boxes
    growing to ±`radius` per joint (within the joint limits), or None if none is free."""
    for half_width in radius * np.arange(1, 5) / 4:
        qs = q_start + rng.uniform(-half_width, half_width, (samples, NUM_ARM_JOINTS))
        qs = np.clip(qs, world.q_lower, world.q_upper)
        free = np.flatnonzero(world.configs_free(qs))
        if free.size:
            nearest = free[np.argmin(np.linalg.norm(qs[free] - q_start, axis=1))]
            return qs[nearest]
    return None


class _SearchBudget:
    """The work the searches of one query may do: `checks` postures in all, before `deadline`
    (time.perf_counter) as a safety net. An edge counts the postures its dense check samples,
    so the count follows the work done, whatever the machine's load."""

    def __init__(self, checks: int, deadline: float, edge_step_size: float):
        self.checks = checks
        self.deadline = deadline
        self.edge_step_size = edge_step_size
        self.used = 0

    def count_config(self) -> None:
        self.used += 1

    def count_edge(self, q_a: np.ndarray, q_b: np.ndarray) -> None:
        self.used += 1 + int(np.ceil(np.linalg.norm(q_b - q_a) / self.edge_step_size))

    def spent(self) -> bool:
        return self.used >= self.checks or time.perf_counter() >= self.deadline


def _plan_from_free_start(world, q_start, q_goal, budget, t0, rng, seed, shortcut_iterations, num_searches):
    """`plan_joint_path` once both ends are free: the straight segment, else the searches."""
    if world.edge_free(q_start, q_goal):
        return JointPath(np.stack([q_start, q_goal]), "straight", time.perf_counter() - t0, 2)
    best = None
    for search in range(max(int(num_searches), 1)):
        if budget.spent():
            break
        raw = _rrt_connect(world, q_start, q_goal, budget, seed * num_searches + search)
        if raw is None:
            continue
        waypoints = shortcut(world, raw, rng, shortcut_iterations)
        candidate = JointPath(waypoints, "rrt_connect", 0.0, len(raw))
        if best is None or candidate.length() < best.length():
            best = candidate
    if best is None:
        return PLANNING_TIMEOUT
    best.planning_time_s = time.perf_counter() - t0
    best.search_checks = budget.used
    return best


def _reset_ompl_random(stream: int) -> None:
    """Puts OMPL's random generators at the start of `stream` (>= 0), whatever ran before.

    OMPL seeds each new generator (a planner's sampler) from one process-wide seed sequence.
    `RNG.setSeed` after the first generator logs an error and restarts that sequence from the
    process's first seed rather than the given one; so a restart (quietly) before every search
    makes the search repeatable, and drawing `stream` generators after it gives each seed and
    search of a query its own sampler."""
    from ompl import util as ou

    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(_OMPL_SEED)
    finally:
        ou.setLogLevel(level)
    for _ in range(stream):
        ou.RNG()


def _rrt_connect(
    world: PlanningWorld, q_start: np.ndarray, q_goal: np.ndarray, budget: _SearchBudget, stream: int
) -> np.ndarray | None:
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_WARN)
    _reset_ompl_random(stream)
    space = ob.RealVectorStateSpace(NUM_ARM_JOINTS)
    bounds = ob.RealVectorBounds(NUM_ARM_JOINTS)
    for i, (lower, upper) in enumerate(zip(world.q_lower, world.q_upper)):
        bounds.setLow(i, float(lower))
        bounds.setHigh(i, float(upper))
    space.setBounds(bounds)
    setup = og.SimpleSetup(space)
    info = setup.getSpaceInformation()

    def to_q(state) -> np.ndarray:
        return np.array([state[i] for i in range(NUM_ARM_JOINTS)])

    def config_free(state) -> bool:
        budget.count_config()
        return world.config_free(to_q(state))

    setup.setStateValidityChecker(config_free)

    class _DrakeEdgeValidator(ob.MotionValidator):
        """Motions checked by Drake's dense edge check instead of OMPL's per-state callbacks."""

        def checkMotion(self, state_a, state_b, *_):
            q_a, q_b = to_q(state_a), to_q(state_b)
            budget.count_edge(q_a, q_b)
            return world.edge_free(q_a, q_b)

    validator = _DrakeEdgeValidator(info)
    info.setMotionValidator(validator)
    start, goal = space.allocState(), space.allocState()
    for i in range(NUM_ARM_JOINTS):
        start[i], goal[i] = float(q_start[i]), float(q_goal[i])
    setup.setStartAndGoalStates(start, goal)
    setup.setPlanner(og.RRTConnect(info))
    # Evaluated by OMPL at every iteration, in this thread: the search stops on the budget.
    setup.solve(ob.PlannerTerminationCondition(budget.spent))
    if not setup.haveExactSolutionPath():
        return None
    path = setup.getSolutionPath()
    waypoints = np.array([to_q(path.getState(i)) for i in range(path.getStateCount())])
    # OMPL's copies of the ends are exact already; pin them so callers can rely on it.
    waypoints[0], waypoints[-1] = q_start, q_goal
    return waypoints


def shortcut(
    world: PlanningWorld, waypoints: np.ndarray, rng: np.random.Generator, iterations: int
) -> np.ndarray:
    """Random shortcuts between two points anywhere on the path (not only waypoints), kept
    when their straight edge is free. Ends stay exactly where they are."""
    # Greedy vertex skipping first: the random cuts then work on the few corners that matter.
    path = _drop_collinear(world, np.array(waypoints, dtype=float))
    for _ in range(iterations):
        if len(path) < 3:
            break
        lengths = np.linalg.norm(np.diff(path, axis=0), axis=1)
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        if cumulative[-1] <= 0:
            break
        s_a, s_b = np.sort(rng.uniform(0.0, cumulative[-1], size=2))
        i_a = min(int(np.searchsorted(cumulative, s_a, side="right")) - 1, len(path) - 2)
        i_b = min(int(np.searchsorted(cumulative, s_b, side="right")) - 1, len(path) - 2)
        if i_a == i_b:
            continue  # on one segment already: nothing to cut
        q_a = _point_on_segment(path, cumulative, lengths, i_a, s_a)
        q_b = _point_on_segment(path, cumulative, lengths, i_b, s_b)
        # The pieces left of the two cut segments are checked too: a dense check samples a
        # sub-segment at other points than the whole, so "part of a free edge" is not proof.
        if (
            world.edge_free(q_a, q_b)
            and world.edge_free(path[i_a], q_a)
            and world.edge_free(q_b, path[i_b + 1])
        ):
            path = np.concatenate([path[: i_a + 1], [q_a, q_b], path[i_b + 1 :]])
            path = _drop_repeats(path)
    return _drop_collinear(world, path)


def _point_on_segment(path, cumulative, lengths, i, s):
    fraction = 0.0 if lengths[i] <= 0 else (s - cumulative[i]) / lengths[i]
    return path[i] + fraction * (path[i + 1] - path[i])


def _drop_repeats(path: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    keep = np.ones(len(path), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(path, axis=0), axis=1) > tol
    keep[-1] = True
    return path[keep]


def _drop_collinear(world: PlanningWorld, path: np.ndarray) -> np.ndarray:
    """Removes waypoints whose neighbours see each other (fewer rests when executed)."""
    kept = [path[0]]
    i = 0
    while i < len(path) - 1:
        j = len(path) - 1
        while j > i + 1 and not world.edge_free(path[i], path[j]):
            j -= 1
        kept.append(path[j])
        i = j
    return np.array(kept)


def time_parameterize(
    waypoints: np.ndarray,
    v_max: np.ndarray | float = PANDA_VELOCITY_LIMITS,
    a_max: np.ndarray | float = PANDA_ACCELERATION_LIMITS,
) -> PiecewisePolynomial:
    """q(t) through `waypoints` (K, n), at rest at each, each segment a straight line timed by
    the fastest synchronised trapezoidal profile within |q̇_i| <= v_max_i, |q̈_i| <= a_max_i.

    Returned as a cubic-Hermite PiecewisePolynomial with knots at the profile's phase changes:
    each phase is quadratic in t, which a cubic Hermite through its end values and slopes
    reproduces exactly.
    """
    waypoints = np.asarray(waypoints, dtype=float)
    if waypoints.ndim != 2 or len(waypoints) < 1:
        raise ValueError(f"waypoints must be K x n, got shape {waypoints.shape}")
    if not np.all(np.isfinite(waypoints)):
        raise ValueError("waypoints must be finite")
    n = waypoints.shape[1]
    v_max = np.broadcast_to(np.asarray(v_max, dtype=float), (n,))
    a_max = np.broadcast_to(np.asarray(a_max, dtype=float), (n,))
    if not (np.all(v_max > 0) and np.all(a_max > 0)):
        raise ValueError("v_max and a_max must be positive")
    waypoints = _drop_repeats(waypoints) if len(waypoints) > 1 else waypoints
    if len(waypoints) == 1:
        return PiecewisePolynomial(waypoints[0])
    breaks, samples, slopes = [0.0], [waypoints[0]], [np.zeros(n)]
    for q0, q1 in zip(waypoints[:-1], waypoints[1:]):
        delta = q1 - q0
        moving = np.abs(delta) > 0
        # Limits on the segment's scalar s in [0, 1], q = q0 + s delta.
        sd_max = np.min(v_max[moving] / np.abs(delta[moving]))
        sdd_max = np.min(a_max[moving] / np.abs(delta[moving]))
        t_ramp = sd_max / sdd_max
        if sdd_max * t_ramp**2 >= 1.0:  # triangle: never reaches the cruise speed
            t_ramp = np.sqrt(1.0 / sdd_max)
            sd_peak, t_cruise = sdd_max * t_ramp, 0.0
        else:
            sd_peak = sd_max
            t_cruise = (1.0 - sdd_max * t_ramp**2) / sd_max
        s_ramp = 0.5 * sdd_max * t_ramp**2
        t = breaks[-1]
        phases = [(t + t_ramp, s_ramp, sd_peak)]
        if t_cruise > 1e-12:
            phases.append((t + t_ramp + t_cruise, 1.0 - s_ramp, sd_peak))
        phases.append((t + 2 * t_ramp + t_cruise, 1.0, 0.0))
        for t_knot, s, sd in phases:
            breaks.append(t_knot)
            samples.append(q1 if s == 1.0 else q0 + s * delta)
            slopes.append(sd * delta)
    return PiecewisePolynomial.CubicHermite(breaks, np.array(samples).T, np.array(slopes).T)
