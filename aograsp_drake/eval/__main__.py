"""python -m aograsp_drake.eval sim|realworld: evaluate policies, write the report.

    python -m aograsp_drake.eval sim --data DATA_DIR --policies aograsp,rigid,random --out reports/sim
    python -m aograsp_drake.eval realworld --policies aograsp,rigid --out reports/realworld
    python -m aograsp_drake.eval points --data DATA_DIR --checkpoint A.pt --checkpoint B.pt --out reports/points
Add `--checkpoint PATH` (repeatable) to compare weights, `--quick` for a few-minute run,
`--backend ray` to spread the episodes over Ray. Re-running resumes: finished jobs are kept.
Writes OUT/report.md, OUT/tables.csv, OUT/success.png, OUT/episodes.jsonl (one record per
episode) and OUT/episodes/ (the resumable per-job results).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path

from aograsp_drake.atomic_io import atomic_write_bytes
from aograsp_drake.eval.realworld import SUITE_DIR
from aograsp_drake.parallel import BACKENDS
from aograsp_drake.vocabulary import Policy

QUICK_SIM = dict(states_per_category=1, clouds_per_state=2)
QUICK_REALWORLD_SCENES_PER_CELL = 1


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m aograsp_drake.eval", description=__doc__.splitlines()[0])
    parser.add_argument(
        "protocol",
        choices=["sim", "realworld", "points", "heatmaps"],
        help="sim: floating-gripper top-1 trials on held-out clouds; realworld: the 120-scene suite "
        "with the arm; points: point-score F-score/accuracy of checkpoints (Table V); heatmaps: a "
        "PNG of a checkpoint's scores on suite scenes and held-out clouds (--out is the PNG)",
    )
    parser.add_argument(
        "--policies",
        default=None,
        help="comma-separated from aograsp, rigid, random, and for sim oracle (the dataset's "
        "pseudo-ground-truth heatmap as scores: the pipeline's ceiling); default: sim "
        "aograsp,rigid,random, realworld aograsp,rigid",
    )
    parser.add_argument(
        "--checkpoint",
        action="append",
        default=[],
        help="an AO-Grasp checkpoint or training run directory (repeatable; default: the shipped weights)",
    )
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--data", type=Path, help="sim, points: a generated dataset with val/test splits")
    parser.add_argument("--max-clouds", type=int, default=256, help="points: clouds per split")
    parser.add_argument(
        "--quick",
        action="store_true",
        help="a few minutes: 1 state per category and state kind, "
        "2 clouds each (sim); 1 scene per cell (realworld)",
    )
    parser.add_argument(
        "--clouds-per-state", type=int, help="sim: evenly spaced clouds per object state (default: all)"
    )
    parser.add_argument(
        "--states-per-category", type=int, help="sim: states per split, category and closed/open"
    )
    parser.add_argument(
        "--scenes-per-cell", type=int, help="realworld: first scenes of each cell (default: all)"
    )
    parser.add_argument(
        "--suite",
        type=Path,
        default=SUITE_DIR,
        help="realworld: a directory of scene YAMLs with its suite.csv (default: the real-world-style "
        "suite; scenarios/procedural_val is the development suite)",
    )
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="realworld: override a field of every scene, e.g. --set planner.max_attempts=3 (repeatable)",
    )
    parser.add_argument("--max-jobs", type=int, help="run only the first N planned jobs (smoke tests)")
    parser.add_argument(
        "--replays",
        type=int,
        default=2,
        help="realworld: HTML replays of this many successes and failures per policy",
    )
    parser.add_argument("--workers", type=int, default=2, help="worker processes (0: in this process)")
    parser.add_argument("--backend", choices=BACKENDS, default="local")
    parser.add_argument("--ray-address", help="a Ray cluster's address (default: a local Ray)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-progress", action="store_true")
    return parser


def _command_line(argv) -> str:
    return "python -m aograsp_drake.eval " + " ".join(shlex.quote(a) for a in argv)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = _parser().parse_args(argv)
    from aograsp_drake.eval.jobs import JobsNotSetUp, run_jobs
    from aograsp_drake.eval.policies import PolicyError, check_checkpoints_load, parse_policies
    from aograsp_drake.eval.realworld import (
        RealWorldEvalError,
        plan_realworld_jobs,
        run_realworld_job,
        write_replay,
    )
    from aograsp_drake.eval.report import build_report, plot_success
    from aograsp_drake.eval.sim import SimEvalError, plan_sim_jobs, run_sim_job

    if args.protocol == "heatmaps":
        from aograsp_drake.eval.heatmaps import write_heatmap_figure

        try:
            path = write_heatmap_figure(args.checkpoint[0] if args.checkpoint else None, args.out, args.data)
        except ValueError as e:  # CheckpointError
            print(f"error: {' '.join(str(e).split())}", file=sys.stderr)
            return 2
        print(f"wrote {path}")
        return 0
    default_policies = {
        "sim": (Policy.AOGRASP, Policy.RIGID, Policy.RANDOM),
        "realworld": (Policy.AOGRASP, Policy.RIGID),
        "points": (Policy.AOGRASP,),
    }[args.protocol]
    from aograsp_drake.atomic_io import OutputPathError, check_writable_dir

    try:
        check_writable_dir(args.out, "--out")  # before the episodes, whose report it would lose
        specs = parse_policies(
            args.policies or default_policies, args.checkpoint, allow_oracle=args.protocol == "sim"
        )
        check_checkpoints_load(specs)
        if args.protocol == "points":
            return _points(args, specs, argv)
        if args.protocol == "sim":
            if args.data is None:
                raise SimEvalError("sim needs --data: a generated dataset with val/test splits")
            sizes = dict(QUICK_SIM) if args.quick else {}
            sizes.update(
                {
                    k: v
                    for k, v in (
                        ("clouds_per_state", args.clouds_per_state),
                        ("states_per_category", args.states_per_category),
                    )
                    if v is not None
                }
            )
            jobs = plan_sim_jobs(args.data, specs, seed=args.seed, **sizes)
            function = run_sim_job
        else:
            per_cell = args.scenes_per_cell or (QUICK_REALWORLD_SCENES_PER_CELL if args.quick else None)
            jobs = plan_realworld_jobs(
                specs,
                suite_dir=args.suite,
                scenes_per_cell=per_cell,
                seed=args.seed,
                overrides=args.overrides,
            )
            function = run_realworld_job
    except (PolicyError, SimEvalError, RealWorldEvalError, OutputPathError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.max_jobs is not None:
        if args.max_jobs < 0:
            print(f"error: --max-jobs: must be >= 0, got {args.max_jobs}", file=sys.stderr)
            return 2
        jobs = jobs[: args.max_jobs]
    if not jobs:  # else an empty report, as if zero episodes were a result
        print("error: no jobs to run (an empty suite or data set, or --max-jobs 0)", file=sys.stderr)
        return 2
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    try:
        records = run_jobs(
            function,
            jobs,
            out,
            args.workers,
            args.backend,
            args.ray_address,
            show_progress=not args.no_progress,
            description=args.protocol,
        )
    except KeyboardInterrupt:
        print(f"interrupted: finished jobs are kept in {out}/episodes; rerun to resume", file=sys.stderr)
        return 130
    except JobsNotSetUp as e:
        # No report: one left out would be silently short. The jobs that ran are stored.
        for job, message in e.failures:
            label = f"{job.get('name', job.get('shard', '?'))} ({job['policy']['label']})"
            print(f"error: {label}: {' '.join(message.split())}", file=sys.stderr)
        names = sorted({job.get("name", job.get("shard", "?")) for job, _ in e.failures})
        print(
            f"error: {len(e.failures)} of {len(jobs)} jobs could not be set up (not run, not counted, "
            f"no report): {', '.join(names)}; fix them and rerun to resume",
            file=sys.stderr,
        )
        return 2

    replays = {}
    if args.protocol == "realworld" and args.replays > 0:
        replays = _write_replays(jobs, records, out, args.replays, write_replay)
    paper_suite = args.suite.resolve() == SUITE_DIR.resolve()
    if args.protocol == "sim":
        title = "Simulation protocol"
    else:
        title = "Real-world-style suite" if paper_suite else f"Arm suite {args.suite.name}"
        if args.overrides:
            title += f" ({', '.join(args.overrides)})"
    markdown, table_csv = build_report(
        args.protocol,
        records,
        f"{title}: {', '.join(s.label for s in specs)}",
        _command_line(argv),
        replays,
        paper_suite=paper_suite,
    )
    atomic_write_bytes(out / "report.md", markdown.encode())
    atomic_write_bytes(out / "tables.csv", table_csv.encode())
    atomic_write_bytes(
        out / "episodes.jsonl", "".join(json.dumps(r, sort_keys=True) + "\n" for r in records).encode()
    )
    plot_success(args.protocol, records, out / "success.png")
    print(markdown.split("## Per")[0])
    print(f"report: {out / 'report.md'}")
    return 0


def _points(args, specs, argv) -> int:
    from aograsp_drake.eval.points import build_points_report, point_metrics
    from aograsp_drake.eval.sim import SimEvalError

    if args.data is None:
        raise SimEvalError("points needs --data: a generated dataset with val/test splits")
    records = point_metrics(specs, args.data, args.max_clouds)
    markdown, table_csv = build_points_report(
        records, "Point-score quality: " + ", ".join(s.label for s in specs), _command_line(argv)
    )
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(args.out / "report.md", markdown.encode())
    atomic_write_bytes(args.out / "tables.csv", table_csv.encode())
    print(markdown)
    return 0


def _write_replays(jobs, records, out: Path, per_kind: int, write_replay) -> dict[str, str]:
    """Replays of the first `per_kind` successes and failures of each policy (kept if present)."""
    chosen, taken = {}, {}
    for job, record in zip(jobs, records):  # one record per realworld job, in planned order
        kind = "success" if record["success"] else "failure"
        slot = (record["policy"], kind)
        if taken.get(slot, 0) >= per_kind:
            continue
        taken[slot] = taken.get(slot, 0) + 1
        name = f"{record['policy'].replace(':', '_')}_{kind}_{record['scene']}"
        path = out / "replays" / f"{name}.html"
        if not path.is_file():
            path.parent.mkdir(parents=True, exist_ok=True)
            write_replay(job, path)
        chosen[f"{record['policy']} {kind}: {record['scene']} ({record['outcome']})"] = f"replays/{path.name}"
    return chosen


if __name__ == "__main__":
    sys.exit(main())
