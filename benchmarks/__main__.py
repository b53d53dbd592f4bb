"""The project's performance figures in one table, each against a baseline from the same run.

    .venv/bin/python -m benchmarks [--quick] [--only predict,cloud,...] [--json out.json]

Runs each benchmark script of this folder as a subprocess (a fresh interpreter, one at a time,
so that imports, threads and caches do not leak between them), with `--json` to a temporary
file, and prints one row per figure: value, unit, baseline, baseline value and ratio. The ratio
is baseline / value for times and value / baseline for rates, so > 1 always means better than
the baseline. A benchmark that fails is a "failed: ..." row. See benchmarks/README.md.
"""

import argparse
import dataclasses
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TIMEOUT_S = 1800  # Per benchmark: generous, the numbers are meant for loaded machines too.
PREDICT_TARGET_MS = 60.0  # Issue: batch 1, 4096 points.
PREDICT_BATCH16_TARGET_MS = 40.0  # Issue 20: per cloud at batch 16, 2 threads.
REPLAY_TARGET_MB = 4.0  # Issue 20: the default scenario's HTML replay.
TRIALS_TARGET = 25.0  # Issue 6: floating-gripper trials/s/worker, counting rejects.


@dataclasses.dataclass
class Row:
    figure: str
    value: float
    unit: str
    baseline: str
    baseline_value: float
    lower_is_better: bool

    @property
    def ratio(self) -> float:
        if self.lower_is_better:
            return self.baseline_value / self.value
        return self.value / self.baseline_value


@dataclasses.dataclass
class Benchmark:
    title: str  # Names the failed row.
    command: Callable[[bool, str], list[str]]  # (quick, json path) -> argv
    rows: Callable[[dict], list[Row]]  # Of the results, with the subprocess's "process_wall_time".
    env: dict = dataclasses.field(default_factory=dict)
    note: Callable[[dict], str] | None = None
    stdout_json: bool = False  # The results are the last line of stdout, not a --json file.


def script(name: str, full: list[str], quick: list[str]) -> Callable[[bool, str], list[str]]:
    return lambda is_quick, out: [
        sys.executable,
        f"benchmarks/{name}",
        *(quick if is_quick else full),
        "--json",
        out,
    ]


def predict_rows(r):
    return (
        [
            Row(
                f"prediction latency, batch 1, 4096 points, {r['threads']}-thread",
                r["forward_batch1_wall_ms"],
                "ms",
                "target (issue)",
                PREDICT_TARGET_MS,
                True,
            ),
            Row(
                "prediction per cloud at batch 16",
                r["per_cloud_batch16_wall_ms"],
                "ms",
                "batch 1",
                r["forward_batch1_wall_ms"],
                True,
            ),
            Row(
                "ball query, 4 levels, batch 1",
                r["ball_query_wall_ms"],
                "ms",
                "naive per-centre loop",
                r["naive_ball_query_wall_ms"],
                True,
            ),
        ]
        + (
            [
                Row(
                    f"prediction, batch 1, {r['threads']}-thread, alternating with the old predictor",
                    r["vs_baseline_batch1_wall_ms"],
                    "ms",
                    f"predictor of {r['baseline_commit']} (same run)",
                    r["baseline_batch1_wall_ms"],
                    True,
                ),
                Row(
                    f"prediction per cloud at batch 16, {r['batch16_threads']} threads",
                    r["vs_baseline_per_cloud_batch16_wall_ms"],
                    "ms",
                    f"predictor of {r['baseline_commit']} (same run)",
                    r["baseline_per_cloud_batch16_wall_ms"],
                    True,
                ),
                Row(
                    f"prediction per cloud at batch 16, {r['batch16_threads']} threads",
                    r["vs_baseline_per_cloud_batch16_wall_ms"],
                    "ms",
                    "target (issue 20)",
                    PREDICT_BATCH16_TARGET_MS,
                    True,
                ),
            ]
            if "baseline_batch1_wall_ms" in r
            else []
        )
        + (
            [
                Row(
                    "geometry (FPS, ball query, three-NN), 4 levels, compiled",
                    r["geometry_compiled_wall_ms"],
                    "ms",
                    "NumPy implementation",
                    r["geometry_numpy_wall_ms"],
                    True,
                ),
            ]
            if "geometry_compiled_wall_ms" in r
            else []
        )
    )


