"""Scenario YAML: every shipped file loads; malformed ones fail with one line naming the field."""

import copy
import dataclasses
from pathlib import Path

import pytest
from conftest import REPO_ROOT, run_cli

from aograsp_drake.gripper_model import FINGER_ACTUATOR
from aograsp_drake.scenario import Scenario, ScenarioError, dump_scenario, load_scenario

SCENARIO_FILES = sorted((REPO_ROOT / "scenarios").rglob("*.yaml"))


@pytest.mark.parametrize("path", SCENARIO_FILES, ids=lambda p: str(p.relative_to(REPO_ROOT)))
def test_every_scenario_loads(path):
    scenario = load_scenario(path)
    assert isinstance(scenario, Scenario)
    assert scenario.simulation_duration > 0


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "scenario.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    "text, expected",
    [
        ("robot:\n  grip_forc: 3\n", "robot.grip_forc: unknown field"),
        ("gripper:\n  grip_force: strong\n", "gripper.grip_force: expected float, got 'strong'"),
        ("random_seed: 1.5\n", "random_seed: expected int, got 1.5"),
        ("random_seed: -1\n", "random_seed: must be within [0, 2**32), got -1"),
        ("cameras:\n  camera0:\n    width: ten\n", "cameras.camera0.width: expected int"),
        ("cameras:\n  camera0:\n    bogus: 1\n", "cameras.camera0.bogus: unknown field"),
        (
            "cameras:\n  camera0:\n    width: 0\n",
            "cameras.camera0: Invalid camera configuration: Width (0) should be positive",
        ),
        ("robot:\n  initial_positions: [0, 1]\n", "robot.initial_positions: the Panda has 7 joints"),
        ("object:\n  model_file: nowhere.urdf\n", "object.model_file: file not found"),
        ("policy:\n  name: magic\n", "policy.name: unknown policy"),
        ("proposals:\n  max_alternatives: -1\n", "proposals.max_alternatives: must be >= 0"),
        (
            "proposals:\n  alternative_quality_ratio: 2.0\n",
            "proposals.alternative_quality_ratio: must be within",
        ),
        (
            "proposals:\n  orientation:\n    approach_tilts_deg: [0, 45, 90]\n",
            "proposals.orientation.approach_tilts_deg: must have as many entries as approach_tilt_priors",
        ),
        ("proposals:\n  top_k: 0\n", "proposals.top_k: must be > 0, got 0"),
        ("proposals:\n  ranking: best\n", "proposals.ranking: must be one of score_x_quality, score"),
        ("proposals:\n  min_quality: 1.5\n", "proposals.min_quality: must be within [0, 1]"),
        ("planner:\n  max_attempts: 0\n", "planner.max_attempts: must be >= 1"),
        ("planner:\n  retry_pull_force_scale: -2\n", "planner.retry_pull_force_scale: must be > 0"),
        ("planner:\n  stuck_pull_force_scale: 0.5\n", "planner.stuck_pull_force_scale: must be >= 1"),
        ("planner:\n  pull_speed: 0\n", "planner.pull_speed: must be > 0, got 0.0"),
        ("planner:\n  probe_min_alignment: 2\n", "planner.probe_min_alignment: must be within [-1, 1]"),
        ("controller:\n  min_damping_G: [1, 2]\n", "controller.min_damping_G: must be 6 values >= 0"),
        ("controller:\n  posture_kd: -4\n", "controller.posture_kd: must be >= 0"),
        ("robot: [1, 2\n", "not valid YAML"),
    ],
)
def test_malformed_scenario_names_the_problem(tmp_path, text, expected):
    with pytest.raises(ScenarioError) as error:
        load_scenario(_write(tmp_path, text))
    message = str(error.value)
    assert expected in message
    assert "\n" not in message


