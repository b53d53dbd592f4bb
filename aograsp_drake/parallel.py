"""Independent jobs on local worker processes (default) or on Ray: one code path for data
generation and evaluation.

    for result in map_unordered(run_one, jobs, workers=2, backend="local"):
        ...

`function` must be importable (a module-level function) and each job picklable (plain dicts
travel best). Results come back in completion order. `workers=0` runs in this process, which
is what tests and debuggers want. The Ray backend (`pip install -e ".[ray]"`) starts a local
Ray with `workers` CPUs, or joins the cluster at `ray_address`.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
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
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        futures = [pool.submit(function, job) for job in jobs]
        try:
            for future in concurrent.futures.as_completed(futures):
                yield future.result()
        except BaseException:
            for future in futures:
                future.cancel()
            raise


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
