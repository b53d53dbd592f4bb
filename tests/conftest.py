import os
import sys
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True, scope="session")
def _isolated_cache(tmp_path_factory):
    """Generated files (converted meshes, objects) go to a per-run cache unless one is given."""
    if "AOGRASP_CACHE" not in os.environ:
        os.environ["AOGRASP_CACHE"] = str(tmp_path_factory.mktemp("aograsp_cache"))
    yield


@pytest.fixture
def repo_root() -> Path:
    return REPO_ROOT


def run_cli(module: str, *args: str, timeout: float = 300.0):
    """Runs `python -m module args` and returns the CompletedProcess (text)."""
    import subprocess

    return subprocess.run(
        [sys.executable, "-m", module, *args], capture_output=True, text=True, timeout=timeout, cwd=REPO_ROOT
    )


@pytest.fixture(scope="module")
def single_torch_thread():
    """One intra-op thread while a module's tests run: on a shared 2-core machine every
    parallel op waits for a descheduled second thread, which makes the tests several times slower."""
    import torch

    previous = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(previous)


def own_object_scenario(tmp_path: Path, name: str, sdf: str, metadata: dict):
    """The default Scenario with a test's own object (`sdf` text and its metadata, written to
    tmp_path) standing on the floor at the origin: no support block."""
    import json

    from aograsp_drake.scenario import Scenario, make_transform

    (tmp_path / f"{name}.sdf").write_text(sdf)
    (tmp_path / f"{name}.json").write_text(json.dumps(metadata))
    scenario = Scenario()
    scenario.object.name = ""
    scenario.object.model_file = str(tmp_path / f"{name}.sdf")
    scenario.object.metadata_file = str(tmp_path / f"{name}.json")
    scenario.object.pose = make_transform([0.0, 0.0, 0.0])
    return scenario


def library_object_scenario(object_name: str, joint_positions=None):
    """The default Scenario with a library object in `joint_positions` (closed otherwise) and the
    Panda 0.70 m in front of it, facing it (the suites' set-up)."""
    from aograsp_drake.objects import resolve_object
    from aograsp_drake.scenario import Scenario, make_transform
    from aograsp_drake.scene_suite import ROBOT_STANDOFF

    scenario = Scenario()
    scenario.object.name = object_name
    scenario.object.joint_positions = dict(joint_positions or {})
    front = resolve_object(object_name).metadata["bbox"]["max"][0]
    scenario.robot.base_pose = make_transform([front + ROBOT_STANDOFF, 0.0, 0.0], rpy_deg=[0.0, 0.0, 180.0])
    return scenario


def one_scene_suite(tmp_path: Path, name: str, suite: str = "procedural_val") -> Path:
    """A suite folder holding one scene of a committed suite (its YAML and suite.csv row)."""
    source = REPO_ROOT / "scenarios" / suite
    rows = (source / "suite.csv").read_text().splitlines()
    (row,) = [r for r in rows[1:] if r.split(",")[0] == name]
    folder = tmp_path / "suite"
    folder.mkdir()
    (folder / "suite.csv").write_text(f"{rows[0]}\n{row}\n")
    (folder / f"{name}.yaml").write_text((source / f"{name}.yaml").read_text())
    return folder
