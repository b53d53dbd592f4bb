"""Shared by the per-scene quality benchmarks (`proposal_ceiling.py`, `pull_direction.py`): the
scenes of a suite to run, an episode run until the planner has its proposals, and a JSON-lines
file of one row per scene that a killed run resumes."""

import json
import types
from collections.abc import Callable
from pathlib import Path

from rich.progress import Progress

from aograsp_drake.atomic_io import atomic_write_bytes
from aograsp_drake.eval.realworld import load_suite


def suite_rows(parser, suite: Path, scenes: str | None) -> list[dict]:
    """The suite's rows (name, state, cell, object), or those of the comma-separated `scenes`
    (an unknown name is a usage error naming it)."""
    rows = load_suite(suite)
    if scenes:
        wanted = set(scenes.split(","))
        unknown = sorted(wanted - {row["name"] for row in rows})
        if unknown:
            parser.error(f"--scenes: not in {suite}: {', '.join(unknown)}")
        rows = [row for row in rows if row["name"] in wanted]
    return rows


def run_scene_rows(out: Path, names: list[str], scene_row: Callable[[str], dict]) -> dict[str, dict]:
    """Rows by scene name: those already in `out`, then `scene_row(name)` for each missing one,
    appended to `out` as it finishes. A run killed mid-line leaves a partial last line: that
    scene runs again (the line is dropped before appending after it)."""
    done = {}
    if out.is_file():
        lines = out.read_text().splitlines()
        for line in lines:
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue
            done[row["scene"]] = row
        if len(done) < len(lines):
            atomic_write_bytes(out, "".join(json.dumps(r) + "\n" for r in done.values()).encode())
    with Progress(transient=True) as progress, out.open("a") as file:
        task = progress.add_task("scenes", total=len(names), completed=sum(n in done for n in names))
        for name in names:
            if name in done:
                continue
            row = dict(scene=name, **scene_row(name))
            file.write(json.dumps(row) + "\n")
            file.flush()
            done[name] = row
            progress.advance(task)
    return done


def run_to_proposals(scenario, time_limit: float) -> types.SimpleNamespace:
    """The scenario's episode, simulated until the planner has perceived (or `time_limit` s of
    simulated time): its simulator, context, plant (and context), and the
    proposals as the planner took them (the proposer follows the camera, and the arm moves into
    its view after the perception). `plan()` evaluates the planner's plan now."""
    from aograsp_drake.diagram import MakeEpisodeDiagram
    from aograsp_drake.episode import MakeEpisodeSimulator
    from aograsp_drake.systems.grasp_planner import Phase

    diagram = MakeEpisodeDiagram(scenario)
    simulator = MakeEpisodeSimulator(scenario, diagram)
    context = simulator.get_mutable_context()
    planner = diagram.GetSubsystemByName("planner")
    proposer = diagram.GetSubsystemByName("grasp_proposer")
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")

    def plan():
        return planner.GetOutputPort("plan").Eval(planner.GetMyContextFromRoot(context))

    simulator.Initialize()
    while plan().phase == Phase.PERCEIVE and context.get_time() < time_limit:
        simulator.AdvanceTo(context.get_time() + 0.01)
    return types.SimpleNamespace(
        simulator=simulator,
        context=context,
        plant=plant,
        plant_context=plant.GetMyContextFromRoot(context),
        proposals=proposer.GetOutputPort("grasp_proposals").Eval(proposer.GetMyContextFromRoot(context)),
        plan=plan,
    )
