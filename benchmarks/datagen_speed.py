"""Labelling speed of the floating-gripper protocol: grasp trials per second per worker.

    .venv/bin/python benchmarks/datagen_speed.py [--object NAME] [--trials 200] [--workers 2] [--json out.json]

Grasps are drawn as a dataset generator might, at random points of the object's visual
surface: 50 % approaching along the inward normal (random roll, the TCP 1 cm inside to 3 cm
outside the surface), 25 % pinching across the surface (closing along the normal, approach in
its plane, as on a panel's edge), and 25 % near the metadata handles (jittered centre, roll);
half in the closed state, half in an open one (every joint at 40 % of its range); labs and
grasps are made before the clock starts. Prints the outcome mix, trials/s
counting the cheap rejects (spawn collision, nothing between the fingers) and counting only
simulated trials, the time per phase, and the speed-up of `--workers` processes (spawned) over
one. Issue 6's target: >= 25 trials/s/worker counting rejects.
"""

import argparse
import collections
import json
import multiprocessing
import os
import time

import numpy as np
import trimesh
from pydrake.geometry import Mesh, Role
from pydrake.math import RigidTransform, RotationMatrix

from aograsp_drake.floating_gripper import FloatingGripperLab
from aograsp_drake.grasping.handles import handle_grasp, joint_motion, rotation_about_axis
from aograsp_drake.objects import resolve_object
from aograsp_drake.vocabulary import TRIAL_OUTCOMES, Outcome

# Shares of the grasp mix: approach along the inward normal, pinch across the surface (closing
# axis along the normal, as on a panel's edge), near a handle.
MIX = {"normal": 0.5, "pinch": 0.25, "handle": 0.25}
OPEN_FRACTION = 0.4  # of each joint's range, for the open state


def object_surface_W(lab: FloatingGripperLab) -> trimesh.Trimesh:
    """The object's visual meshes in W at the lab's joint positions."""
    plant, inspector = lab.plant, lab.scene_graph.model_inspector()
    context = plant.GetMyContextFromRoot(lab.diagram.CreateDefaultContext())
    instance = plant.GetModelInstanceByName("object")
    meshes = []
    for index in plant.GetBodyIndices(instance):
        body = plant.get_body(index)
        X_WB = plant.EvalBodyPoseInWorld(context, body)
        frame_id = plant.GetBodyFrameIdOrThrow(index)
        for gid in inspector.GetGeometries(frame_id, Role.kIllustration):
            shape = inspector.GetShape(gid)
            if not isinstance(shape, Mesh) or not shape.source().is_path():
                continue
            mesh = trimesh.load(str(shape.source().path()), force="mesh")
            mesh.apply_scale(shape.scale3())
            mesh.apply_transform((X_WB @ inspector.GetPoseInFrame(gid)).GetAsMatrix4())
            meshes.append(mesh)
    return trimesh.util.concatenate(meshes)


