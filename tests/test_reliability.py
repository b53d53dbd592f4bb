"""Issue 19: no input error becomes a result, no worker outlives its parent, every bad input gets
one line. One test (or a few) per numbered defect of the issue; each names its item."""

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO_ROOT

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
        ("{}\n", ["planner.actuation_duration=.inf"], "planner.actuation_duration: must be finite"),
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


def test_item5_an_object_named_by_its_urdf_path_without_a_base_link_is_one_line(tmp_path, capsys):
    from aograsp_drake import run

    (tmp_path / "thing.urdf").write_text(
        '<?xml version="1.0"?><robot name="r"><link name="body"><collision><geometry>'
        '<box size="0.3 0.3 0.3"/></geometry></collision></link></robot>'
    )
    path = _write(tmp_path, f"object:\n  name: {tmp_path / 'thing.urdf'}\n")
    assert "thing's root link is 'body'" in _one_line_error(
        capsys, run.main([str(path), "--duration", "0.01"])
    )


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


# ---- eval: 1, 7, 8, 10 -----------------------------------------------------------------------

PROCEDURAL_VAL = Path(__file__).resolve().parents[1] / "scenarios" / "procedural_val"
GHOST_ROW = "closed_box_ghost,closed,category=Box,Box:100000\n"


def _suite(tmp_path: Path, rows: str, header: str = "name,state,cell,object\n") -> Path:
    suite = tmp_path / "S"
    suite.mkdir(exist_ok=True)
    (suite / "suite.csv").write_text(header + rows)
    return suite


def _eval(suite: Path, out: Path) -> int:
    from aograsp_drake.eval.__main__ import main

    args = ["realworld", "--suite", str(suite), "--policies", "rigid", "--out", str(out)]
    return main([*args, "--replays", "0", "--workers", "0", "--no-progress"])


def test_item1_a_missing_scene_is_a_run_error_not_a_cached_failure(tmp_path, capsys, monkeypatch):
    suite, out = _suite(tmp_path, GHOST_ROW), tmp_path / "OUT"
    assert _eval(suite, out) == 2
    err = capsys.readouterr().err
    assert "closed_box_ghost (rigid):" in err and "scenario file not found" in err and "Traceback" not in err
    assert "1 of 1 jobs could not be set up" in err
    assert not list((out / "episodes").iterdir()) and not (out / "report.md").exists()

    # Restored, the scene runs (it was not cached as done); a stand-in episode keeps this fast.
    (suite / "closed_box_ghost.yaml").write_bytes((PROCEDURAL_VAL / "closed_box_0.yaml").read_bytes())
    ran = []

    def episode(job):
        ran.append(job["name"])
        return [
            dict(
                protocol="realworld",
                scene=job["name"],
                state=job["state"],
                cell=job["cell"],
                object=job["object"],
                policy="rigid",
                success=True,
                outcome="success",
            )
        ]

    monkeypatch.setattr("aograsp_drake.eval.realworld.run_realworld_job", episode)
    assert _eval(suite, out) == 0
    assert "0 already done, 1 to run" in capsys.readouterr().out and ran == ["closed_box_ghost"]
    records = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert [(r["scene"], r["success"]) for r in records] == [("closed_box_ghost", True)]


def test_item1_an_error_inside_a_valid_simulation_stays_an_outcome(monkeypatch):
    from aograsp_drake.eval import realworld

    def failing_episode(*_, **__):
        raise RuntimeError("Failure at solver.cc:12 in Solve(): condition 'ok' failed.")

    monkeypatch.setattr(realworld, "episode_scenario", lambda job: None)
    monkeypatch.setattr("aograsp_drake.episode.run_episode", failing_episode)
    job = dict(name="n", state="closed", cell="c", object="o", policy=dict(label="rigid"))
    (record,) = realworld.run_realworld_job(job)
    assert record["outcome"] == "error" and not record["success"] and "solver.cc" in record["message"]


def test_item7_the_job_key_is_the_resolved_scene_and_its_content(tmp_path, monkeypatch):
    from aograsp_drake.eval.jobs import job_key
    from aograsp_drake.eval.policies import parse_policies
    from aograsp_drake.eval.realworld import plan_realworld_jobs

    suite = _suite(tmp_path, "closed_box_0,closed,category=Box,Box:100000\n")
    (suite / "closed_box_0.yaml").write_bytes((PROCEDURAL_VAL / "closed_box_0.yaml").read_bytes())
    specs = parse_policies("rigid")
    absolute = [job_key(j) for j in plan_realworld_jobs(specs, suite_dir=suite)]
    monkeypatch.chdir(tmp_path)
    assert [job_key(j) for j in plan_realworld_jobs(specs, suite_dir=Path("S"))] == absolute
    monkeypatch.chdir(suite)
    assert [job_key(j) for j in plan_realworld_jobs(specs, suite_dir=Path("../S/."))] == absolute
    with open(suite / "closed_box_0.yaml", "a") as f:
        f.write("random_seed: 5\n")
    assert [job_key(j) for j in plan_realworld_jobs(specs, suite_dir=suite)] != absolute


