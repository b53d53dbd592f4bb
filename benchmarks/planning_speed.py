"""Collision-aware planning's cost: planning time per attempt and the episode's real-time factor,
with the perceived scene as obstacles (`planner.cloud_obstacles`, the default) against without
(`planner.cloud_obstacles=false`), in one run.

    python benchmarks/planning_speed.py [--scenario scenarios/default.yaml] [--repeats 3] [--json out.json]

"Planning" is the wall time the planner spends choosing a proposal: voxels into the collision
world, each candidate's IK and checks, the path search (`planning_time_s` of the summary).
The two settings run in turn, `--repeats` times, and each column is the median over its runs:
single runs of each on this noisy machine gave ratios of real-time factors from 0.68 to 1.30.
"""

import argparse
import json
import statistics

from aograsp_drake.episode import run_episode
from aograsp_drake.scenario import load_scenario
from aograsp_drake.vocabulary import Policy

SETTINGS = {
    "floor_and_support": ["planner.cloud_obstacles=false"],
    "cloud_obstacles": ["planner.cloud_obstacles=true"],
}

if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument("--policy", default=Policy.RIGID.value)
    parser.add_argument("--repeats", type=int, default=3, help="runs of each setting, interleaved")
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1, got {args.repeats}")
    runs = {label: [] for label in SETTINGS}
    for _ in range(args.repeats):
        for label, overrides in SETTINGS.items():
            scenario = load_scenario(args.scenario, [f"policy.name={args.policy}", *overrides])
            summary = run_episode(scenario)
            runs[label].append(
                {
                    "planning_time_per_attempt_s": summary["planning_time_s"]
                    / max(len(summary["attempts"]), 1),
                    "realtime_factor": summary["realtime_factor"],
                    "outcome": summary["outcome"],
                }
            )
    results = {
        label: {
            key: statistics.median(r[key] for r in rs)
            for key in ("planning_time_per_attempt_s", "realtime_factor")
        }
        | {"outcomes": [r["outcome"] for r in rs]}
        for label, rs in runs.items()
    }
    print(
        f"| collision world (median of {args.repeats}) | planning per attempt | real-time factor | outcomes |"
    )
    print("|---|---|---|---|")
    for label, r in results.items():
        print(
            f"| {label} | {r['planning_time_per_attempt_s']:.3f} s | {r['realtime_factor']:.2f} | "
            f"{', '.join(r['outcomes'])} |"
        )
    base, cloud = (
        results["floor_and_support"]["realtime_factor"],
        results["cloud_obstacles"]["realtime_factor"],
    )
    print(f"real-time factor, cloud_obstacles / floor_and_support: {cloud / base:.2f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"repeats": args.repeats, "runs": runs, "medians": results}, f, indent=2)