def _frame_from_approach(z_G: np.ndarray, roll: float) -> RotationMatrix:
    z_G = z_G / np.linalg.norm(z_G)
    helper = np.array([0.0, 0.0, 1.0]) if abs(z_G[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x0 = np.cross(helper, z_G)
    x0 /= np.linalg.norm(x0)
    y0 = np.cross(z_G, x0)
    x_G = np.cos(roll) * x0 + np.sin(roll) * y0
    return RotationMatrix(np.column_stack([x_G, np.cross(z_G, x_G), z_G]))


def sample_grasps(lab: FloatingGripperLab, count: int, rng: np.random.Generator, open_motions: dict) -> list:
    """`count` grasps X_OG: mostly on the surface, some near handles (see the module doc)."""
    surface = object_surface_W(lab)
    handles = [(part, h) for part in lab.metadata["parts"] for h in part["handles"]]
    num_pinch = int(round(MIX["pinch"] * count))
    num_normal = count - num_pinch - (int(round(MIX["handle"] * count)) if handles else 0)
    points, faces = trimesh.sample.sample_surface(
        surface, num_normal + num_pinch, seed=int(rng.integers(2**31))
    )
    normals = surface.face_normals[faces]
    grasps = []
    for k, (p, n) in enumerate(zip(points, normals)):
        if k < num_normal:
            # Approach into the surface; the TCP 1 cm inside to 3 cm outside it.
            R = _frame_from_approach(-n, rng.uniform(0, 2 * np.pi))
            grasps.append(RigidTransform(R, p + n * rng.uniform(-0.01, 0.03)).GetAsMatrix4())
        else:
            # Fingers closing along the normal, approach in the surface's plane, TCP 1 cm in.
            R_aligned = _frame_from_approach(-n, 0.0)
            R = R_aligned @ RotationMatrix.MakeYRotation(np.pi / 2) @ RotationMatrix.MakeZRotation(np.pi / 2)
            R = RotationMatrix(rotation_about_axis(n, rng.uniform(0, 2 * np.pi))) @ R
            grasps.append(RigidTransform(R, p - 0.01 * n).GetAsMatrix4())
    for _ in range(count - num_normal - num_pinch):
        part, handle = handles[rng.integers(len(handles))]
        X_OG = RigidTransform(handle_grasp(handle, open_motions.get(part["joint"])))
        along = X_OG.rotation().col(0) * rng.uniform(-0.5, 0.5) * handle["length"]
        jitter = RigidTransform(RotationMatrix.MakeZRotation(rng.normal(0, 0.5)), rng.normal(0, 0.01, 3))
        grasps.append(
            (
                RigidTransform(X_OG.translation() + along) @ RigidTransform(X_OG.rotation()) @ jitter
            ).GetAsMatrix4()
        )
    order = rng.permutation(len(grasps))
    return [grasps[i] for i in order]


def _state_joint_positions(metadata: dict, opened: bool) -> dict:
    return {j["name"]: (OPEN_FRACTION * j["upper"] if opened else 0.0) for j in metadata["joints"]}


def run_worker(args: tuple) -> dict:
    """Labels `trials` grasps (half per object state); returns per-trial records
    (outcome, wall s, simulated s, phase wall times, CPU s) and the trial loop's clocks."""
    object_name, trials, seed = args
    files = resolve_object(object_name)
    rng = np.random.default_rng(seed)
    tic = time.perf_counter()
    work = []
    for opened in (False, True):
        joint_positions = _state_joint_positions(files.metadata, opened)
        lab = FloatingGripperLab(files, joint_positions)
        motions = {j["name"]: joint_motion(j, joint_positions[j["name"]]) for j in files.metadata["joints"]}
        work.append((lab, sample_grasps(lab, trials // 2, rng, motions)))
    setup_time = time.perf_counter() - tic

    records = []
    start_clock, tic, cpu_tic = time.time(), time.perf_counter(), time.process_time()
    for lab, grasps in work:
        for X_OG in grasps:
            cpu = time.process_time()
            result = lab.run_trial(X_OG)
            cpu = time.process_time() - cpu
            records.append(
                (result.outcome, result.wall_time, result.sim_time, dict(result.phase_wall_times), cpu)
            )
    return dict(
        records=records,
        setup_time=setup_time,
        loop_wall=time.perf_counter() - tic,
        loop_cpu=time.process_time() - cpu_tic,
        start=start_clock,
        end=time.time(),
    )


def is_reject(record) -> bool:
    """Trials decided before any simulation: spawn collision or nothing between the fingers."""
    outcome, _, sim_time, _, _ = record
    return outcome == Outcome.COLLISION or sim_time == 0.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--object", default="cabinet_cylindrical_hinge_left")
    parser.add_argument("--trials", type=int, default=200, help="per worker (half closed, half open)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", help="also write the numbers here (the trial benchmark's)")
    args = parser.parse_args()
    resolve_object(args.object)  # Generate once before the workers race for the cache.

    single = run_worker((args.object, args.trials, args.seed))
    records = single["records"]
    counts = collections.Counter(r[0] for r in records)
    rejects = [r for r in records if is_reject(r)]
    simulated = [r for r in records if not is_reject(r)]
    total_wall = sum(r[1] for r in records)
    sim_wall = sum(r[1] for r in simulated)
    total_cpu = sum(r[4] for r in records)
    sim_cpu = sum(r[4] for r in simulated)

    print(f"object {args.object}, {len(records)} trials (closed + open state), 1 worker")
    print(
        "load average (1, 5, 15 min): "
        + ", ".join(f"{x:.1f}" for x in os.getloadavg())
        + f" on {os.cpu_count()} CPUs"
    )
    print("\n| outcome | trials |\n|---|---|")
    for outcome in TRIAL_OUTCOMES:
        print(f"| {outcome} | {counts.get(outcome, 0)} |")
    # Wall time is what a run gets; CPU time of this process shows the cost on a busy machine.
    print("\n| measure | per wall s | per CPU s |\n|---|---|---|")
    print(
        f"| trials/s/worker, counting rejects ({len(records)}) "
        f"| {len(records) / total_wall:.1f} | {len(records) / total_cpu:.1f} |"
    )
    if simulated:
        print(
            f"| trials/s/worker, simulated only ({len(simulated)}) | {len(simulated) / sim_wall:.1f} |"
            f" {len(simulated) / sim_cpu:.1f} |"
        )
    if rejects:
        reject_wall, reject_cpu = sum(r[1] for r in rejects), sum(r[4] for r in rejects)
        print(
            f"| rejects only ({len(rejects)}) | {len(rejects) / reject_wall:.0f} | {len(rejects) / reject_cpu:.0f} |"
        )
    print(f"\nset-up (2 labs + grasp sampling) {single['setup_time']:.2f} s", end="")
    if simulated:
        print(f"; {np.mean([r[2] for r in simulated]):.2f} simulated s per simulated trial", end="")
    print()

    phase_totals = collections.defaultdict(float)
    phase_counts = collections.Counter()
    for record in records:
        for phase, seconds in record[3].items():
            phase_totals[phase] += seconds
            phase_counts[phase] += 1
    print("\n| phase | trials | mean wall | share of all wall time |\n|---|---|---|---|")
    for phase in ("spawn", "close", "pull"):
        if phase_counts[phase]:
            mean = phase_totals[phase] / phase_counts[phase]
            print(
                f"| {phase} | {phase_counts[phase]} | {mean * 1e3:.2f} ms | {phase_totals[phase] / total_wall:.0%} |"
            )
    slowest = max(phase_totals, key=phase_totals.get)
    print(f"\nslowest phase (total wall time): {slowest}")
    numbers = dict(
        object=args.object,
        trials=len(records),
        outcomes=dict(counts),
        setup_time=single["setup_time"],
        trials_per_s=len(records) / total_wall,
        trials_per_cpu_s=len(records) / total_cpu,
        simulated_trials_per_s=len(simulated) / sim_wall if simulated else None,
        loop_trials_per_s=len(records) / single["loop_wall"],
        phase_wall_totals=dict(phase_totals),
    )

    if args.workers > 1:
        jobs = [(args.object, args.trials, args.seed + 1 + k) for k in range(args.workers)]
        with multiprocessing.get_context("spawn").Pool(args.workers) as pool:
            results = pool.map(run_worker, jobs)
        trials = sum(len(r["records"]) for r in results)
        window = max(r["end"] for r in results) - min(r["start"] for r in results)
        rate = trials / window
        single_rate = len(records) / single["loop_wall"]
        # Per CPU second of each worker: flat when the code scales and only the cores are short.
        cpu_rates = " / ".join(f"{len(r['records']) / r['loop_cpu']:.1f}" for r in results)
        print(
            "\n| workers | trials | trials/s, all workers (wall) | speed-up vs 1 | trials per CPU s, each worker |"
        )
        print("|---|---|---|---|---|")
        print(f"| 1 | {len(records)} | {single_rate:.1f} | 1.00 | {len(records) / single['loop_cpu']:.1f} |")
        print(f"| {args.workers} | {trials} | {rate:.1f} | {rate / single_rate:.2f} | {cpu_rates} |")
        print("load average after: " + ", ".join(f"{x:.1f}" for x in os.getloadavg()))
        numbers.update(
            workers=args.workers,
            parallel_trials=trials,
            parallel_trials_per_s=rate,
            parallel_speedup=rate / single_rate,
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(numbers, f, indent=2)


if __name__ == "__main__":
    main()


# ---- Dataset-generation throughput (aograsp_drake.datagen) -----------------------------------
# Appended after the trial benchmark above and run after it: whole work units (one object state
# -> one shard: grasp sampling, labelling, 20 views rendered and extracted, heatmaps, view-pair
# correspondences, compressed write), in this process, so the numbers are per worker.
# DATAGEN_SPEED_UNITS=0 skips it; DATAGEN_SPEED_UNITS=N runs N states (default 2: one closed,
# one open, of Microwave:0).


def dataset_generation_speed(num_units: int) -> None:
    import tempfile

    from aograsp_drake.datagen.run import plan_units
    from aograsp_drake.datagen.work import run_work_unit

    with tempfile.TemporaryDirectory() as out:
        units = plan_units(
            out, "train", ["Microwave"], 1, num_states=max(num_units, 1), num_views=20, num_trials=300
        )
        units = units[:num_units]
        run_work_unit(dataclasses_replace_views(units[0], 2))  # warm-up: imports, object cache
        tic = time.perf_counter()
        summaries = [run_work_unit(unit) for unit in units]
        wall = time.perf_counter() - tic
    clouds = sum(s["clouds"] for s in summaries)
    trials = sum(s["trials"] for s in summaries)
    trial_time = sum(s["trial_time"] for s in summaries)
    print(
        f"\ndataset generation, 1 worker: {len(units)} states, {clouds} clouds, {trials} trials in {wall:.1f} s"
    )
    print("| measure | value |\n|---|---|")
    print(f"| clouds/min/worker | {60 * clouds / wall:.1f} |")
    print(f"| trials/s/worker (whole unit) | {trials / wall:.1f} |")
    print(f"| share of the unit spent labelling | {trial_time / wall:.0%} |")
    print(f"| s per state (300 trials, 20 views) | {wall / len(units):.1f} |")


def dataclasses_replace_views(unit, num_views: int):
    import dataclasses

    return dataclasses.replace(
        unit,
        out_dir=unit.out_dir + "/warmup",
        num_trials=10,
        views=dataclasses.replace(unit.views, num_views=num_views),
    )


if __name__ == "__main__" and int(os.environ.get("DATAGEN_SPEED_UNITS", "2")) > 0:
    dataset_generation_speed(int(os.environ.get("DATAGEN_SPEED_UNITS", "2")))
