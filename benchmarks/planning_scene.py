"""The planning scene of a rendered view: voxels, checker boxes, set-up and check speed, and one
planned path from the start posture to a posture reaching towards the object.

    python benchmarks/planning_scene.py [scenario.yaml] [--set object.name=drawer ...]
"""

import argparse
import time

import numpy as np

from aograsp_drake.motion_planning import JointPath, plan_joint_path
from aograsp_drake.planning_world import PlanningWorld
from aograsp_drake.plant_assembly import GRIPPER, PANDA
from aograsp_drake.scenario import load_scenario
from aograsp_drake.station import MakeStation, resolve_scenario_object
from aograsp_drake.systems.obstacle_voxelizer import ObstacleVoxelizer


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("scenario", nargs="?", default="scenarios/default.yaml")
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--voxel-size", type=float, default=0.015)
    parser.add_argument("--occupied-depth", type=float, default=0.05)
    # A posture reaching toward the object: the palm 0.33 m in front of the start's 0.72 m.
    parser.add_argument("--goal", type=float, nargs=7, default=[0.0, 0.2, 0.0, -1.6, 0.0, 1.8, 0.785])
    args = parser.parse_args()
    scenario = load_scenario(args.scenario, args.set)
    object_files = resolve_scenario_object(scenario)
    station = MakeStation(scenario)
    context = station.CreateDefaultContext()
    plant = station.GetSubsystemByName("plant")
    robot_labels = [
        int(i) for name in (PANDA, GRIPPER) for i in plant.GetBodyIndices(plant.GetModelInstanceByName(name))
    ]
    sensor = station.GetSubsystemByName("rgbd_sensor_camera0")
    voxelizer = ObstacleVoxelizer.FromRgbdSensor(
        sensor, robot_labels, voxel_size=args.voxel_size, occupied_depth=args.occupied_depth
    )
    vctx = voxelizer.CreateDefaultContext()
    for port, name in (("depth_image", "depth_image"), ("label_image", "label_image")):
        voxelizer.GetInputPort(port).FixValue(vctx, station.GetOutputPort(f"camera0.{name}").Eval(context))
    voxelizer.GetInputPort("camera_pose").FixValue(
        vctx, station.GetOutputPort("camera0.body_pose_in_world").Eval(context)
    )
    t = time.perf_counter()
    voxels_W = voxelizer.GetOutputPort("voxels_W").Eval(vctx)
    t_voxels = time.perf_counter() - t
    world = PlanningWorld(scenario, object_files)
    t = time.perf_counter()
    world.set_obstacle_voxels(voxels_W, args.voxel_size)
    t_set = time.perf_counter() - t
    rng = np.random.default_rng(0)
    qs = rng.uniform(world.q_lower, world.q_upper, size=(500, 7))
    t = time.perf_counter()
    free = [world.config_free(q) for q in qs]
    rate = len(qs) / (time.perf_counter() - t)
    t = time.perf_counter()
    world.configs_free(qs)
    rate_batched = len(qs) / (time.perf_counter() - t)
    print(
        f"voxels {world.num_voxels} ({t_voxels * 1e3:.0f} ms) -> {world.num_boxes} boxes, set {t_set * 1e3:.0f} ms; "
        f"config checks {rate:.0f}/s serial, {rate_batched:.0f}/s batched; random free {np.mean(free):.2f}"
    )
    q_start = np.asarray(scenario.robot.initial_positions)
    q_reach = np.array(args.goal)
    print("start free", world.config_free(q_start), "goal free", world.config_free(q_reach))
    for seed in range(5):
        result = plan_joint_path(world, q_start, q_reach, timeout_s=2.0, seed=seed)
        if isinstance(result, JointPath):
            print(
                f"seed {seed}: {result.method} {len(result.waypoints)} waypoints, "
                f"{result.length():.2f} rad, {result.planning_time_s:.3f} s"
            )
        else:
            print(f"seed {seed}: {result}")


if __name__ == "__main__":
    main()
