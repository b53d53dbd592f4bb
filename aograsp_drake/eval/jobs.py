"""The evaluation's job store: independent jobs, run on local processes or Ray, each job's
records saved atomically under OUT/episodes/<key>.json as soon as it finishes.

A job is a plain dict; its key hashes the job's inputs (protocol, scene or shard, policy specs
with checkpoint hashes, seed, sizes), so re-running the same command after a kill skips what is
finished and never mixes results of different settings. The code is not part of the key: after
changing what an episode does, delete OUT/episodes/. No pydrake.
"""

from __future__ import annotations

import collections
import hashlib
import json
import os
import time
from collections.abc import Callable
from pathlib import Path

from aograsp_drake.datagen.storage import write_json_atomic
from aograsp_drake.parallel import map_unordered, single_threaded_numerics

EPISODE_DIR = "episodes"


class JobSetupError(Exception):
    """Raised by a job function when the job's inputs cannot be set up (a missing scene, a bad
    object, an invalid scenario): an error of the run, not a result. Such a job is not stored,
    so a rerun after the fix runs it."""


class JobsNotSetUp(Exception):
    """Some jobs could not be set up; `failures` are (job, message) pairs, in planned order.
    The other jobs ran and are stored."""

    def __init__(self, failures: list[tuple[dict, str]]):
        super().__init__(f"{len(failures)} jobs could not be set up")
        self.failures = failures


def job_key(job: dict) -> str:
    """The hash of the job's inputs. A policy's checkpoint enters by its content hash and label,
    not by where the file lies, so the same weights resume in another clone or directory."""
    keyed = dict(job)
    if isinstance(job.get("policy"), dict):
        keyed["policy"] = {k: v for k, v in job["policy"].items() if k != "checkpoint"}
    return hashlib.sha256(json.dumps(keyed, sort_keys=True).encode()).hexdigest()[:16]


class ResultStore:
    def __init__(self, out_dir: Path):
        self.dir = Path(out_dir) / EPISODE_DIR
        self.dir.mkdir(parents=True, exist_ok=True)

    def path(self, key: str) -> Path:
        return self.dir / f"{key}.json"

    def done(self, key: str) -> bool:
        return self.path(key).is_file()

    def save(self, key: str, job: dict, records: list[dict]) -> None:
        write_json_atomic(self.path(key), {"key": key, "job": job, "records": records})

    def records(self, keys: list[str]) -> list[dict]:
        """The records of `keys`, in that order (the jobs' planned order: deterministic)."""
        out = []
        for key in keys:
            with open(self.path(key)) as f:
                out += json.load(f)["records"]
        return out


def run_jobs(
    function: Callable[[dict], list[dict]],
    jobs: list[dict],
    out_dir: Path,
    workers: int = 2,
    backend: str = "local",
    ray_address: str | None = None,
    show_progress: bool = True,
    console=None,
    description: str = "episodes",
) -> list[dict]:
    """Runs the jobs not yet in the store; returns every job's records in planned order.

    `function(job) -> list of record dicts`, each with at least "policy" and "success"; it
    raises JobSetupError for a job that cannot be set up. Those jobs are neither stored nor
    counted, and after every other job has run, run_jobs raises JobsNotSetUp naming them.
    """
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    console = console or Console(width=None if os.isatty(1) else 120)
    store = ResultStore(out_dir)
    keys = [job_key(job) for job in jobs]
    todo = [dict(job, key=key) for job, key in zip(jobs, keys) if not store.done(key)]
    console.print(
        f"{len(jobs)} {description} jobs, {len(jobs) - len(todo)} already done, {len(todo)} to run "
        f"({backend}, {workers} workers) -> {out_dir}"
    )
    single_threaded_numerics()
    successes, counts = collections.Counter(), collections.Counter()
    start = time.perf_counter()
    columns = (
        TextColumn(f"[bold]{description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[rates]}"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    failures = {}
    iterate = map_unordered(_run_keyed, [(function, job) for job in todo], workers, backend, ray_address)
    try:
        with Progress(*columns, console=console, disable=not show_progress) as progress:
            task = progress.add_task(description, total=len(todo), rates="")
            for result in iterate:
                key, job, records = result
                if isinstance(records, str):  # the job's JobSetupError message
                    failures[key] = (job, records)
                    progress.update(task, advance=1)
                    continue
                store.save(key, job, records)
                for record in records:
                    counts[record["policy"]] += 1
                    successes[record["policy"]] += bool(record["success"])
                rates = ", ".join(f"{p} {successes[p]}/{counts[p]}" for p in counts)
                progress.update(task, advance=1, rates=rates)
                if show_progress and not console.is_terminal:
                    console.print(
                        f"[{progress.tasks[0].completed}/{len(todo)}] {rates} | "
                        f"{(time.perf_counter() - start) / 60:.1f} min"
                    )
    except BaseException:
        iterate.close()  # Ctrl-C: stop the workers now; every finished job is already stored
        raise
    if failures:
        raise JobsNotSetUp([failures[key] for key in keys if key in failures])
    return store.records(keys)


def _run_keyed(function_and_job) -> tuple[str, dict, list[dict] | str]:
    function, job = function_and_job
    job = dict(job)
    key = job.pop("key")
    try:
        return key, job, function(job)
    except JobSetupError as e:  # returned, not raised: one bad job must not end the others
        return key, job, str(e)