def test_the_job_key_names_weights_by_content_not_location(tmp_path):
    """The same weights in another directory (another clone) are the same job; other weights
    under the same label are not."""
    from aograsp_drake.eval.jobs import job_key
    from aograsp_drake.eval.policies import parse_policies
    from aograsp_drake.eval.realworld import plan_realworld_jobs

    suite = _suite(tmp_path, "closed_box_0,closed,category=Box,Box:100000\n")
    (suite / "closed_box_0.yaml").write_bytes((PROCEDURAL_VAL / "closed_box_0.yaml").read_bytes())
    models = REPO_ROOT / "models" / "aograsp"
    shipped = models / "seven_stages.pt"
    (tmp_path / "elsewhere").mkdir()
    copy = tmp_path / "elsewhere" / "seven_stages.pt"
    copy.write_bytes(shipped.read_bytes())

    def keys(checkpoint):
        return [job_key(j) for j in plan_realworld_jobs(parse_policies("aograsp", [str(checkpoint)]), suite)]

    assert keys(copy) == keys(shipped)
    copy.write_bytes((models / "pointscore.pt").read_bytes())
    assert keys(copy) != keys(shipped)


@pytest.mark.parametrize(
    "header, rows, expected",
    [
        ("name,cell,object\n", "a,b,c\n", "no state column"),  # item 8: was a KeyError traceback
        ("", "", "no name, state, cell, object column"),  # item 10: an empty file
        ("name,state,cell,object\n", "", "no scenes"),  # item 10: was an empty report, exit 0
    ],
)
def test_item8_item10_a_malformed_or_empty_suite_csv_is_one_line(tmp_path, capsys, header, rows, expected):
    suite, out = _suite(tmp_path, rows, header), tmp_path / "OUT"
    assert _eval(suite, out) == 2
    assert expected in _one_line_error(capsys, 2) and not (out / "report.md").exists()


# ---- 8: datagen arguments ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "args, expected",
    [
        (["--categories", "Fridge"], "not Fridge"),
        (["--instances-per-category", "0"], "--instances-per-category: must be at least 1, got 0"),
        (["--out", "{file}"], "is a file, not a folder"),
        (["--out", "{file}/sub"], "is a file, not a folder"),
    ],
)
def test_item8_datagen_bad_arguments_are_one_line_before_any_work(
    tmp_path, capsys, monkeypatch, args, expected
):
    from aograsp_drake.datagen import __main__ as datagen

    def no_work(*_, **__):
        raise AssertionError("generation started despite bad arguments")

    monkeypatch.setattr("aograsp_drake.datagen.run.generate", no_work)
    (tmp_path / "a_file").write_text("")
    argv = dict(zip(["--instances-per-category", "--out"], ["1", str(tmp_path / "out")]))
    argv.update(zip(args[::2], [a.format(file=tmp_path / "a_file") for a in args[1::2]]))
    flat = [a for k, v in argv.items() for a in (k, v)]
    assert expected in _one_line_error(capsys, datagen.main(["--no-progress", *flat]))


# ---- 2, 4: workers die with their parent; Ctrl-C stops queued and running work ----------------

WORKER_SCRIPT = """
import sys, time
from pathlib import Path
from aograsp_drake.parallel import map_unordered

def job(marker):
    Path(marker).write_text("")
    time.sleep(60)
    return marker

if __name__ == "__main__":
    for done in map_unordered(job, [f"{sys.argv[1]}/started_{i}" for i in range(3)], workers=1):
        Path(done + ".done").write_text("")
"""


