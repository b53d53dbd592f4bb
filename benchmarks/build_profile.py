"""Where an episode's build time goes (the `build_time` that `python -m aograsp_drake.run` prints).

    python benchmarks/build_profile.py [--scenario scenarios/default.yaml] [--cold] [--json out.json]

Runs `run_episode` for 10 ms of simulated time (the build is all that matters here) with the
build's parts wrapped in timers from outside (nothing in the timed modules is changed):
resolving the object, the Panda conversion (`panda_arm_urdf`, cached after the first run), the
station, the policy scorer (which imports torch on first use and loads the checkpoint), the
rest of the episode diagram, and the remainder of `run_episode` (simulator, context). torch and
trimesh are imported lazily inside the build, so their import times are measured first, each
in a fresh interpreter. `--cold` uses an empty temporary cache (Panda conversion and object
meshes regenerated), as on a fresh clone.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from contextlib import ExitStack
from unittest import mock


def import_seconds(module: str) -> float:
    code = f"import time; t = time.perf_counter(); import {module}; print(time.perf_counter() - t)"
    return float(
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    )


def timed(times: dict, key: str, function):
    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            times[key] = times.get(key, 0.0) + time.perf_counter() - start

    return wrapper


def profile_build(scenario_path: str) -> dict:
    from aograsp_drake import diagram, episode, station
    from aograsp_drake.scenario import load_scenario

    scenario = load_scenario(scenario_path)
    scenario.simulation_duration = 0.01
    times: dict = {}
    targets = {
        "object (resolve_scenario_object)": (episode, "resolve_scenario_object"),
        "Panda conversion (panda_arm_urdf)": (station, "panda_arm_urdf"),
        "station (MakeStation, incl. Panda conversion)": (diagram, "MakeStation"),
        "policy scorer (torch import + checkpoint)": (diagram, "MakePolicyScorer"),
        "episode diagram (MakeEpisodeDiagram, incl. station and scorer)": (episode, "MakeEpisodeDiagram"),
    }
    with ExitStack() as stack:
        for key, (module, name) in targets.items():
            stack.enter_context(mock.patch.object(module, name, timed(times, key, getattr(module, name))))
        summary = episode.run_episode(scenario)
    times["build_time (run_episode's own figure)"] = summary["build_time"]
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="scenarios/default.yaml")
    parser.add_argument(
        "--cold", action="store_true", help="empty cache: regenerate the Panda and the object"
    )
    parser.add_argument("--json", help="also write the numbers here")
    args = parser.parse_args()

    imports = {module: import_seconds(module) for module in ("torch", "trimesh", "aograsp_drake.episode")}
    with ExitStack() as stack:
        if args.cold:
            cache = stack.enter_context(tempfile.TemporaryDirectory())
            stack.enter_context(mock.patch.dict(os.environ, {"AOGRASP_CACHE": cache}))
        start = time.perf_counter()
        import aograsp_drake.episode  # noqa: F401  (imported before the build, as run.py does)

        episode_import = time.perf_counter() - start
        times = profile_build(args.scenario)
    print(f"{args.scenario}, {'cold' if args.cold else 'warm'} cache")
    print("import, fresh interpreter each:")
    for module, seconds in imports.items():
        print(f"  {module:60s} {seconds:6.2f} s")
    print(f"import aograsp_drake.episode here (before the build)       {episode_import:6.2f} s")
    print("build parts (nested: each line includes the ones it names):")
    for key, seconds in times.items():
        print(f"  {key:60s} {seconds:6.2f} s")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"cold": args.cold, "imports_s": imports, "build_s": times}, f, indent=2)


if __name__ == "__main__":
    main()
