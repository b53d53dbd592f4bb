"""Collision-aware planning's cost: planning time per attempt and the episode's real-time factor,
with the perceived scene as obstacles (`planner.cloud_obstacles`, the default) against without
(`planner.cloud_obstacles=false`), in one run.

    python benchmarks/planning_speed.py [--scenario scenarios/default.yaml] [--json out.json]

"Planning" is the wall time the planner spends choosing a proposal: voxels into the collision
world, each candidate's IK and checks, the path search (`planning_time_s` of the summary).
"""

import argparse
import json

from aograsp_drake.episode import run_episode
from aograsp_drake.scenario import load_scenario
from aograsp_drake.vocabulary import Policy

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--policy", default=Policy.RIGID.value)
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    results = {}
    for label, overrides in (
        ("floor_and_support", ["planner.cloud_obstacles=false"]),
        ("cloud_obstacles", ["planner.cloud_obstacles=true"]),
    ):
        scenario = load_scenario(args.scenario, [f"policy.name={args.policy}", *overrides])
        summary = run_episode(scenario)
        attempts = max(len(summary["attempts"]), 1)
        results[label] = {
            "planning_time_per_attempt_s": summary["planning_time_s"] / attempts,
            "realtime_factor": summary["realtime_factor"],
            "outcome": summary["outcome"],
        }
    print("| collision world | planning per attempt | real-time factor | outcome |\n|---|---|---|---|")
    for label, r in results.items():
        print(
            f"| {label} | {r['planning_time_per_attempt_s']:.3f} s | {r['realtime_factor']:.2f} | {r['outcome']} |"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
