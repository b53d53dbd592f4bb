"""Issue 19: no input error becomes a result, no worker outlives its parent, every bad input gets
one line. One test (or a few) per numbered defect of the issue; each names its item."""

from pathlib import Path

import numpy as np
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


# ---- predict: 3, 6, 8, 9, 10 -----------------------------------------------------------------


def _door_cloud(n: int = 5000) -> np.ndarray:
    from aograsp_drake.grasping.synthetic import door_with_bar_handle

    return door_with_bar_handle(np.random.default_rng(1), n_points=n).points_C


def _predict(*args: str) -> int:
    from aograsp_drake import predict

    return predict.main(["--policy", "rigid", *args])


def test_item3_non_finite_rows_keep_their_place_with_nan_scores(tmp_path, capsys):
    points = _door_cloud(5000)
    rng = np.random.default_rng(0)
    bad = np.sort(rng.choice(len(points), 101, replace=False))
    points[bad[::2], rng.integers(0, 3, len(bad[::2]))] = np.nan
    points[bad[1::2], 2] = np.inf
    np.save(tmp_path / "cloud.npy", points)
    assert _predict(str(tmp_path / "cloud.npy"), "--out", str(tmp_path / "r.npz")) == 0
    assert "101 non-finite rows scored NaN" in capsys.readouterr().out
    with np.load(tmp_path / "r.npz") as result:
        assert result["scores"].shape == (5000,) and result["points"].shape == (5000, 3)
        np.testing.assert_array_equal(np.flatnonzero(np.isnan(result["scores"])), bad)
        np.testing.assert_array_equal(result["points"], points.astype(np.float32))
        assert len(result["proposal_scores"]) > 0


@pytest.mark.parametrize("flag", ["--out", "--png"])
def test_item6_predict_checks_output_paths_before_scoring(tmp_path, capsys, monkeypatch, flag):
    from aograsp_drake import predict

    def no_scoring(*_, **__):
        raise AssertionError("scored although the result could not be written")

    monkeypatch.setattr(predict, "predict", no_scoring)
    np.save(tmp_path / "cloud.npy", _door_cloud(500))
    (tmp_path / "a_file").write_text("")
    paths = {"--out": str(tmp_path / "r.npz"), "--png": str(tmp_path / "h.png")}
    paths[flag] = str(tmp_path / "a_file" / Path(paths[flag]).name)
    args = [str(tmp_path / "cloud.npy"), *[a for k, v in paths.items() for a in (k, v)]]
    err = _one_line_error(capsys, _predict(*args))
    assert f"{flag} " in err and "is a file, not a folder" in err


def test_item8_a_garbage_ply_is_one_line(tmp_path, capsys):
    (tmp_path / "cloud.ply").write_text("ply\nrandom text\n")  # trimesh raised IndexError on it
    err = _one_line_error(capsys, _predict(str(tmp_path / "cloud.ply"), "--out", str(tmp_path / "r.npz")))
    assert "not a readable .ply file" in err


def test_item9_a_random_bytes_npy_gets_no_pickle_hint(tmp_path, capsys):
    (tmp_path / "cloud.npy").write_bytes(np.random.default_rng(0).bytes(2000))
    err = _one_line_error(capsys, _predict(str(tmp_path / "cloud.npy"), "--out", str(tmp_path / "r.npz")))
    assert "not a .npy array of numbers" in err and "pickle" not in err


def test_item10_a_millimetre_cloud_is_refused_unless_asked(tmp_path, capsys):
    np.save(tmp_path / "mm.npy", 1000.0 * _door_cloud(800))
    args = [str(tmp_path / "mm.npy"), "--out", str(tmp_path / "r.npz")]
    err = _one_line_error(capsys, _predict(*args))
    assert "looks like millimetres: divide by 1000" in err and "--any-scale" in err
    assert not (tmp_path / "r.npz").exists()
    assert _predict(*args, "--any-scale") == 0 and (tmp_path / "r.npz").is_file()


def test_item10_a_non_positive_top_k_is_refused(tmp_path, capsys):
    np.save(tmp_path / "cloud.npy", _door_cloud(800))
    args = [str(tmp_path / "cloud.npy"), "--out", str(tmp_path / "r.npz"), "--top-k", "-3"]
    assert "--top-k: must be at least 1, got -3" in _one_line_error(capsys, _predict(*args))
