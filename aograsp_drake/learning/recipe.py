"""`python -m aograsp_drake.train recipe --data DIR --out RUN`: the point predictor's whole
training, from random weights, as one command.

A recipe (models/aograsp/recipe.yaml is the shipped model's) is a seed and an ordered list of
phases; each phase is one `train` run in RUN/<phase name>/ with a step budget and the
TrainConfig settings it changes, and may start from an earlier phase's final weights. Step
budgets, step-based validation and per-(seed, step) randomness make the result a function of
the recipe, the data and the seed, not of the machine's speed: the same command on the same
data gives the same weights (up to float summation order across thread counts).

RUN/pointscore.pt is the last phase's best.pt, chosen on the val split alone (the recipe
validates on val only, so the test categories play no part in it); a dataset without a val
split gives its last weights. `--max-minutes` caps this invocation's wall time; the run stops
with checkpoints and `--resume` goes on from the step it reached, to the same weights.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
import types
import typing
from collections.abc import Callable, Sequence
from pathlib import Path

import yaml

from aograsp_drake.atomic_io import atomic_write_bytes
from aograsp_drake.learning.train import (
    BEST_NAME,
    LAST_NAME,
    MODES,
    STATE_NAME,
    TrainConfig,
    TrainingError,
    manifest_sha256,
    train,
)

DEFAULT_RECIPE = Path(__file__).resolve().parents[2] / "models" / "aograsp" / "recipe.yaml"
RESULT_NAME = "pointscore.pt"
RECIPE_RECORD = "recipe.json"
SUMMARY_NAME = "summary.json"
# TrainConfig fields a recipe phase may not set: the recipe and the command decide them.
_RESERVED = {
    "mode",
    "data",
    "out",
    "resume",
    "init",
    "max_steps",
    "max_minutes",
    "seed",
    "threads",
    "progress",
}


@dataclasses.dataclass(frozen=True)
class RecipePhase:
    name: str
    mode: str
    steps: int
    # The phase whose final weights (last.pt) initialise this one; None: random weights.
    init: str | None = None
    settings: dict = dataclasses.field(default_factory=dict)


@dataclasses.dataclass(frozen=True)
class Recipe:
    phases: tuple[RecipePhase, ...]
    seed: int = 0

    def scaled(self, scale: float) -> Recipe:
        """The same recipe with every phase's step budget, and its validation interval, times
        `scale` (at least 1 step): a scaled run validates as often relative to its length."""
        if not scale > 0:
            raise TrainingError(f"--scale must be positive, got {scale}")

        def scaled_steps(steps):
            return max(1, round(steps * scale))

        phases = []
        for phase in self.phases:
            settings = dict(phase.settings)
            if settings.get("val_every_steps") is not None:
                settings["val_every_steps"] = scaled_steps(settings["val_every_steps"])
            phases.append(dataclasses.replace(phase, steps=scaled_steps(phase.steps), settings=settings))
        phases = tuple(phases)
        return dataclasses.replace(self, phases=phases)

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)


def _setting_type(name: str) -> type:
    """The type TrainConfig declares for `name`, without its Optional (`int | None` -> int)."""
    declared = typing.get_type_hints(TrainConfig)[name]
    kinds = [kind for kind in typing.get_args(declared) if kind is not type(None)]
    kind = kinds[0] if typing.get_origin(declared) is types.UnionType else declared
    return typing.get_origin(kind) or kind


def _typed_setting(phase: str, name: str, value):
    """`value` as the type TrainConfig declares for `name` (YAML reads 1e-3 as a string, lists
    for tuples), or a TrainingError that names the phase and the field."""
    where = f"recipe phase {phase!r}: {name}"
    if name in _RESERVED:
        raise TrainingError(f"{where}: set by the recipe or the command, not by a phase's settings")
    fields = {field.name for field in dataclasses.fields(TrainConfig)}
    if name not in fields:
        raise TrainingError(f"{where}: not a training setting (TrainConfig has {', '.join(sorted(fields))})")
    kind = _setting_type(name)
    try:
        if kind is bool or isinstance(value, bool):  # a bool is neither a number nor a name here
            if kind is not bool or not isinstance(value, bool):
                raise ValueError
            return value
        if kind is float:
            return float(value)
        if kind is int:
            if float(value) != int(float(value)):
                raise ValueError
            return int(float(value))
        if kind is tuple:
            return tuple(str(item) for item in ([value] if isinstance(value, str) else value))
        return kind(value)
    except (TypeError, ValueError):
        raise TrainingError(f"{where}: {value!r} is not a valid {kind.__name__}") from None


def recipe_from_dict(data: dict, source: str = "recipe") -> Recipe:
    """A checked Recipe from its YAML/JSON form ({"seed": int, "phases": [{name, mode, steps,
    init?, settings?}, ...]}); every mistake is a TrainingError naming the field."""
    if not isinstance(data, dict) or not isinstance(data.get("phases"), list) or not data["phases"]:
        raise TrainingError(f"{source}: needs a non-empty list `phases`")
    unknown = set(data) - {"seed", "phases"}
    if unknown:
        raise TrainingError(f"{source}: unknown key(s) {', '.join(sorted(unknown))} (known: seed, phases)")
    phases, names = [], []
    for index, entry in enumerate(data["phases"]):
        where = f"{source}: phases[{index}]"
        if not isinstance(entry, dict):
            raise TrainingError(f"{where}: must be a mapping")
        extra = set(entry) - {"name", "mode", "steps", "init", "settings"}
        if extra:
            raise TrainingError(f"{where}: unknown key(s) {', '.join(sorted(extra))}")
        name = entry.get("name")
        if not isinstance(name, str) or not name.isidentifier() or name in names:
            raise TrainingError(f"{where}.name: a unique identifier is needed, got {name!r}")
        if entry.get("mode") not in MODES:
            raise TrainingError(f"{where}.mode: one of {MODES}, got {entry.get('mode')!r}")
        steps = entry.get("steps")
        if not isinstance(steps, int) or isinstance(steps, bool) or steps < 1:
            raise TrainingError(f"{where}.steps: a positive integer, got {steps!r}")
        init = entry.get("init")
        if init is not None and init not in names:
            raise TrainingError(
                f"{where}.init: {init!r} is not an earlier phase ({', '.join(names) or 'none'})"
            )
        settings = entry.get("settings") or {}
        if not isinstance(settings, dict):
            raise TrainingError(f"{where}.settings: must be a mapping")
        typed = {key: _typed_setting(name, key, value) for key, value in settings.items()}
        phases.append(RecipePhase(name, entry["mode"], steps, init, typed))
        names.append(name)
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise TrainingError(f"{source}: seed must be an integer, got {seed!r}")
    return Recipe(tuple(phases), seed)


def load_recipe(path: str | Path = DEFAULT_RECIPE, overrides: Sequence[str] = ()) -> Recipe:
    """The recipe in `path`, with `overrides` "PHASE.FIELD=VALUE" (VALUE in YAML) applied to
    its phases' settings (or "PHASE.steps=N", "seed=N")."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as error:
        raise TrainingError(f"--recipe {path}: {error.strerror or error}") from None
    except yaml.YAMLError as error:
        raise TrainingError(f"--recipe {path}: not valid YAML ({' '.join(str(error).split())})") from None
    if isinstance(data, dict) and isinstance(data.get("phases"), list):
        for override in overrides:
            _apply_override(data, override)
    return recipe_from_dict(data, str(path))


