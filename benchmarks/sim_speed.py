"""Station speed: diagram build time and the real-time factor of holding still for 2 s headless.

    python benchmarks/sim_speed.py [--duration 2.0] [--object NAME] [--json out.json]

The baseline in the same run is the bare plant (no controller, no cameras, zero torques), so
the ratio shows what the rest of the diagram costs on this (noisy) machine.
"""

import argparse
import json
import time

import numpy as np
from pydrake.systems.analysis import Simulator

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.plant_assembly import GRIPPER, PANDA
from aograsp_drake.scenario import Scenario
from aograsp_drake.station import MakeStation


def _timed_advance(simulator: Simulator, duration: float) -> float:
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(duration)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--object", default="", help="object name (default: none)")
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    scenario = Scenario()
    scenario.object.name = args.object

    start = time.perf_counter()
    diagram = MakeEpisodeDiagram(scenario)
    build = time.perf_counter() - start
    wall = _timed_advance(Simulator(diagram), args.duration)

    bare = Scenario()
    bare.object.name = args.object
    bare.cameras = {}
    station = MakeStation(bare)
    context = station.CreateDefaultContext()
    station.GetInputPort(f"{PANDA}.torque").FixValue(context, np.zeros(7))
    station.GetInputPort(f"{GRIPPER}.command").FixValue(context, [0.085])
    bare_wall = _timed_advance(Simulator(station, context), args.duration)

    print("| measure | value |\n|---|---|")
    print(f"| diagram build time | {build:.2f} s |")
    print(f"| hold still {args.duration:g} s: wall time | {wall:.2f} s |")
    print(f"| hold still: real-time factor | {args.duration / wall:.2f} |")
    print(f"| baseline (bare plant) real-time factor | {args.duration / bare_wall:.2f} |")
    print(f"| full diagram / bare plant wall time | {wall / bare_wall:.2f} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    "duration": args.duration,
                    "build_time": build,
                    "wall_time": wall,
                    "realtime_factor": args.duration / wall,
                    "bare_wall_time": bare_wall,
                    "bare_realtime_factor": args.duration / bare_wall,
                },
                f,
                indent=2,
            )


if __name__ == "__main__":
    main()