def replay_rows(r):
    size_mb, undecimated_mb = r["replay_bytes"] / 1e6, r["undecimated_replay_bytes"] / 1e6
    return [
        Row("HTML replay, default scenario", size_mb, "MB", "target (issue 20)", REPLAY_TARGET_MB, True),
        Row(
            "HTML replay, default scenario",
            size_mb,
            "MB",
            "Panda meshes not decimated (same run)",
            undecimated_mb,
            True,
        ),
    ]


def cloud_rows(r):
    # The naive normals put in place of the vectorised ones, as extraction would see them.
    with_naive = r["extract_clean_ms"] - r["stage_normals_ms"] + r["naive_normals_4096_extrapolated_ms"]
    return [
        Row(
            "cloud extraction, 640x480 -> 4096 points",
            r["extract_clean_ms"],
            "ms",
            "same, naive normals (est.)",
            with_naive,
            True,
        ),
        Row(
            "normal estimation, 4096 points",
            r["stage_normals_ms"],
            "ms",
            "naive per-point loop (scaled)",
            r["naive_normals_4096_extrapolated_ms"],
            True,
        ),
    ]


def datagen_rows(r):
    rows = [
        Row(
            "floating-gripper trials/s/worker, 1 worker",
            r["trials_per_s"],
            "trials/s",
            "target (issue 6)",
            TRIALS_TARGET,
            False,
        )
    ]
    if "parallel_trials_per_s" in r:
        rows.append(
            Row(
                f"floating-gripper trials/s, {r['workers']} workers",
                r["parallel_trials_per_s"],
                "trials/s",
                "1 worker",
                r["loop_trials_per_s"],
                False,
            )
        )
    return rows


def episode_rows(r):
    return [
        Row(
            "full-episode real-time factor",
            r["realtime_factor"],
            "x real time",
            "bare station, same sim time",
            r["bare_station_realtime_factor"],
            False,
        )
    ]


def planning_rows(r):
    plain, cloud = r["medians"]["floor_and_support"], r["medians"]["cloud_obstacles"]
    return [
        Row(
            "planning per attempt, perceived scene as obstacles",
            cloud["planning_time_per_attempt_s"],
            "s",
            "floor and support only",
            plain["planning_time_per_attempt_s"],
            True,
        ),
        Row(
            "episode real-time factor, perceived scene as obstacles",
            cloud["realtime_factor"],
            "x real time",
            "floor and support only",
            plain["realtime_factor"],
            False,
        ),
    ]


def episode_note(r):
    return f"{r['outcome']}, {r['sim_time']:.2f} s simulated, build {r['build_time']:.2f} s"


def e2e_rows(r):
    return [
        Row(
            "end-to-end wall time, default scenario",
            r["process_wall_time"],
            "s",
            "simulated time (real time)",
            r["sim_time"],
            True,
        )
    ]


def e2e_note(r):
    start_up = r["process_wall_time"] - r["build_time"] - r["wall_time"]
    return (
        f"{r['outcome']}; {start_up:.1f} s start-up (interpreter, imports, scoring) + "
        f"{r['build_time']:.1f} s build + {r['wall_time']:.1f} s simulation"
    )


def sim_rows(r):
    return [
        Row(
            f"hold-still real-time factor, full diagram, {r['duration']:g} s",
            r["realtime_factor"],
            "x real time",
            "bare plant",
            r["bare_realtime_factor"],
            False,
        )
    ]


