"""Size of the default scenario's self-contained Meshcat HTML replay.

    python benchmarks/replay_size.py [--scenario scenarios/default.yaml] [--json out.json]

Runs the scenario's episode with a recording Meshcat, as `python -m aograsp_drake.run SCENARIO
--html OUT` does, and measures `StaticHtml()`; then the same with the Panda's visual meshes
converted without decimation (a fresh cache for the Panda, `robot_models._decimate` disabled),
the same run's baseline. Each episode takes about as long as the `e2e` benchmark's.
"""

import argparse
import json
import os
import tempfile
from unittest import mock

from pydrake.geometry import Meshcat

from aograsp_drake import robot_models
from aograsp_drake.episode import run_episode
from aograsp_drake.scenario import load_scenario


def replay_bytes(scenario_path: str) -> tuple[int, str]:
    meshcat = Meshcat()
    summary = run_episode(load_scenario(scenario_path), meshcat=meshcat, record=True)
    return len(meshcat.StaticHtml().encode()), summary["outcome"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()

    size, outcome = replay_bytes(args.scenario)
    # A fresh cache, so that the Panda is converted again (everything else there is regenerated).
    with (
        tempfile.TemporaryDirectory() as cache,
        mock.patch.object(robot_models, "_decimate", lambda scene: None),
        mock.patch.dict(os.environ, {"AOGRASP_CACHE": cache}),
    ):
        undecimated, baseline_outcome = replay_bytes(args.scenario)
    print(f"{args.scenario}: HTML replay {size / 1e6:.2f} MB ({outcome})")
    print(f"  same, Panda visual meshes not decimated: {undecimated / 1e6:.2f} MB ({baseline_outcome})")
    print(f"  target <= 4 MB: {'met' if size <= 4e6 else 'not met'}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    "scenario": args.scenario,
                    "replay_bytes": size,
                    "undecimated_replay_bytes": undecimated,
                    "outcome": outcome,
                    "baseline_outcome": baseline_outcome,
                },
                f,
                indent=2,
            )


if __name__ == "__main__":
    main()
