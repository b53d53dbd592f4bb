"""The driver: plan the work units of a split, run the missing ones (local processes or Ray),
keep manifest.json up to date, print the paper's Table I for what is on disk.

Resumable: a unit whose shard exists (and was made by the same unit, by its key) is skipped;
shards and the manifest are replaced atomically, so a kill at any moment leaves a valid
directory. The manifest is rebuilt from the shards themselves, so an interrupted-and-resumed
run writes the same manifest as an uninterrupted one.
"""

from __future__ import annotations

import collections
import dataclasses as dc
import os
import time
from pathlib import Path

import numpy as np

from aograsp_drake.datagen import DATAGEN_VERSION
from aograsp_drake.datagen.heatmap import heatmap_parameters
from aograsp_drake.datagen.sampling import SamplingConfig
from aograsp_drake.datagen.splits import check_categories, instance_seeds
from aograsp_drake.datagen.storage import (
    FORMAT_VERSION,
    MANIFEST_NAME,
    SHARD_DIR,
    clean_temporaries,
    load_manifest,
    shard_info,
    shard_path,
    write_json_atomic,
)
from aograsp_drake.datagen.work import ViewConfig, WorkUnit, run_work_unit
from aograsp_drake.parallel import map_unordered, single_threaded_numerics


def _state_units(out_dir, split, instances, num_states, num_views, num_trials, seed, views, sampling):
    """The units of every state of `instances`, (category, instance_seed, object_path) each."""
    views = dc.replace(views or ViewConfig(), num_views=num_views)
    sampling = sampling or SamplingConfig()
    return [
        WorkUnit(
            str(out_dir),
            split,
            category,
            instance_seed,
            state_index,
            seed,
            num_trials=num_trials,
            views=views,
            sampling=sampling,
            object_path=object_path,
        )
        for category, instance_seed, object_path in instances
        for state_index in range(num_states)
    ]


def plan_units(
    out_dir,
    split: str,
    categories,
    instances_per_category: int,
    num_states: int = 10,
    num_views: int = 20,
    num_trials: int = 300,
    seed: int = 0,
    first_instance: int = 0,
    views: ViewConfig | None = None,
    sampling: SamplingConfig | None = None,
) -> list[WorkUnit]:
    """Every (instance, state) of the split: `num_states` = 1 closed + (num_states - 1) open."""
    check_categories(split, categories)
    instances = [
        (category, instance_seed, None)
        for category in categories
        for instance_seed in instance_seeds(split, instances_per_category, first_instance)
    ]
    return _state_units(out_dir, split, instances, num_states, num_views, num_trials, seed, views, sampling)


def plan_object_units(
    out_dir,
    split: str,
    object_paths,
    num_states: int = 10,
    num_views: int = 20,
    num_trials: int = 300,
    seed: int = 0,
    views: ViewConfig | None = None,
    sampling: SamplingConfig | None = None,
) -> list[WorkUnit]:
    """Every state of each bring-your-own object (paths as `objects.resolve_object` takes them),
    in `split`: its category from the object's metadata, its seed the split's next free one."""
    from aograsp_drake.objects import resolve_object

    paths = [os.path.abspath(path) for path in object_paths]
    missing = [path for path in paths if not os.path.exists(path)]
    if missing:
        raise ValueError(f"--objects: no such file or folder: {', '.join(missing)}")
    instances = [
        (str(resolve_object(path).metadata.get("category") or "External"), instance_seed, path)
        for path, instance_seed in zip(paths, instance_seeds(split, len(paths)))
    ]
    return _state_units(out_dir, split, instances, num_states, num_views, num_trials, seed, views, sampling)


def _shard_done(unit: WorkUnit) -> bool:
    path = shard_path(Path(unit.out_dir), unit.shard_name)
    if not path.exists():
        return False
    with np.load(path, allow_pickle=False) as data:
        key = shard_info(data)["unit_key"]
    if key != unit.key():
        raise RuntimeError(
            f"{path} was made with other settings (unit key {key} != {unit.key()}); "
            "use another --out directory or delete it"
        )
    return True


def build_manifest(out_dir, units: list[WorkUnit], run_config: dict) -> dict:
    """The manifest for the shards of `units` that exist, merged with the existing manifest's
    other entries whose shards are still on disk (other splits, and other categories or
    instances of this split made by earlier runs: generating a split category by category
    must not forget the earlier ones). A pure function of the files on disk and the arguments."""
    out_dir = Path(out_dir)
    from aograsp_drake.objects import GENERATOR_VERSION

    split = units[0].split if units else run_config["split"]
    existing = load_manifest(out_dir) or {}
    names = {unit.shard_name for unit in units}
    shards = [
        s for s in existing.get("shards", []) if s["shard"] not in names and (out_dir / s["file"]).exists()
    ]
    done = 0
    for unit in units:
        path = shard_path(out_dir, unit.shard_name)
        if not path.exists():
            continue
        with np.load(path, allow_pickle=False) as data:
            info = shard_info(data)
        keys = (
            "shard",
            "split",
            "category",
            "instance",
            "instance_seed",
            "state",
            "state_index",
            "clouds",
            "skipped_views",
            "pairs",
            "trials",
            "positives",
            "visible_positives",
            "outcomes",
            "unit_key",
        )
        shards.append(dict({k: info[k] for k in keys}, file=f"{SHARD_DIR}/{unit.shard_name}.npz"))
        done += 1
    shards.sort(key=lambda s: (s["split"], s["shard"]))
    splits = dict(existing.get("splits", {}))
    earlier_instances = set(splits.get(split, {}).get("instances", []))
    splits[split] = dict(
        run_config,
        complete=done == len(units),
        planned_shards=len(units),
        instances=sorted(earlier_instances | {u.object_name for u in units}),
    )
    return dict(
        format_version=FORMAT_VERSION,
        datagen_version=DATAGEN_VERSION,
        object_generator_version=GENERATOR_VERSION,
        heatmap=heatmap_parameters(),
        splits=splits,
        shards=shards,
    )