def orientation_rows(r):
    return [
        Row(
            f"grasp orientations, {r['candidates']} candidates",
            r["pool_ms"],
            "ms",
            "per-candidate loop",
            r["naive_pool_ms"],
            True,
        ),
        Row(
            f"rigid scoring, {r['points']} points",
            r["rigid_ms"],
            "ms",
            "per-candidate loop (scaled)",
            r["naive_rigid_ms"],
            True,
        ),
    ]


BENCHMARKS = {
    # One torch thread, as AOGraspNetworkScorer uses in an episode (a second thread stalls on a
    # shared 2-core machine, ~10x at batch 1).
    "predict": Benchmark(
        "prediction (predict_speed.py)",
        script(
            "predict_speed.py", ["--threads", "1"], ["--threads", "1", "--runs", "3", "--batch16-runs", "1"]
        ),
        predict_rows,
    ),
    "replay": Benchmark("HTML replay size (replay_size.py)", script("replay_size.py", [], []), replay_rows),
    "cloud": Benchmark(
        "cloud extraction (cloud_extraction_speed.py)",
        script("cloud_extraction_speed.py", [], ["--repeats", "3", "--naive-subsample", "128"]),
        cloud_rows,
    ),
    # DATAGEN_SPEED_UNITS=0: the script's whole-shard part renders 20 views per state, minutes.
    "datagen": Benchmark(
        "floating-gripper trials (datagen_speed.py)",
        script("datagen_speed.py", ["--trials", "200"], ["--trials", "40"]),
        datagen_rows,
        env={"DATAGEN_SPEED_UNITS": "0"},
    ),
    "planning": Benchmark(
        "collision-aware planning (planning_speed.py)",
        script("planning_speed.py", [], ["--repeats", "1"]),
        planning_rows,
    ),
    "episode": Benchmark(
        "full episode (episode_speed.py)", script("episode_speed.py", [], []), episode_rows, note=episode_note
    ),
    "e2e": Benchmark(
        "python -m aograsp_drake.run scenarios/default.yaml",
        lambda is_quick, out: [sys.executable, "-m", "aograsp_drake.run", "scenarios/default.yaml"],
        e2e_rows,
        note=e2e_note,
        stdout_json=True,
    ),
    "sim": Benchmark("station (sim_speed.py)", script("sim_speed.py", [], ["--duration", "1"]), sim_rows),
    "orientation": Benchmark(
        "orientation search (orientation_speed.py)",
        script("orientation_speed.py", [], ["--repeats", "1", "--naive-rigid-points", "64"]),
        orientation_rows,
    ),
}