@pytest.mark.parametrize("section", ["proposals", "proposals.orientation", "planner", "controller"])
def test_every_numeric_setting_is_range_checked(section):
    """A new proposals, orientation, planner or controller setting gets a range check: each
    number set to -2 (outside every field's range but the signed grasp_depth's) is named by the
    section's problems, as the loader asks them after setting fields; the defaults have none."""
    settings = Scenario()
    for part in section.split("."):
        settings = getattr(settings, part)
    assert settings.problems() == []
    numeric = [
        f.name
        for f in dataclasses.fields(settings)
        if isinstance(getattr(settings, f.name), (int, float))
        and not isinstance(getattr(settings, f.name), bool)
    ]
    assert numeric
    for name in set(numeric) - {"grasp_depth"}:
        changed = copy.copy(settings)  # not dataclasses.replace: OrientationParams raises on init
        setattr(changed, name, -2)
        assert any(p.startswith(f"{name}: ") for p in changed.problems()), name


@pytest.mark.parametrize("name", ["Safe:abc", "Safe:-3"])
def test_a_procedural_name_needs_a_seed(tmp_path, name):
    """`<Category>:<seed>` with a seed that is not a non-negative integer names the field
    when the object is resolved (before anything is built), not int()'s message."""
    from aograsp_drake.station import resolve_scenario_object

    scenario = load_scenario(_write(tmp_path, f"object:\n  name: '{name}'\n"))
    with pytest.raises(ScenarioError, match="the seed after the colon must be a non-negative integer"):
        resolve_scenario_object(scenario)


def test_missing_file(tmp_path):
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load_scenario(tmp_path / "absent.yaml")


def test_overrides_are_typed(tmp_path):
    path = _write(tmp_path, "random_seed: 1\n")
    scenario = load_scenario(path, ["random_seed=3", "object.name=drawer", "cameras.camera0.width=320"])
    assert scenario.random_seed == 3
    assert scenario.object.name == "drawer"
    assert scenario.cameras["camera0"].width == 320
    with pytest.raises(ScenarioError, match="gripper.grip_force: expected float"):
        load_scenario(path, ["gripper.grip_force=abc"])
    with pytest.raises(ScenarioError, match="unknown field 'nope'"):
        load_scenario(path, ["robot.nope=1"])
    with pytest.raises(ScenarioError, match="expected KEY=VALUE"):
        load_scenario(path, ["random_seed"])


def test_dump_round_trips(tmp_path):
    scenario = load_scenario(_write(tmp_path, "random_seed: 7\nobject:\n  name: drawer\n"))
    again = load_scenario(_write(tmp_path, dump_scenario(scenario)))
    assert again.random_seed == 7 and again.object.name == "drawer"
    assert again.cameras["camera0"].width == scenario.cameras["camera0"].width


@pytest.mark.parametrize(
    "text, expected",
    [
        ("robot:\n  grip_forc: 3\n", "robot.grip_forc: unknown field"),
        ("random_seed: x\n", "random_seed: expected int"),
    ],
)
def test_cli_reports_one_line_without_traceback(tmp_path, text, expected):
    result = run_cli("aograsp_drake.run", str(_write(tmp_path, text)))
    assert result.returncode == 2
    assert expected in result.stderr
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_cli_missing_file():
    result = run_cli("aograsp_drake.run", "no/such/scenario.yaml")
    assert result.returncode == 2
    assert "scenario file not found" in result.stderr
    assert "Traceback" not in result.stderr


BUILD_FILES = sorted((REPO_ROOT / "scenarios").glob("*.yaml")) + sorted(
    (REPO_ROOT / "scenarios" / "realworld").glob("*_0.yaml")
)


@pytest.mark.parametrize("path", BUILD_FILES, ids=lambda p: str(p.relative_to(REPO_ROOT)))
def test_scenario_builds_its_whole_episode(path):
    """Hand-written scenarios and the first scene of each suite cell build into the episode
    they describe: with an object, perception, the policy, the planner, the controller and the
    monitor; without one, the hold controller alone."""
    from aograsp_drake.diagram import MakeEpisodeDiagram

    scenario = load_scenario(path)
    diagram = MakeEpisodeDiagram(scenario)
    diagram.CreateDefaultContext()
    episode_systems = ("segmented_cloud_extractor", "grasp_proposer", "planner", "osc", "monitor")
    if scenario.object.name or scenario.object.model_file:
        assert all(diagram.HasSubsystemNamed(name) for name in episode_systems)
        assert not diagram.HasSubsystemNamed("hold_controller")
    else:
        assert diagram.HasSubsystemNamed("hold_controller")
        assert not any(diagram.HasSubsystemNamed(name) for name in episode_systems)


