"""Issue 19: no input error becomes a result, no worker outlives its parent, every bad input gets
one line. One test (or a few) per numbered defect of the issue; each names its item."""

from pathlib import Path

import pytest

from aograsp_drake.scenario import ScenarioError, load_scenario


def _write(tmp_path: Path, text: str, name: str = "scenario.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _one_line_error(capsys, returncode: int) -> str:
    """The CLI's stderr, checked to be exactly one `error:` line with exit status 2."""
    err = capsys.readouterr().err
    assert returncode == 2, err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("error: ")
    return err


# ---- 5: scenario values checked when loaded ------------------------------------------------


@pytest.mark.parametrize(
    "text, overrides, expected",
    [
        (
            "object:\n  pose:\n    translation: [.nan, 0, 0.35]\n",
            [],
            "object.pose.translation: must be finite",
        ),
        (
            "object:\n  name: drawer\n  joint_positions: {drawer_0_slide: .nan}\n",
            [],
            "object.joint_positions.drawer_0_slide: must be finite",
        ),
        ("{}\n", ["robot.initial_positions=[.nan,0,0,0,0,0,0]"], "robot.initial_positions: must be finite"),
        ("{}\n", ["task.actuation_duration=.inf"], "task.actuation_duration: must be finite"),
        ("object:\n  metadata_file: m.json\n", [], "given without object.model_file"),
    ],
)
def test_item5_non_finite_and_unpaired_values_fail_at_load(tmp_path, text, overrides, expected):
    (tmp_path / "m.json").write_text("{}")
    with pytest.raises(ScenarioError) as error:
        load_scenario(_write(tmp_path, text), overrides)
    assert expected in str(error.value) and "\n" not in str(error.value)


def test_item5_a_urdf_without_a_base_root_link_fails_at_load(tmp_path):
    # Without metadata_file the loader derives metadata from the URDF; the weld to `base` then
    # failed inside Drake (`GetFrameByName(): no Frame named 'base'`).
    (tmp_path / "thing.urdf").write_text(
        '<?xml version="1.0"?><robot name="r"><link name="body"><collision><geometry>'
        '<box size="0.3 0.3 0.3"/></geometry></collision></link></robot>'
    )
    with pytest.raises(ScenarioError, match="root link is 'body'"):
        load_scenario(_write(tmp_path, "object:\n  model_file: thing.urdf\n"))


@pytest.mark.parametrize(
    "args, expected",
    [
        (["--duration", "-1"], "simulation_duration: must be a positive number, got -1.0"),
        (["--duration", "nan"], "simulation_duration: must be a positive number, got nan"),
        (["--set", "object.joint_positions={door_0_hinge: 0.5}"], "has no joint 'door_0_hinge'"),
    ],
)
def test_item5_run_refuses_bad_values_before_the_simulation(tmp_path, capsys, monkeypatch, args, expected):
    import aograsp_drake.diagram
    from aograsp_drake import run

    def no_diagram(*_, **__):
        raise AssertionError("the episode was built despite an invalid scenario")

    monkeypatch.setattr(aograsp_drake.diagram, "MakeEpisodeDiagram", no_diagram)
    monkeypatch.setattr("aograsp_drake.episode.MakeEpisodeDiagram", no_diagram)
    path = _write(tmp_path, "object:\n  name: Box:100000\n")
    err = _one_line_error(capsys, run.main([str(path), *args]))
    assert expected in err


# ---- 6: output paths checked before the work ------------------------------------------------


def test_item6_run_checks_the_html_path_before_the_episode(tmp_path, capsys, monkeypatch):
    from aograsp_drake import run

    def no_episode(*_, **__):
        raise AssertionError("the episode ran although its replay could not be written")

    monkeypatch.setattr("aograsp_drake.episode.run_episode", no_episode)
    (tmp_path / "a_file").write_text("")  # as root, a folder under a file is the unwritable path
    path = _write(tmp_path, "{}\n")
    err = _one_line_error(capsys, run.main([str(path), "--html", str(tmp_path / "a_file" / "r.html")]))
    assert "--html" in err and "is a file, not a folder" in err


# ---- 9: messages that name the problem ------------------------------------------------------


def test_item9_an_empty_scenario_file_says_it_is_empty(tmp_path):
    with pytest.raises(ScenarioError) as error:
        load_scenario(_write(tmp_path, "# only a comment\n"))
    assert "the file is empty" in str(error.value) and "NoneType" not in str(error.value)


def test_item9_a_mapping_override_of_a_dict_field_is_accepted(tmp_path):
    path = _write(tmp_path, "object:\n  name: drawer\n")
    scenario = load_scenario(path, ["object.joint_positions={drawer_0_slide: 0.1, other: 0.2}"])
    assert scenario.object.joint_positions == {"drawer_0_slide": 0.1, "other": 0.2}
    scenario = load_scenario(path, ["robot.initial_positions=[0, 0, 0, -1.5, 0, 1.5, 0.7]"])
    assert scenario.robot.initial_positions[3] == -1.5