def run_benchmark(name: str, benchmark: Benchmark, quick: bool) -> dict:
    """{"command", "wall_s"} and either "results" (the script's JSON) or "error" (one line)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.json")
        command = benchmark.command(quick, out)
        print(f"[{name}] {' '.join(command)}", file=sys.stderr, flush=True)
        record = {"command": command}
        start = time.perf_counter()
        try:
            done = subprocess.run(
                command,
                cwd=ROOT,
                env={**os.environ, **benchmark.env},
                capture_output=True,
                text=True,
                timeout=TIMEOUT_S,
            )
        except subprocess.TimeoutExpired:
            done = None
        record["wall_s"] = time.perf_counter() - start
        print(f"[{name}] {record['wall_s']:.0f} s", file=sys.stderr, flush=True)
        if done is None:
            record["error"] = f"timed out after {TIMEOUT_S} s"
        elif done.returncode != 0:
            lines = [line for line in (done.stderr + done.stdout).splitlines() if line.strip()]
            record["error"] = f"exit {done.returncode}: " + (lines[-1].strip() if lines else "no output")
        else:
            try:
                if benchmark.stdout_json:
                    record["results"] = json.loads(done.stdout.splitlines()[-1])
                else:
                    with open(out) as f:
                        record["results"] = json.load(f)
                record["results"]["process_wall_time"] = record["wall_s"]
            except OSError:
                record["error"] = "exit 0 but wrote no JSON"
            except (ValueError, IndexError) as e:
                record["error"] = f"unreadable JSON: {type(e).__name__}: {e}"
    return record


def machine() -> dict:
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return {
        "cpu": model,
        "nproc": len(os.sched_getaffinity(0)),
        "cpu_count": os.cpu_count(),
        "load_average": os.getloadavg(),
        "python": platform.python_version(),
    }


def number(x: float) -> str:
    """Two or three significant digits, without exponents."""
    for limit, digits in ((100, 0), (10, 1), (0.1, 2)):
        if abs(x) >= limit:
            return f"{x:.{digits}f}"
    return f"{x:.3f}"


def print_table(rows: list[list[str]]) -> None:
    """A Markdown table, numbers right-aligned; a failure's long message does not widen its column."""
    header = ["figure", "value", "unit", "baseline (what)", "baseline value", "ratio"]
    widths = [
        max(len(r[i]) for r in [header, *rows] if i != 1 or not r[1].startswith("failed"))
        for i in range(len(header))
    ]
    numeric = (False, True, False, False, True, True)

    def line(cells):
        padded = (
            c.rjust(w) if right and not c.startswith("failed") else c.ljust(w)
            for c, w, right in zip(cells, widths, numeric)
        )
        return "| " + " | ".join(padded) + " |"

    print(line(header))
    print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    for cells in rows:
        print(line(cells))


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m benchmarks", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewest repeats and trials (noisier)")
    parser.add_argument("--only", help=f"comma-separated subset of: {','.join(BENCHMARKS)}")
    parser.add_argument("--json", help="also write every number (and each script's own JSON) here")
    args = parser.parse_args()
    names = list(BENCHMARKS) if not args.only else [n.strip() for n in args.only.split(",") if n.strip()]
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        parser.error(f"unknown benchmark(s) {', '.join(unknown)}; choose from {', '.join(BENCHMARKS)}")

    before = machine()
    records = {name: run_benchmark(name, BENCHMARKS[name], args.quick) for name in names}
    after = os.getloadavg()

    table, rows_json, notes = [], [], []
    for name in names:
        benchmark, record = BENCHMARKS[name], records[name]
        if "results" in record:
            try:
                rows = benchmark.rows(record["results"])
                cells = [
                    [
                        row.figure,
                        number(row.value),
                        row.unit,
                        row.baseline,
                        number(row.baseline_value),
                        number(row.ratio),
                    ]
                    for row in rows
                ]
                note = benchmark.note(record["results"]) if benchmark.note else None
            except (KeyError, TypeError, ZeroDivisionError) as e:
                record["error"] = f"unexpected JSON: {type(e).__name__}: {e}"
        if "error" in record:
            table.append([benchmark.title, f"failed: {record['error'][:120]}", "", "", "", ""])
            continue
        table += cells
        rows_json += [{**dataclasses.asdict(row), "benchmark": name, "ratio": row.ratio} for row in rows]
        if note:
            notes.append(f"{name}: {note}")

    def load(values):
        return ", ".join(f"{x:.1f}" for x in values)

    print(
        f"machine: {before['cpu']}, nproc {before['nproc']} (of {before['cpu_count']} CPUs), "
        f"python {before['python']}"
    )
    print(
        f"load average (1, 5, 15 min): {load(before['load_average'])} before, {load(after)} after; "
        f"{'--quick' if args.quick else 'default'} settings, "
        f"{sum(r['wall_s'] for r in records.values()):.0f} s in all"
    )
    print("ratio: baseline / value for times, value / baseline for rates: > 1 is better than the baseline\n")
    print_table(table)
    if notes:
        print("\n" + "\n".join(notes))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    "machine": {**before, "load_average_after": after},
                    "quick": args.quick,
                    "rows": rows_json,
                    "benchmarks": records,
                },
                f,
                indent=2,
            )


if __name__ == "__main__":
    main()
