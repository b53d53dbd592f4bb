"""Contact-simulation speed of the heaviest library object (most collision pieces).

Scene: the object welded to the world; a gripper-like pair of finger boxes on prismatic
rails squeezing its first handle with 40 N each (persistent contact on the grip), and four
loose boxes dropped on its top. Prints the real-time factor (simulated / wall time) of
2 s of SAP simulation at 1 ms and 2 ms steps, with point contact, and the same for the
object alone (its joint limits only) as a baseline.

    .venv/bin/python benchmarks/object_contact_speed.py [--seeds 20] [--duration 2]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from pydrake.geometry import AddContactMaterial, Box, ProximityProperties
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlantConfig
from pydrake.multibody.tree import FixedOffsetFrame, PrismaticJoint, SpatialInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.objects import CATEGORIES, list_named_objects, resolve_object, spec_for
from aograsp_drake.scenes import add_object

FINGER_SIZE = np.array([0.02, 0.02, 0.04])  # Across the pad, closing direction, along.
SQUEEZE_FORCE = 40.0


def heaviest_object(seeds: int) -> tuple[str, int]:
    """(name, number of collision pieces) of the object with the most collision pieces."""
    names = [f"{c}:{s}" for c in CATEGORIES for s in range(seeds)] + list_named_objects()
    counts = {name: sum(len(link.collisions) for link in spec_for(name).links) for name in names}
    name = max(counts, key=counts.get)
    return name, counts[name]


def add_box_body(plant, instance, name, size, mass, rgba, X_BG=RigidTransform()):
    body = plant.AddRigidBody(name, instance, SpatialInertia.SolidBoxWithMass(mass, *size))
    properties = ProximityProperties()
    AddContactMaterial(friction=CoulombFriction(0.8, 0.7), properties=properties)
    plant.RegisterCollisionGeometry(body, X_BG, Box(*size), f"{name}_collision", properties)
    plant.RegisterVisualGeometry(body, X_BG, Box(*size), f"{name}_visual", rgba)
    return body


def build(name, time_step, with_contacts=True):
    files = resolve_object(name)
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlant(
        MultibodyPlantConfig(
            time_step=time_step, discrete_contact_approximation="sap", contact_model="point"
        ),
        builder,
    )
    add_object(plant, files)
    if not with_contacts:
        plant.Finalize()
        return plant, builder.Build()
    handle = next(h for part in files.metadata["parts"] for h in part["handles"])
    n, u = np.array(handle["normal"]), np.array(handle["grasp_axis"])
    w = np.cross(n, u)  # Closing direction of the fingers.
    R_WF = np.column_stack([u, w, n])  # Finger box axes: along the grip, closing, out.
    centre = np.array(handle["center"])
    half_gap = handle["width"] / 2 + FINGER_SIZE[1] / 2 + 0.004
    instance = plant.AddModelInstance("benchmark")
    for side, sign in (("left", 1.0), ("right", -1.0)):
        # Each finger slides on a rail fixed in the world along the closing direction w
        # (the rail frame's y axis).
        rail = plant.AddFrame(
            FixedOffsetFrame(
                f"finger_{side}_rail_frame",
                plant.world_frame(),
                RigidTransform(RotationMatrix(R_WF), centre + sign * half_gap * w),
            )
        )
        finger = add_box_body(
            plant, instance, f"finger_{side}", FINGER_SIZE, 0.1, np.array([0.2, 0.2, 0.2, 1.0])
        )
        plant.AddJoint(
            PrismaticJoint(f"finger_{side}_rail", rail, finger.body_frame(), [0, 1, 0], -0.05, 0.05, 5.0)
        )
    top = files.metadata["bbox"]["max"][2]
    for k in range(4):
        body = add_box_body(
            plant, instance, f"loose_{k}", [0.06, 0.05, 0.04], 0.3, np.array([0.8, 0.3, 0.2, 1.0])
        )
        plant.SetDefaultFloatingBaseBodyPose(
            body, RigidTransform([-0.08 + 0.06 * k, 0.03 * k, top + 0.05 + 0.05 * k])
        )
    plant.Finalize()
    diagram = builder.Build()
    return plant, diagram


def run(name, time_step, duration, with_contacts=True):
    plant, diagram = build(name, time_step, with_contacts)
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    effort = np.zeros(plant.num_velocities())
    for side, sign in (("left", -1.0), ("right", 1.0)) if with_contacts else ():
        effort[plant.GetJointByName(f"finger_{side}_rail").velocity_start()] = sign * SQUEEZE_FORCE
    plant.get_applied_generalized_force_input_port().FixValue(plant_context, effort)
    simulator.Initialize()
    start, start_cpu = time.perf_counter(), time.process_time()
    simulator.AdvanceTo(duration)
    wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    contacts = plant.get_contact_results_output_port().Eval(plant_context)
    return duration / wall, duration / cpu, contacts.num_point_pair_contacts()


def main():
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--duration", type=float, default=2.0)
    args = parser.parse_args()
    name, pieces = heaviest_object(args.seeds)
    print(f"heaviest object: {name} ({pieces} collision pieces)")
    for time_step in (1e-3, 2e-3):
        rtf, rtf_cpu, contacts = run(name, time_step, args.duration)
        # The CPU-time factor is what an unloaded core gives on a shared machine.
        print(
            f"time_step={time_step * 1e3:.0f} ms: real-time factor {rtf:.2f} "
            f"(by CPU time {rtf_cpu:.2f}; {contacts} point contacts at the end)"
        )
        _, alone, _ = run(name, time_step, args.duration, with_contacts=False)
        print(f"  the object alone (no contact): real-time factor by CPU time {alone:.2f}")


if __name__ == "__main__":
    main()
