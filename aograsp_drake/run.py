"""Run one scenario: `python -m aograsp_drake.run scenarios/default.yaml [--meshcat] [--html out.html]`.

Prints one JSON line (scenario, sim/wall time, real-time factor, outcome fields). With
`--html` it writes a self-contained Meshcat replay; with `--meshcat` it prints Meshcat's URL
and keeps serving until Ctrl-C.
"""

import argparse
import json
import logging
import math
import sys
import time
from pathlib import Path

from aograsp_drake.atomic_io import OutputPathError, check_writable
from aograsp_drake.scenario import ScenarioError, load_scenario
from aograsp_drake.vocabulary import POLICIES


def _parse_args(argv):
    parser = argparse.ArgumentParser(prog="python -m aograsp_drake.run", description=__doc__.splitlines()[0])
    parser.add_argument("scenario", type=Path, help="scenario YAML file")
    parser.add_argument(
        "--meshcat", action="store_true", help="show the run live in Meshcat and keep serving"
    )
    parser.add_argument("--html", type=Path, help="write a self-contained Meshcat HTML replay here")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario field, e.g. --set random_seed=3 --set object.name=drawer (repeatable)",
    )
    parser.add_argument(
        "--duration",
        type=float,
        help="override simulation_duration (s per attempt; see planner.max_attempts)",
    )
    parser.add_argument("--policy", choices=POLICIES, help="override policy.name")
    parser.add_argument(
        "--checkpoint", help="override policy.checkpoint (an AO-Grasp point-score checkpoint)"
    )
    return parser.parse_args(argv)


def _yaml_float(value: float) -> str:
    """YAML spells NaN and infinities .nan/.inf; Python's repr would read back as a string."""
    if math.isnan(value):
        return ".nan"
    if math.isinf(value):
        return ".inf" if value > 0 else "-.inf"
    return repr(value)


def main(argv=None) -> int:
    args = _parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    overrides = list(args.overrides)
    if args.policy:
        overrides.append(f"policy.name={args.policy}")
    if args.checkpoint:
        overrides.append(f"policy.checkpoint={args.checkpoint}")
    if args.duration is not None:  # an override, so that it gets the same checks as --set
        overrides.append(f"simulation_duration={_yaml_float(args.duration)}")
    try:
        scenario = load_scenario(args.scenario, overrides)
        if args.html:
            check_writable(args.html, "--html")  # before the episode, whose result it would lose
    except (ScenarioError, OutputPathError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

    from aograsp_drake.episode import run_episode  # the simulator's modules only for a valid scenario

    meshcat = None
    if args.meshcat or args.html:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
        if args.meshcat:
            print(f"Meshcat: {meshcat.web_url()}", file=sys.stderr, flush=True)
    try:
        summary = run_episode(scenario, meshcat=meshcat, record=bool(args.html))
    except ScenarioError as e:
        print(f"error: {args.scenario}: {e}", file=sys.stderr)
        return 2
    summary = {"scenario": str(args.scenario), **summary}
    if args.html:
        args.html.parent.mkdir(parents=True, exist_ok=True)
        args.html.write_text(meshcat.StaticHtml())
        summary["replay_html"] = str(args.html.resolve())
    print(json.dumps(summary), flush=True)
    if args.meshcat:
        print("Serving Meshcat; press Ctrl-C to quit.", file=sys.stderr, flush=True)
        try:
            while True:
                time.sleep(1.0)
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
