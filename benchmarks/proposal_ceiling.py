"""How good the arm's grasps could be: each scene's proposals tried with the floating gripper.

    python benchmarks/proposal_ceiling.py --suite scenarios/procedural_val --out ceiling.jsonl \
        [--episodes reports/procedural_val/episodes.jsonl] [--policy aograsp] [--set KEY=VALUE ...] \
        [--scenes closed_box_0,open_safe_3]

For every scene of an arm suite it runs the episode until the planner closes the gripper (or
gives up), then takes the proposals the planner saw (each with its alternative grasps) and the
grasp it executed, and tries each with the floating-gripper labelling protocol at the scene's
object state (`floating_gripper.FloatingGripperLab`: the gripper spawned at the grasp, closed,
pulled along the part's true opening arc). One JSON line per scene, appended as it finishes
(a killed run resumes where it stopped). The summary separates what the arm could change from
what it could not:

- the executed grasp's floating outcome against the arm's outcome (`--episodes`: the records
  of `python -m aograsp_drake.eval realworld` on the same suite and policy): an arm failure
  whose grasp also fails floating was lost at the grasp choice, not in the execution;
- how many failing scenes have any proposal that succeeds floating (the most a better choice
  among today's proposals could gain), and how many of those the planner had not ruled out
  (`skipped`: out of reach or colliding with the seen scene).

The floating protocol knows the object (true arc, no hinge friction, no arm): an upper bound on
a grasp, not a prediction of the arm's outcome.
"""

import argparse
import collections
import json
import sys
from pathlib import Path

from _scene_rows import run_scene_rows, run_to_proposals, suite_rows

# How long the first attempt may take to reach the close (s, simulated): the pre-grasp move
# and the approach take about 4 s.
CLOSE_BY = 8.0


def scene_ceiling(scenario) -> dict:
    """The proposals, the executed grasp and their floating outcomes for one scenario."""
    from aograsp_drake.floating_gripper import FloatingGripperLab
    from aograsp_drake.plant_assembly import OBJECT
    from aograsp_drake.station import resolve_scenario_object
    from aograsp_drake.systems.grasp_planner import Phase

    object_files = resolve_scenario_object(scenario)
    episode = run_to_proposals(scenario, CLOSE_BY)
    plant, context = episode.plant, episode.context
    X_WO = plant.EvalBodyPoseInWorld(
        episode.plant_context, plant.GetBodyByName("base", plant.GetModelInstanceByName(OBJECT))
    )
    proposals = episode.proposals
    plan = episode.plan()
    while plan.phase not in (Phase.CLOSE, Phase.DONE) and context.get_time() < CLOSE_BY:
        episode.simulator.AdvanceTo(context.get_time() + 0.1)
        plan = episode.plan()
    lab = FloatingGripperLab(object_files, joint_positions=dict(scenario.object.joint_positions))

    def floating(X_WG) -> str:
        return str(lab.run_trial(X_WO.inverse() @ X_WG).outcome)

    trials = [
        [floating(X_WG) for X_WG in [proposal.X_WG, *(X for X, _ in proposal.alternatives)]]
        for proposal in proposals
    ]
    executed = plan.phase == Phase.CLOSE and plan.X_WG is not None
    return dict(
        executed_index=plan.proposal_index if executed else -1,
        executed_floating=floating(plan.X_WG) if executed else "",
        skipped={str(i): str(reason) for i, reason in plan.skipped},
        floating=trials,
    )


def summarize(rows: list[dict], arm: dict[str, dict]) -> str:
    lines = []
    executed = [r for r in rows if r["executed_floating"]]
    pairs = collections.Counter(
        (arm.get(r["scene"], {}).get("outcome", "?"), r["executed_floating"]) for r in executed
    )
    lines.append(f"scenes {len(rows)}, with an executed grasp {len(executed)}")
    lines.append("arm outcome -> the executed grasp floating: count")
    lines += [f"  {a} -> {f}: {n}" for (a, f), n in sorted(pairs.items())]
    # Without the arm's records every scene counts as failing.
    failing = [r for r in rows if not arm.get(r["scene"], {}).get("success", False)]
    with_any = [r for r in failing if any("success" in t for t in r["floating"])]
    open_to_planner = [
        r
        for r in with_any
        if any("success" in t and str(i) not in r["skipped"] for i, t in enumerate(r["floating"]))
    ]
    lines.append(
        f"failing scenes {len(failing)}: with a proposal that succeeds floating {len(with_any)}, "
        f"of which one not ruled out by the planner {len(open_to_planner)}"
    )
    outcomes = collections.Counter(o for r in rows for t in r["floating"] for o in t)
    lines.append(f"all proposals' floating outcomes: {dict(sorted(outcomes.items()))}")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", required=True, type=Path)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--episodes", type=Path, help="the eval's episodes.jsonl on this suite")
    parser.add_argument("--policy", default="aograsp")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--scenes", help="comma-separated scene names (default: the whole suite)")
    args = parser.parse_args(argv)

    from aograsp_drake.scenario import load_scenario

    def scene_row(name: str) -> dict:
        scenario = load_scenario(args.suite / f"{name}.yaml", [f"policy.name={args.policy}", *args.set])
        return dict(policy=args.policy, **scene_ceiling(scenario))

    names = [row["name"] for row in suite_rows(parser, args.suite, args.scenes)]
    done = run_scene_rows(args.out, names, scene_row)
    arm = {}
    if args.episodes:
        arm = {
            r["scene"]: r
            for r in map(json.loads, args.episodes.read_text().splitlines())
            if r["policy"] == args.policy
        }
    print(summarize([done[n] for n in names if n in done], arm))
    return 0


if __name__ == "__main__":
    sys.exit(main())
