"""One full episode headless: wall time, real-time factor, and where the time goes.

    python benchmarks/episode_speed.py [--scenario scenarios/default.yaml] [--policy rigid] [--json out.json]

The baseline in the same run is the station alone (same object, zero torques, no controller,
planner or perception) over the same simulated time, so `episode / bare station` says what
the Python systems and perception cost on top of the physics on this (noisy) machine.
"""

import argparse
import json
import time

import numpy as np
from pydrake.systems.analysis import Simulator

from aograsp_drake.episode import run_episode
from aograsp_drake.plant_assembly import GRIPPER, PANDA
from aograsp_drake.scenario import load_scenario
from aograsp_drake.station import MakeStation
from aograsp_drake.vocabulary import Policy


def bare_station_wall(scenario_path: str, duration: float) -> float:
    bare = load_scenario(scenario_path)
    bare.cameras = {}
    station = MakeStation(bare)
    context = station.CreateDefaultContext()
    station.GetInputPort(f"{PANDA}.torque").FixValue(context, np.zeros(7))
    station.GetInputPort(f"{GRIPPER}.command").FixValue(context, [0.085])
    simulator = Simulator(station, context)
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(duration)
    return time.perf_counter() - start


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--policy", default=Policy.RIGID.value)
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    scenario_path = args.scenario
    scenario = load_scenario(scenario_path, [f"policy.name={args.policy}"])
    start = time.perf_counter()
    summary = run_episode(scenario)
    total = time.perf_counter() - start
    bare = bare_station_wall(scenario_path, summary["sim_time"])
    print("| measure | value |\n|---|---|")
    print(f"| outcome | {summary['outcome']} |")
    print(f"| simulated time | {summary['sim_time']:.2f} s |")
    print(f"| build time | {summary['build_time']:.2f} s |")
    print(f"| simulation wall time (incl. perception and planning) | {summary['wall_time']:.2f} s |")
    print(f"| real-time factor | {summary['realtime_factor']:.2f} |")
    print(f"| whole episode wall time | {total:.2f} s |")
    print(
        f"| baseline: bare station wall time, same sim time | {bare:.2f} s (RTF {summary['sim_time'] / bare:.2f}) |"
    )
    print(f"| episode / bare station | {summary['wall_time'] / bare:.2f} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(
                {
                    **summary,
                    "episode_wall_time": total,
                    "bare_station_wall_time": bare,
                    "bare_station_realtime_factor": summary["sim_time"] / bare,
                },
                f,
                indent=2,
            )