def _table(manifest: dict, split: str):
    from rich.table import Table

    rows = collections.OrderedDict()
    for s in manifest["shards"]:
        if s["split"] != split:
            continue
        row = rows.setdefault(
            s["category"], dict(instances=set(), states=0, clouds=0, trials=0, closed=0, open=0)
        )
        row["instances"].add(s["instance"])
        row["states"] += 1
        row["clouds"] += s["clouds"]
        row["trials"] += s["trials"]
        row[s["state"]] += s["positives"]
    table = Table(title=f"split {split}: positive grasps per category (cf. the paper's Table I)")
    for column in (
        "category",
        "instances",
        "states",
        "clouds",
        "trials",
        "closed positives",
        "open positives",
        "positives",
    ):
        table.add_column(column, justify="left" if column == "category" else "right")
    total = collections.Counter()
    for category, row in rows.items():
        values = [
            len(row["instances"]),
            row["states"],
            row["clouds"],
            row["trials"],
            row["closed"],
            row["open"],
            row["closed"] + row["open"],
        ]
        total.update(dict(zip(range(7), values)))
        table.add_row(category, *map(str, values))
    table.add_row("total", *[str(total[i]) for i in range(7)])
    return table


def generate(
    units: list[WorkUnit],
    run_config: dict,
    workers: int = 2,
    backend: str = "local",
    ray_address: str | None = None,
    show_progress: bool = True,
    console=None,
) -> dict:
    """Runs the units whose shards are missing, then writes and returns the manifest."""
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
    out_dir = Path(units[0].out_dir)
    (out_dir / SHARD_DIR).mkdir(parents=True, exist_ok=True)
    clean_temporaries(out_dir)
    # Generate the objects once here, so that workers never race to write the same cache entry.
    from aograsp_drake.objects import resolve_object

    for name in sorted({u.object_name for u in units}):
        resolve_object(name)
    todo = [u for u in units if not _shard_done(u)]
    single_threaded_numerics()
    console.print(
        f"{len(units)} shards planned, {len(units) - len(todo)} already on disk, {len(todo)} to make "
        f"({backend}, {workers} workers) -> {out_dir}"
    )
    iterate = map_unordered(run_work_unit, [dc.asdict(u) for u in todo], workers, backend, ray_address)
    trials = positives = clouds = 0
    start = time.perf_counter()
    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn(
            "{task.fields[rate]:.1f} trials/s, {task.fields[cloud_rate]:.1f} clouds/min, "
            "{task.fields[positives]} positives"
        ),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    try:
        with Progress(*columns, console=console, disable=not show_progress) as progress:
            task = progress.add_task("shards", total=len(todo), rate=0.0, cloud_rate=0.0, positives=0)
            for summary in iterate:
                trials += summary["trials"]
                positives += summary["positives"]
                clouds += summary["clouds"]
                elapsed = time.perf_counter() - start
                progress.update(
                    task,
                    advance=1,
                    rate=trials / elapsed,
                    cloud_rate=60.0 * clouds / elapsed,
                    positives=positives,
                )
                if show_progress and not console.is_terminal:  # a log file: one line per shard
                    done = progress.tasks[0].completed
                    console.print(
                        f"[{done}/{len(todo)}] {summary['shard']}: {summary['positives']}/{summary['trials']} "
                        f"positives, {summary['clouds']} clouds, {summary['wall_time']:.1f} s | "
                        f"{trials / elapsed:.1f} trials/s, {60.0 * clouds / elapsed:.1f} clouds/min, "
                        f"{positives} positives, {elapsed / 60:.1f} min"
                    )
                # Keep the manifest current, so a killed run still lists what it finished.
                write_json_atomic(out_dir / MANIFEST_NAME, build_manifest(out_dir, units, run_config))
    except BaseException:
        # Ctrl-C or a failed unit: stop the workers first (a shard they finish meanwhile is
        # renamed into place atomically), then list exactly the shards on disk.
        iterate.close()
        write_json_atomic(out_dir / MANIFEST_NAME, build_manifest(out_dir, units, run_config))
        raise
    manifest = build_manifest(out_dir, units, run_config)
    write_json_atomic(out_dir / MANIFEST_NAME, manifest)
    elapsed = time.perf_counter() - start
    if todo:
        console.print(
            f"made {len(todo)} shards in {elapsed:.1f} s: {trials / elapsed:.1f} trials/s, "
            f"{60.0 * clouds / elapsed:.1f} clouds/min, {positives} positives"
        )
    console.print(_table(manifest, units[0].split))
    return manifest