def _apply_override(data: dict, override: str) -> None:
    key, equals, text = override.partition("=")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        value = None
        equals = ""
    if not equals:
        raise TrainingError(f"--set {override!r}: expected PHASE.FIELD=VALUE (or seed=N)")
    if key == "seed":
        data["seed"] = value
        return
    phase_name, _, field = key.partition(".")
    phases = {entry.get("name"): entry for entry in data["phases"] if isinstance(entry, dict)}
    if phase_name not in phases or not field:
        raise TrainingError(f"--set {override!r}: PHASE is one of {', '.join(map(str, phases))}, then .FIELD")
    if field in ("steps", "init", "mode"):
        phases[phase_name][field] = value
    else:
        phases[phase_name].setdefault("settings", {})[field] = value


def _phase_step(run_dir: Path) -> int | None:
    """The step a phase's saved train state reached, or None when it has not started."""
    import torch

    state_path = run_dir / STATE_NAME
    if not state_path.is_file():
        return None
    return int(torch.load(state_path, map_location="cpu", weights_only=False)["step"])


def _record(recipe: Recipe, data: str, scale: float) -> dict:
    return {"recipe": recipe.to_dict(), "scale": scale, "data_manifest_sha256": manifest_sha256(data)}


def _check_run_dir(out: Path, record: dict, resume: bool) -> None:
    recorded = out / RECIPE_RECORD
    if not resume:
        if recorded.exists():
            raise TrainingError(f"--out {out} holds a recipe run already; pass --resume to continue it")
        return
    if not recorded.is_file():
        raise TrainingError(f"--resume: {out} holds no recipe run ({RECIPE_RECORD} missing)")
    saved = json.loads(recorded.read_text())
    if saved != json.loads(json.dumps(record)):
        changed = [key for key in record if json.loads(json.dumps(record[key])) != saved.get(key)]
        raise TrainingError(
            f"--resume: {out} was started with another {', '.join(changed)}; "
            "a recipe run continues only with the recipe, scale and data it began with"
        )


