"""python -m aograsp_drake.datagen: generate (or resume) one split of the dataset. See README.md."""

import argparse
import dataclasses as dc
import sys

from aograsp_drake.datagen.splits import SPLIT_CATEGORIES, SPLITS


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m aograsp_drake.datagen", description=__doc__)
    parser.add_argument("--split", choices=SPLITS, default="train")
    parser.add_argument(
        "--categories",
        default=None,
        help="comma-separated; default: all of the split's (train/val: Box,Dishwasher,Microwave,"
        "Safe,TrashCan; test: Oven,StorageFurniture)",
    )
    parser.add_argument(
        "--objects",
        default=None,
        help="comma-separated bring-your-own objects instead of procedural categories: URDF/SDF files "
        "(metadata JSON beside them) or PartNet-Mobility-style folders; each is an instance of --split",
    )
    parser.add_argument("--instances-per-category", type=int, help="procedural instances per category")
    parser.add_argument(
        "--first-instance", type=int, default=0, help="index of the first instance in the split's seed range"
    )
    parser.add_argument("--out", required=True)
    parser.add_argument(
        "--states", type=int, default=10, help="per instance: 1 closed + (states - 1) random open"
    )
    parser.add_argument("--views", type=int, default=20, help="camera viewpoints per state")
    parser.add_argument("--trials-per-state", type=int, default=300)
    parser.add_argument("--noise", default="realsense_d435", choices=["realsense_d435", "zed2", "none"])
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--workers", type=int, default=2, help="0 runs in this process")
    parser.add_argument("--backend", choices=["local", "ray"], default="local")
    parser.add_argument("--ray-address", default=None, help="a Ray cluster's address (default: a local Ray)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--no-progress", action="store_true")
    return parser


def _check_arguments(args) -> None:
    """Everything that can be refused before any work, as one-line ValueErrors."""
    from aograsp_drake.atomic_io import check_writable_dir

    if (args.objects is None) == (args.instances_per_category is None):
        raise ValueError("give either --instances-per-category (procedural objects) or --objects (your own)")
    for flag, value, least in (
        (
            "--instances-per-category",
            1 if args.instances_per_category is None else args.instances_per_category,
            1,
        ),
        ("--states", args.states, 1),
        ("--views", args.views, 1),
        ("--trials-per-state", args.trials_per_state, 1),
        ("--width", args.width, 1),
        ("--height", args.height, 1),
        ("--first-instance", args.first_instance, 0),
        ("--workers", args.workers, 0),
    ):
        if value < least:
            raise ValueError(f"{flag}: must be at least {least}, got {value}")
    check_writable_dir(args.out, "--out")


def main(argv=None) -> int:
    from aograsp_drake.datagen.run import generate, plan_object_units, plan_units
    from aograsp_drake.datagen.work import ViewConfig

    args = make_parser().parse_args(argv)
    categories = args.categories.split(",") if args.categories else list(SPLIT_CATEGORIES[args.split])
    views = ViewConfig(num_views=args.views, width=args.width, height=args.height, noise=args.noise)
    try:
        _check_arguments(args)
        if args.objects is not None:
            object_paths = [path for path in args.objects.split(",") if path]
            units = plan_object_units(
                args.out,
                args.split,
                object_paths,
                args.states,
                args.views,
                args.trials_per_state,
                args.seed,
                views,
            )
            categories = sorted({unit.category for unit in units})
        else:
            object_paths = None
            units = plan_units(
                args.out,
                args.split,
                categories,
                args.instances_per_category,
                args.states,
                args.views,
                args.trials_per_state,
                args.seed,
                args.first_instance,
                views=views,
            )
    except ValueError as e:  # OutputPathError, unknown categories, seed ranges
        print(f"error: {' '.join(str(e).split())}", file=sys.stderr)
        return 2
    run_config = dict(
        split=args.split,
        categories=categories,
        instances_per_category=args.instances_per_category,
        first_instance=args.first_instance,
        states=args.states,
        trials_per_state=args.trials_per_state,
        seed=args.seed,
        views=dc.asdict(views),
        sampling=dc.asdict(units[0].sampling),
    )
    if object_paths is not None:  # only then: a procedural run's manifest keeps its bytes
        run_config["objects"] = [unit.object_path for unit in units if unit.state_index == 0]
    try:
        generate(
            units,
            run_config,
            args.workers,
            args.backend,
            args.ray_address,
            show_progress=not args.no_progress,
        )
    except KeyboardInterrupt:
        print(
            f"interrupted: {args.out}/manifest.json lists the shards on disk; rerun the same command to resume",
            file=sys.stderr,
        )
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