def _children(pid: int) -> list[int]:
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:  # a zombie is dead: in a container, PID 1 may never reap it
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _start_worker_script(tmp_path: Path):
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "workers.py"
    script.write_text(WORKER_SCRIPT)
    # As from a terminal: SIGINT at its default (a process started with it ignored, as a test
    # runner's child may be, would ignore Ctrl-C, and Python would never install its handler).
    parent = subprocess.Popen(
        [sys.executable, str(script), str(tmp_path)],
        start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    deadline = time.monotonic() + 60
    while not (tmp_path / "started_0").exists():
        assert time.monotonic() < deadline and parent.poll() is None, "the worker never started its job"
        time.sleep(0.05)
    children = _children(parent.pid)
    assert children
    return parent, children


def test_item2_kill_9_of_the_parent_leaves_no_worker_alive(tmp_path):
    import os
    import signal
    import time

    parent, children = _start_worker_script(tmp_path)
    os.kill(parent.pid, signal.SIGKILL)
    parent.wait()
    time.sleep(5.0)
    alive = [pid for pid in children if _alive(pid)]
    for pid in alive:  # do not leave the orphans of a failing run behind
        os.kill(pid, signal.SIGKILL)
    assert not alive, f"workers {alive} outlived their killed parent"
    assert not list(tmp_path.glob("started_[12]"))


def test_item4_ctrl_c_stops_queued_and_running_jobs_within_2_s(tmp_path):
    import os
    import signal
    import subprocess
    import time

    parent, children = _start_worker_script(tmp_path)
    start = time.monotonic()
    os.killpg(parent.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
    try:
        parent.wait(timeout=10)
    except subprocess.TimeoutExpired:
        os.killpg(parent.pid, signal.SIGKILL)
        raise AssertionError("still running 10 s after Ctrl-C") from None
    elapsed = time.monotonic() - start
    time.sleep(0.5)
    alive = [pid for pid in children if _alive(pid)]
    for pid in alive:
        os.kill(pid, signal.SIGKILL)
    assert elapsed < 2.5 and not alive, (elapsed, alive)
    assert not list(tmp_path.glob("started_[12]")) and not list(tmp_path.glob("*.done"))


def test_item4_an_interrupted_datagen_run_lists_exactly_the_shards_on_disk(tmp_path, monkeypatch):
    import dataclasses as dc

    from aograsp_drake.datagen import run as datagen_run
    from aograsp_drake.datagen.storage import MANIFEST_NAME

    units = datagen_run.plan_units(tmp_path, "train", ["Box"], 1, num_states=2, num_views=1, num_trials=10)

    def interrupted(function, jobs, *_):
        yield function(jobs[0])
        function(jobs[1])  # a worker finishes its shard while the parent takes the Ctrl-C
        raise KeyboardInterrupt

    monkeypatch.setattr(datagen_run, "map_unordered", interrupted)
    config = dict(split="train", categories=["Box"], views=dc.asdict(units[0].views))
    with pytest.raises(KeyboardInterrupt):
        datagen_run.generate(units, config, workers=0, show_progress=False)
    manifest = json.loads((tmp_path / MANIFEST_NAME).read_text())
    on_disk = sorted(p.name for p in (tmp_path / "shards").glob("*.npz"))
    assert [Path(s["file"]).name for s in manifest["shards"]] == on_disk == ["Box_0_s00.npz", "Box_0_s01.npz"]


def test_item6_eval_checks_its_out_folder_before_any_episode(tmp_path, capsys):
    (tmp_path / "a_file").write_text("")
    suite = _suite(tmp_path, GHOST_ROW)
    err = _one_line_error(capsys, _eval(suite, tmp_path / "a_file" / "OUT"))
    assert "--out" in err and "is a file, not a folder" in err


@pytest.mark.skipif(not Path("/proc/self").is_dir(), reason="needs Linux's /proc, where no file can be made")
def test_item8_datagen_out_where_nothing_can_be_written_is_one_line(capsys, monkeypatch):
    # As root os.access says yes to every folder; /proc stands for a read-only directory.
    from aograsp_drake.datagen import __main__ as datagen

    monkeypatch.setattr("aograsp_drake.datagen.run.generate", lambda *_, **__: pytest.fail("work started"))
    args = ["--instances-per-category", "1", "--out", "/proc/aograsp_out", "--no-progress"]
    assert "--out /proc/aograsp_out: cannot write in /proc" in _one_line_error(capsys, datagen.main(args))


@pytest.mark.parametrize(
    "scene, expected",
    [
        ("object:\n  name: NoSuchObject\n", "object:"),  # a bad object
        ("object:\n  pose:\n    translation: [0, .nan, 0]\n", "must be finite"),  # an invalid scenario
    ],
)
def test_item1_a_scene_that_cannot_be_set_up_is_named_and_not_stored(tmp_path, capsys, scene, expected):
    suite, out = _suite(tmp_path, "bad_0,closed,category=Box,Box:100000\n"), tmp_path / "OUT"
    (suite / "bad_0.yaml").write_text(scene)
    assert _eval(suite, out) == 2
    err = capsys.readouterr().err
    assert "bad_0 (rigid):" in err and expected in err and "Traceback" not in err
    assert not list((out / "episodes").iterdir()) and not (out / "report.md").exists()