def run_recipe(
    recipe: Recipe,
    data: str,
    out: str,
    resume: bool = False,
    max_minutes: float | None = None,
    threads: int | None = None,
    progress: bool = True,
    scale: float = 1.0,
    log: Callable[[str], None] | None = None,
) -> dict:
    """Runs (or continues) every phase of `recipe` in order; returns
    {"complete": bool, "phases": {name: train summary}, "result": path or None, "stop_reason"}."""
    log = log or (lambda message: print(message, file=sys.stderr))
    if not Path(data).is_dir():
        raise TrainingError(f"--data {data}: not a directory")
    if max_minutes is not None and not max_minutes > 0:
        raise TrainingError(f"--max-minutes must be positive, got {max_minutes}")
    scaled = recipe.scaled(scale)
    out_dir = Path(out)
    record = _record(scaled, data, scale)
    _check_run_dir(out_dir, record, resume)
    out_dir.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(out_dir / RECIPE_RECORD, json.dumps(record, indent=2, sort_keys=True).encode())

    deadline = None if max_minutes is None else time.monotonic() + 60 * max_minutes
    summaries, stop_reason = {}, None
    for phase in scaled.phases:
        phase_dir = out_dir / phase.name
        reached = _phase_step(phase_dir)
        if reached is not None and reached >= phase.steps:
            log(f"recipe phase {phase.name}: done earlier ({reached} steps)")
            continue
        minutes_left = None if deadline is None else (deadline - time.monotonic()) / 60
        if minutes_left is not None and minutes_left <= 0:
            stop_reason = f"max_minutes {max_minutes} reached before phase {phase.name}"
            break
        log(
            f"recipe phase {phase.name} ({phase.mode}, {phase.steps} steps"
            + (f", from {phase.init}" if phase.init else ", from random weights")
            + (f", resuming at step {reached}" if reached is not None else "")
            + ")"
        )
        config = TrainConfig(
            mode=phase.mode,
            data=data,
            out=str(phase_dir),
            resume=reached is not None,
            init=str(out_dir / phase.init / LAST_NAME) if phase.init and reached is None else None,
            max_steps=phase.steps,
            max_minutes=minutes_left,
            seed=scaled.seed,
            threads=threads,
            progress=progress,
            **{"epochs": 1_000_000, **phase.settings},
        )
        summary = train(config, log=log)
        summaries[phase.name] = summary
        if summary["step"] < phase.steps:
            stop_reason = (
                f"phase {phase.name} at step {summary['step']} of {phase.steps}: {summary['stop_reason']}"
            )
            break
    if stop_reason is not None:
        log(f"recipe stopped ({stop_reason}); the same command with --resume continues it")
        return {"complete": False, "phases": summaries, "result": None, "stop_reason": stop_reason}

    final_dir = out_dir / scaled.phases[-1].name
    chosen = final_dir / BEST_NAME if (final_dir / BEST_NAME).is_file() else final_dir / LAST_NAME
    result = out_dir / RESULT_NAME
    atomic_write_bytes(result, chosen.read_bytes())
    summary = {
        "complete": True,
        "phases": {name: _jsonable(value) for name, value in summaries.items()},
        "result": str(result),
        "chosen": str(chosen.relative_to(out_dir)),
        "stop_reason": None,
    }
    atomic_write_bytes(out_dir / SUMMARY_NAME, json.dumps(summary, indent=2, sort_keys=True).encode())
    log(f"recipe complete: {result} (= {chosen.relative_to(out_dir)})")
    return summary


def _jsonable(value):
    return json.loads(json.dumps(value, default=str))


def build_arg_parser():
    import argparse

    parser = argparse.ArgumentParser(
        prog="python -m aograsp_drake.train recipe",
        description="Train the point predictor from random weights by a recipe (default: the shipped "
        "model's, models/aograsp/recipe.yaml): pre-training, then fine-tuning, best weights chosen on val. "
        "Writes RUN/pointscore.pt; interruptible, --resume continues exactly.",
    )
    parser.add_argument("--data", required=True, help="a generated AO-Grasp dataset directory")
    parser.add_argument("--out", required=True, help="run directory (one sub-directory per phase)")
    parser.add_argument("--recipe", default=str(DEFAULT_RECIPE), help="recipe YAML (default: %(default)s)")
    parser.add_argument("--resume", action="store_true", help="continue the run in --out")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PHASE.FIELD=VALUE",
        help="change one setting of the recipe, e.g. --set finetune.min_state_positives=1 (repeatable)",
    )
    parser.add_argument(
        "--max-minutes",
        type=float,
        help="CPU budget of this invocation in wall minutes: stop with checkpoints when it is spent "
        "(--resume continues to the same weights)",
    )
    parser.add_argument(
        "--scale",
        type=float,
        default=1.0,
        help="multiply every phase's step budget (e.g. 0.01 for a smoke run on a small dataset)",
    )
    parser.add_argument(
        "--threads", type=int, help="torch CPU threads (default: the cores this process may use)"
    )
    parser.add_argument("--no-progress", dest="progress", action="store_false")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_arg_parser().parse_args(argv)
    try:
        recipe = load_recipe(args.recipe, args.set)
        summary = run_recipe(
            recipe,
            args.data,
            args.out,
            resume=args.resume,
            max_minutes=args.max_minutes,
            threads=args.threads,
            progress=args.progress,
            scale=args.scale,
        )
    except TrainingError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0 if summary["complete"] else 130