def test_hold_still_is_an_explicit_option():
    from aograsp_drake.diagram import MakeEpisodeDiagram

    diagram = MakeEpisodeDiagram(Scenario(), hold_still=True)
    assert diagram.HasSubsystemNamed("hold_controller") and not diagram.HasSubsystemNamed("planner")


def test_planner_controller_and_proposal_settings_reach_their_systems(tmp_path):
    from aograsp_drake.diagram import MakeEpisodeDiagram

    overrides = [
        "planner.pregrasp_standoff=0.15",
        "planner.actuation_duration=2.5",
        "controller.posture_kp=12.0",
        "controller.min_damping_G=[2, 2, 2, 20, 20, 20]",
        "proposals.top_k=4",
        "proposals.ranking=score",
        "proposals.orientation.grasp_depth=0.01",
        "proposals.orientation.approach_tilts_deg=[0, 60]",
        "gripper.grip_force=80",
        "policy.name=rigid",
    ]
    scenario = load_scenario(_write(tmp_path, "random_seed: 1\n"), overrides)
    diagram = MakeEpisodeDiagram(scenario)
    planner, osc, proposer = (diagram.GetSubsystemByName(n) for n in ("planner", "osc", "grasp_proposer"))
    assert planner.params().pregrasp_standoff == 0.15 and planner.params().actuation_duration == 2.5
    assert osc.params().posture_kp == 12.0 and osc.params().min_damping_G == [2, 2, 2, 20, 20, 20]
    assert proposer.params().top_k == 4 and proposer.params().ranking == "score"
    assert proposer.params().orientation.grasp_depth == 0.01
    assert proposer.params().orientation.approach_tilts_deg == [0, 60]
    plant = diagram.GetSubsystemByName("station").GetSubsystemByName("plant")
    actuator = plant.GetJointActuatorByName(FINGER_ACTUATOR)
    assert actuator.effort_limit() == 2 * 80.0
    with pytest.raises(
        ScenarioError, match="planner.pregrasp_standof: unknown field|unknown field 'pregrasp_standof'"
    ):
        load_scenario(_write(tmp_path, "random_seed: 1\n"), ["planner.pregrasp_standof=0.1"])


def test_bring_your_own_model_paths_are_relative_to_the_scenario(tmp_path):
    import json

    from aograsp_drake.station import resolve_scenario_object

    (tmp_path / "box.sdf").write_text(
        '<?xml version="1.0"?><sdf version="1.9"><model name="box"><link name="base">'
        "<collision name='c'><geometry><box><size>0.3 0.3 0.3</size></box></geometry></collision>"
        "</link></model></sdf>"
    )
    (tmp_path / "box.json").write_text(
        json.dumps({"joints": [], "parts": [], "bbox": {"min": [0, 0, 0], "max": [0.3, 0.3, 0.3]}})
    )
    scenario = load_scenario(_write(tmp_path, "object:\n  model_file: box.sdf\n  metadata_file: box.json\n"))
    assert scenario.object.model_file == str((tmp_path / "box.sdf").resolve())
    model = resolve_scenario_object(scenario)
    assert model.model_path == (tmp_path / "box.sdf").resolve()
    assert model.metadata["bbox"]["max"] == [0.3, 0.3, 0.3]
    (tmp_path / "box.json").write_text(json.dumps({"joints": []}))
    with pytest.raises(ValueError, match="metadata lacks"):
        resolve_scenario_object(load_scenario(tmp_path / "scenario.yaml"))
