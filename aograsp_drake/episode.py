"""Build, simulate and summarise one scenario episode."""

import collections
import math
import time

import numpy as np
from pydrake.common import RandomGenerator
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.plant_assembly import OBJECT, PANDA
from aograsp_drake.robot_models import PANDA_FLANGE_LINK
from aograsp_drake.scenario import Scenario, episode_time_limit
from aograsp_drake.scoring import score_attempts
from aograsp_drake.station import resolve_scenario_object
from aograsp_drake.vocabulary import Outcome


def MakeEpisodeSimulator(scenario: Scenario, diagram) -> Simulator:
    """A Simulator for an episode diagram with the scenario's simulator settings and its
    random seed applied (not yet initialized)."""
    simulator = Simulator(diagram)
    ApplySimulatorConfig(scenario.simulator_config, simulator)
    # SetRandomContext draws only declared random quantities; the scenario's defaults stay.
    diagram.SetRandomContext(simulator.get_mutable_context(), RandomGenerator(scenario.random_seed))
    return simulator


def run_episode(
    scenario: Scenario,
    meshcat: Meshcat | None = None,
    record: bool = False,
    fixed_proposals: list | None = None,
) -> dict:
    """Simulates up to `episode_time_limit(scenario)` seconds (the planner ends the episode
    when it is done) and returns the summary fields. `fixed_proposals`: see MakeEpisodeDiagram."""
    start = time.perf_counter()
    object_files = resolve_scenario_object(scenario)
    diagram = MakeEpisodeDiagram(scenario, meshcat=meshcat, fixed_proposals=fixed_proposals)
    simulator = MakeEpisodeSimulator(scenario, diagram)
    context = simulator.get_mutable_context()
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
    plant_context = plant.GetMyContextFromRoot(context)
    flange = plant.GetFrameByName(PANDA_FLANGE_LINK, plant.GetModelInstanceByName(PANDA))
    p_WF_start = plant.CalcRelativeTransform(plant_context, plant.world_frame(), flange).translation()
    q_object_start = _object_positions(plant, plant_context)
    build_time = time.perf_counter() - start

    if meshcat is not None:
        # Frame the robot and the object from the front-left, slightly above: the box around
        # their bodies' origins, plus a margin for the links' extent and the arm's reach, fits
        # Meshcat's 75 deg vertical field of view (a fixed far camera left them small).
        instances = [plant.GetModelInstanceByName(PANDA)]
        if plant.HasModelInstanceNamed(OBJECT):
            instances.append(plant.GetModelInstanceByName(OBJECT))
        p_WB = np.array(
            [
                plant.EvalBodyPoseInWorld(plant_context, plant.get_body(index)).translation()
                for instance in instances
                for index in plant.GetBodyIndices(instance)
            ]
        )
        target = (p_WB.min(axis=0) + p_WB.max(axis=0)) / 2
        radius = np.linalg.norm(p_WB.max(axis=0) - p_WB.min(axis=0)) / 2 + 0.2
        direction = np.array([1.85, -1.9, 1.15]) / np.linalg.norm([1.85, -1.9, 1.15])
        camera = target + direction * radius / np.tan(np.radians(37.5))
        meshcat.SetCameraPose(camera_in_world=camera, target_in_world=target)
    if meshcat is not None and record:
        meshcat.StartRecording(frames_per_second=32.0, set_visualizations_while_recording=False)
    simulator.Initialize()
    sim_start = time.perf_counter()
    simulator.AdvanceTo(episode_time_limit(scenario))
    wall = time.perf_counter() - sim_start
    if meshcat is not None and record:
        meshcat.StopRecording()
        meshcat.PublishRecording()

    p_WF_end = plant.CalcRelativeTransform(plant_context, plant.world_frame(), flange).translation()
    q_object_end = _object_positions(plant, plant_context)
    outcome = _score(diagram, context, scenario)
    if outcome["outcome"] == Outcome.HOLD_ONLY:
        # How still the arm held: the one figure a hold-only episode has.
        outcome["flange_drift_mm"] = round(1000.0 * float(np.linalg.norm(p_WF_end - p_WF_start)), 4)
    return {
        "object": object_files.name if object_files else "",
        "policy": scenario.policy.name,
        "sim_time": round(float(context.get_time()), 6),
        "wall_time": round(wall, 3),
        "build_time": round(build_time, 3),
        "realtime_factor": round(float(context.get_time()) / max(wall, 1e-9), 3),
        **outcome,
        "object_joint_displacement": [round(float(d), 6) for d in (q_object_end - q_object_start)],
    }


def _score(diagram, context, scenario: Scenario) -> dict:
    """The outcome fields; a diagram without a planner (no object) only holds still."""
    if not diagram.HasSubsystemNamed("planner"):
        return {"outcome": str(Outcome.HOLD_ONLY), "success": False}
    planner = diagram.GetSubsystemByName("planner")
    monitor = diagram.GetSubsystemByName("monitor")
    plan = planner.GetOutputPort("plan").Eval(planner.GetMyContextFromRoot(context))
    record = monitor.GetOutputPort("record").Eval(monitor.GetMyContextFromRoot(context))
    attempts = list(plan.attempts)
    if len(attempts) < plan.attempt:  # the episode ran out of time inside an attempt
        attempts.append((plan.proposal_index, plan.reason))
    joint_types = {part.link: part.joint_type for part in monitor.parts()}
    records = [*record.previous_attempts, record]
    fields = score_attempts(attempts, records, joint_types, scenario.task)
    for entry, attempt_record in zip(fields["attempts"], records):
        if math.isfinite(attempt_record.pad_wedge_angle_deg):
            entry["pad_wedge_angle_deg"] = round(attempt_record.pad_wedge_angle_deg, 1)
    for attempt, travel, along_plan in plan.pull_travels:
        fields["attempts"][attempt - 1].update(
            pull_travel_m=round(travel, 4), pull_along_plan_m=round(along_plan, 4)
        )
    for attempt, f_G in plan.close_forces_G:
        fields["attempts"][attempt - 1]["close_hand_force_G_N"] = [round(f, 2) for f in f_G]
    fields["proposals_skipped"] = len(plan.skipped)
    # Why they were skipped (SkipReason names, counted over all attempts).
    fields["skip_reasons"] = dict(
        sorted(collections.Counter(str(reason) for _, reason in plan.skipped).items())
    )
    fields["guarded_stops"] = plan.guarded_stops
    fields["recentres"] = plan.recentres
    fields["planning_time_s"] = round(plan.planning_time_s, 3)
    fields["phase_reached"] = plan.phase.name.lower()
    return fields


def _object_positions(plant, plant_context) -> np.ndarray:
    if not plant.HasModelInstanceNamed(OBJECT):
        return np.zeros(0)
    return plant.GetPositions(plant_context, plant.GetModelInstanceByName(OBJECT)).copy()
