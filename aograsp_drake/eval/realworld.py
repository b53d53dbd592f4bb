"""The real-world-style suite with the full arm: each scene of `scenarios/realworld/suite.csv`
run as `python -m aograsp_drake.run` would (perceive, plan, grasp, 3 s compliant actuation,
scored as in the paper), once per policy. One job per (scene, policy)."""

from __future__ import annotations

import csv
import hashlib
from pathlib import Path

from aograsp_drake.eval.policies import PolicySpec
from aograsp_drake.grasping.proposals import RANKING
from aograsp_drake.paths import REPO_ROOT
from aograsp_drake.vocabulary import Outcome

SUITE_DIR = REPO_ROOT / "scenarios" / "realworld"
SUITE_CSV = "suite.csv"
SUITE_COLUMNS = ("name", "state", "cell", "object")


class RealWorldEvalError(ValueError):
    pass


def load_suite(suite_dir: Path = SUITE_DIR) -> list[dict]:
    """The suite's rows: name, state (closed/open), cell (e.g. handle=cylindrical), object."""
    if Path(suite_dir).is_file():
        raise RealWorldEvalError(
            f"{suite_dir}: a file; a suite is a folder holding {SUITE_CSV} and its scenes' YAML files"
        )
    path = Path(suite_dir) / SUITE_CSV
    if not path.is_file():
        raise RealWorldEvalError(
            f"{path} not found; write the suite with `python -m aograsp_drake.scenes make-suite realworld`"
        )
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        columns = reader.fieldnames or []
    missing = [c for c in SUITE_COLUMNS if c not in columns]
    if missing:
        raise RealWorldEvalError(
            f"{path}: no {', '.join(missing)} column (a suite.csv has the header {','.join(SUITE_COLUMNS)})"
        )
    if not rows:
        raise RealWorldEvalError(f"{path}: no scenes (only a header, or empty)")
    blank = [i + 2 for i, row in enumerate(rows) if not all((row[c] or "").strip() for c in SUITE_COLUMNS)]
    if blank:
        raise RealWorldEvalError(f"{path}: line {blank[0]}: every row needs {', '.join(SUITE_COLUMNS)}")
    return rows


def scene_key_fields(scene_path: Path) -> dict:
    """The scene as a job names it: its resolved path (relative to the repository when inside
    it, so that keys do not depend on the clone's location) and its content's hash, so that a
    suite given as a relative or absolute --suite is the same job, and an edited scene is not."""
    resolved = Path(scene_path).resolve()
    try:
        name = str(resolved.relative_to(REPO_ROOT.resolve()))
    except ValueError:
        name = str(resolved)
    digest = hashlib.sha256(resolved.read_bytes()).hexdigest()[:16] if resolved.is_file() else "missing"
    return dict(scene=name, scene_sha256=digest)


def _scene_path(job: dict) -> Path:
    path = Path(job["scene"])
    return path if path.is_absolute() else REPO_ROOT / path


def plan_realworld_jobs(
    specs: list[PolicySpec],
    suite_dir: Path = SUITE_DIR,
    scenes_per_cell: int | None = None,
    seed: int = 0,
    overrides: list[str] | None = None,
) -> list[dict]:
    """One job per scene and policy; `scenes_per_cell` keeps the first scenes of each cell
    (`--quick`); `overrides` (`--set KEY=VALUE` of every scene, e.g. planner.max_attempts=3)
    are part of each job, so results under other settings are never reused."""
    if overrides:
        _check_overrides(suite_dir, overrides)
    rows, taken = [], {}
    for row in load_suite(suite_dir):
        cell = (row["state"], row["cell"])
        taken[cell] = taken.get(cell, 0) + 1
        if scenes_per_cell is None or taken[cell] <= scenes_per_cell:
            rows.append(row)
    return [
        dict(
            protocol="realworld",
            **scene_key_fields(Path(suite_dir) / f"{row['name']}.yaml"),
            name=row["name"],
            state=row["state"],
            cell=row["cell"],
            object=row["object"],
            policy=spec.to_dict(),
            seed=seed,
            proposal_ranking=RANKING,  # the runner's ranking: a change re-runs the episodes
            **({"overrides": list(overrides)} if overrides else {}),
        )
        for row in rows
        for spec in specs
    ]


def _check_overrides(suite_dir: Path, overrides: list[str]) -> None:
    """A bad --set is one error before any episode (checked on the suite's first scene)."""
    from aograsp_drake.scenario import ScenarioError, load_scenario

    first = load_suite(suite_dir)[0]["name"]
    try:
        load_scenario(Path(suite_dir) / f"{first}.yaml", overrides)
    except ScenarioError as e:
        raise RealWorldEvalError(str(e)) from None


def episode_scenario(job: dict):
    from aograsp_drake.scenario import load_scenario

    spec = job["policy"]
    overrides = [*job.get("overrides", []), f"policy.name={spec['name']}"]
    if spec["checkpoint"]:
        overrides.append(f"policy.checkpoint={spec['checkpoint']}")
    scenario = load_scenario(_scene_path(job), overrides)
    scenario.random_seed += job["seed"]
    return scenario


def run_realworld_job(job: dict, meshcat=None) -> list[dict]:
    """The one record of a (scene, policy) episode; JobSetupError when it cannot be set up."""
    from aograsp_drake.episode import run_episode
    from aograsp_drake.eval.jobs import JobSetupError
    from aograsp_drake.scenario import ScenarioError

    record = dict(
        protocol="realworld",
        scene=job["name"],
        state=job["state"],
        cell=job["cell"],
        object=job["object"],
        policy=job["policy"]["label"],
    )
    try:
        summary = run_episode(episode_scenario(job), meshcat=meshcat, record=meshcat is not None)
    except ScenarioError as e:  # the scene, not the policy: no record, so never counted or cached
        raise JobSetupError(str(e)) from None
    except (RuntimeError, ValueError) as e:  # a failure inside one episode is that episode's outcome
        return [
            dict(
                record,
                success=False,
                outcome=Outcome.ERROR.value,
                message=f"{type(e).__name__}: {' '.join(str(e).split())[:300]}",
            )
        ]
    keep = (
        "outcome",
        "success",
        "target_part",
        "joint_displacement",
        "contact_kept",
        "sim_time",
        "wall_time",
        "realtime_factor",
        "proposals_skipped",
        "skip_reasons",
        "joint_closing",
        "attempt",
        "attempts",
        "guarded_stops",
        "recentres",
        "planning_time_s",
    )
    return [dict(record, **{k: summary[k] for k in keep if k in summary})]


def write_replay(job: dict, path: Path) -> dict:
    """Re-runs one episode with Meshcat recording and writes its self-contained HTML replay."""
    from pydrake.geometry import Meshcat

    from aograsp_drake.atomic_io import atomic_write_bytes

    meshcat = Meshcat()
    record = run_realworld_job(job, meshcat=meshcat)[0]
    atomic_write_bytes(Path(path), meshcat.StaticHtml().encode())
    return record
