"""Whether the planned pull points the way the part opens: every proposal's direction of motion
against the true opening direction at its grasp point.

    python benchmarks/pull_direction.py --suite scenarios/procedural_val --out pull_direction.jsonl \
        [--policy aograsp] [--set KEY=VALUE ...] [--scenes closed_box_0,open_safe_3]

For every scene of an arm suite it runs the episode until the planner has perceived, takes the
proposals the planner saw and, for each, the object body its grasp point lies on (the nearest
object geometry within `ON_PART` of the point, from SceneGraph) and that point's velocity
direction for an opening motion of the joint that moves it most (the plant's Jacobian: an
oracle the pipeline never sees). The cosine between it and the proposal's direction of motion
(`proposals.part_normal_radius`, `proposals.away_from_object_cos`) says where the pull starts:
the opening way (cosine > `DECISIVE`), the closing way (< -`DECISIVE`) or sideways, where the
planner's probes must find the way. One JSON line per scene, appended as it finishes (a killed
run resumes). The summary counts the top proposal and all proposals, closed and open states.
"""

import argparse
import collections
import sys
from pathlib import Path

import numpy as np
from _scene_rows import run_scene_rows, run_to_proposals, suite_rows

# m: a grasp point farther than this from every object geometry is on no part.
ON_PART = 0.01
# s (simulated) by which the planner has perceived: it starts the pre-grasp move within 1 s.
PERCEIVE_BY = 4.0
# |cosine| above which the pull's start is decisive (about 73 degrees or less from the line).
DECISIVE = 0.3


def opening_cosines(scenario) -> list[float | None]:
    """Per proposal, best first: the cosine between its direction of motion and the opening
    direction at its grasp point; None where the point is on a fixed body or on no part."""
    from pydrake.multibody.tree import JacobianWrtVariable

    from aograsp_drake.plant_assembly import OBJECT

    episode = run_to_proposals(scenario, PERCEIVE_BY)
    plant, plant_context, proposals = episode.plant, episode.plant_context, episode.proposals
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    instance = plant.GetModelInstanceByName(OBJECT)
    velocity_starts = [
        plant.get_joint(j).velocity_start()
        for j in plant.GetJointIndices(instance)
        if plant.get_joint(j).num_velocities() == 1
    ]
    if not velocity_starts:  # an object without a movable joint: every point is on a fixed body
        return [None] * len(proposals)
    cosines = []
    for proposal in proposals:
        p_WP = proposal.p_WPoint
        nearest = min(
            (
                (d.distance, plant.GetBodyFromFrameId(inspector.GetFrameId(d.id_G)))
                for d in query.ComputeSignedDistanceToPoint(p_WP, ON_PART)
            ),
            key=lambda pair: pair[0],
            default=None,
        )
        if nearest is None or nearest[1].model_instance() != instance:
            cosines.append(None)
            continue
        body = nearest[1]
        X_WB = plant.EvalBodyPoseInWorld(plant_context, body)
        Jv_WP = plant.CalcJacobianTranslationalVelocity(
            plant_context,
            JacobianWrtVariable.kV,
            body.body_frame(),
            X_WB.inverse() @ p_WP,
            plant.world_frame(),
            plant.world_frame(),
        )[:, velocity_starts]
        column = int(np.argmax(np.linalg.norm(Jv_WP, axis=0)))
        v_WP = Jv_WP[:, column]
        if np.linalg.norm(v_WP) < 1e-9:  # the body does not move (a fixed part on a joint's parent)
            cosines.append(None)
            continue
        d_W = proposal.X_WG.rotation() @ np.asarray(proposal.direction_of_motion_G, float)
        cosines.append(float(d_W @ v_WP / (np.linalg.norm(d_W) * np.linalg.norm(v_WP))))
    return cosines


def start_kind(cosine: float | None) -> str:
    if cosine is None:
        return "fixed"
    return "opening" if cosine > DECISIVE else "closing" if cosine < -DECISIVE else "sideways"


def summarize(rows: list[dict]) -> str:
    lines = [f"scenes {len(rows)}; where each pull starts: opening / sideways / closing / on a fixed part"]
    for state in ("closed", "open"):
        for label, take in (("top proposal", 1), ("all proposals", None)):
            counts = collections.Counter(
                start_kind(c) for r in rows if r["state"] == state for c in r["cosines"][:take]
            )
            lines.append(
                f"  {state:6s} {label:13s}: {counts['opening']} / {counts['sideways']} / "
                f"{counts['closing']} / {counts['fixed']}"
            )
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", required=True, type=Path)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--policy", default="aograsp")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--scenes", help="comma-separated scene names (default: the whole suite)")
    args = parser.parse_args(argv)

    from aograsp_drake.scenario import load_scenario

    rows = suite_rows(parser, args.suite, args.scenes)
    states = {row["name"]: row["state"] for row in rows}

    def scene_row(name: str) -> dict:
        scenario = load_scenario(args.suite / f"{name}.yaml", [f"policy.name={args.policy}", *args.set])
        return dict(policy=args.policy, state=states[name], cosines=opening_cosines(scenario))

    names = [row["name"] for row in rows]
    done = run_scene_rows(args.out, names, scene_row)
    print(summarize([done[n] for n in names if n in done]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
