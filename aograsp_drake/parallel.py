"""Independent jobs on local worker processes (default) or on Ray: one code path for data
generation and evaluation.

    for result in map_unordered(run_one, jobs, workers=2, backend="local"):
        ...

`function` must be importable (a module-level function) and each job picklable (plain dicts
travel best). Results come back in completion order. `workers=0` runs in this process, which
is what tests and debuggers want. The Ray backend (`pip install -e ".[ray]"`) starts a local
Ray with `workers` CPUs, or joins the cluster at `ray_address`.

Local workers die with their parent (Linux: PR_SET_PDEATHSIG, and a parent check before each
job), so a kill -9 of the parent leaves no orphan working on. They ignore SIGINT: on Ctrl-C
(or any exception, or the caller dropping the iterator) the parent cancels the queued jobs and
terminates the running ones, so it returns within a second or two and no job starts after.
"""

from __future__ import annotations

import concurrent.futures
import ctypes
import functools
import multiprocessing
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterable, Iterator

BACKENDS = ("local", "ray")


def single_threaded_numerics() -> None:
    """One BLAS/OpenMP thread per worker process: the work is many small numpy / Drake calls,
    and on a small machine oversubscribed thread pools only wait on each other. Set before the
    workers start, so that they inherit it."""
    for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")


def map_unordered(
    function: Callable,
    jobs: Iterable,
    workers: int = 2,
    backend: str = "local",
    ray_address: str | None = None,
) -> Iterator:
    """Yields function(job) for every job, as each finishes."""
    jobs = list(jobs)
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if backend == "ray":
        yield from _map_ray(function, jobs, workers, ray_address)
        return
    if workers <= 0:
        for job in jobs:
            yield function(job)
        return
    context = multiprocessing.get_context("spawn")  # no forked Drake/torch state
    parent = os.getpid()
    pool = concurrent.futures.ProcessPoolExecutor(
        max_workers=workers, mp_context=context, initializer=_init_worker, initargs=(parent,)
    )
    guarded = functools.partial(_guarded_call, function, parent)
    futures = []
    try:
        # The pool starts its workers while jobs are submitted; a child inherits an ignored
        # SIGINT, so that a Ctrl-C during its start-up prints no traceback from it.
        with _sigint_ignored():
            futures = [pool.submit(guarded, job) for job in jobs]
        for future in concurrent.futures.as_completed(futures):
            yield future.result()
    except BaseException:
        _stop(pool)
        raise
    pool.shutdown(wait=True)


PR_SET_PDEATHSIG = 1  # from <linux/prctl.h>


def _init_worker(parent: int) -> None:
    if sys.platform.startswith("linux"):
        # SIGKILL when the thread that started this process dies: map_unordered's caller.
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    _exit_if_orphaned(parent)  # the parent may have died before prctl took effect


def _exit_if_orphaned(parent: int) -> None:
    if os.getppid() != parent:
        os._exit(1)


def _guarded_call(function: Callable, parent: int, job):
    _exit_if_orphaned(parent)  # where PR_SET_PDEATHSIG is missing (not Linux)
    return function(job)


class _sigint_ignored:
    def __enter__(self):
        self.previous = None
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGINT, signal.SIG_IGN)

    def __exit__(self, *exc):
        if self.previous is not None:
            signal.signal(signal.SIGINT, self.previous)


def _stop(pool: concurrent.futures.ProcessPoolExecutor) -> None:
    """Cancels what has not started and kills what has: a running job's partial work is
    discarded (results are written atomically, so nothing half-written remains)."""
    # The pool's own manager thread cancels the queued futures; cancelling them here as well
    # races with it marking them broken once the workers are gone (InvalidStateError, 3.11).
    processes = list((getattr(pool, "_processes", None) or {}).values())  # shutdown forgets them
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=2.0)
        if process.is_alive():
            process.kill()
            process.join(timeout=1.0)


def _map_ray(function: Callable, jobs: list, workers: int, address: str | None) -> Iterator:
    try:
        import ray
    except ImportError:
        raise RuntimeError('the ray backend needs Ray: pip install -e ".[ray]"') from None
    if not ray.is_initialized():
        ray.init(
            address=address,
            num_cpus=None if address else max(workers, 1),
            include_dashboard=False,
            log_to_driver=False,
        )
    remote = ray.remote(num_cpus=1)(function)
    pending = [remote.remote(job) for job in jobs]
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        yield ray.get(ready[0])
