"""The evaluation: intervals, policy specs, report tables, and quick end-to-end runs of both
protocols (tables' counts = episodes run; resumed and repeated runs give identical tables)."""

import csv
import json

import pytest
from conftest import REPO_ROOT

from aograsp_drake.eval.policies import PolicyError, parse_policies
from aograsp_drake.eval.report import build_report, tally
from aograsp_drake.eval.stats import rate_cell, wilson_interval


def test_wilson_interval_matches_hand_computed_values():
    # 5/10: centre (0.5 + 1.92/10)/(1 + 3.84/10) = 0.5, half = 1.96 sqrt(0.025 + 0.00960)/1.384 = 0.2634.
    lo, hi = wilson_interval(5, 10)
    assert lo == pytest.approx(0.2366, abs=1e-4) and hi == pytest.approx(0.7634, abs=1e-4)
    # 0/10: [0, z²/(n + z²)] = [0, 3.8415/13.8415].
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.27753), abs=1e-5)
    assert wilson_interval(10, 10)[0] == pytest.approx(1 - 0.27753, abs=1e-5)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    with pytest.raises(ValueError):
        wilson_interval(3, 2)
    assert rate_cell(5, 10) == "50.0 [23.7, 76.3] (5/10)"
    assert rate_cell(0, 0) == "–"


def test_policy_specs_name_each_checkpoint(tmp_path):
    (tmp_path / "run_a").mkdir()
    (tmp_path / "run_a" / "best.pt").write_bytes(b"a")
    (tmp_path / "b.pt").write_bytes(b"b")
    specs = parse_policies("rigid,random", [str(tmp_path / "run_a"), str(tmp_path / "b.pt")])
    assert [s.label for s in specs] == ["aograsp:run_a", "aograsp:b", "rigid", "random"]
    assert (
        specs[0].checkpoint.endswith("best.pt") and specs[0].checkpoint_sha256 != specs[1].checkpoint_sha256
    )
    with pytest.raises(PolicyError, match="unknown cgn"):
        parse_policies("rigid,cgn")
    with pytest.raises(PolicyError, match="no such checkpoint"):
        parse_policies("aograsp", [str(tmp_path / "missing.pt")])
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "b.pt").write_bytes(b"other")
    with pytest.raises(PolicyError, match="aograsp:b"):
        parse_policies("aograsp", [str(tmp_path / "b.pt"), str(tmp_path / "c" / "b.pt")])


def _sim_record(policy, split, state, success, outcome="collision", category="Box"):
    return dict(
        protocol="sim",
        policy=policy,
        split=split,
        state=state,
        category=category,
        success=success,
        outcome="success" if success else outcome,
    )


def test_sim_report_counts_every_episode_in_its_cells():
    records = (
        [_sim_record("aograsp", "val", "closed", True)] * 3
        + [_sim_record("aograsp", "val", "closed", False)]
        + [_sim_record("aograsp", "test", "open", True, category="Oven")]
        + [_sim_record("rigid", "val", "closed", True)]
        + [_sim_record("rigid", "val", "closed", False)] * 3
        + [_sim_record("rigid", "test", "open", False, "missed", category="Oven")]
    )
    markdown, table = build_report("sim", records, "t")
    rows = {(r["table"], r["policy"], r["group"]): r for r in csv.DictReader(table.splitlines())}
    assert (
        rows[("table_ii", "aograsp", "all")]["n"] == "5"
        and rows[("table_ii", "aograsp", "all")]["successes"] == "4"
    )
    assert rows[("table_ii", "aograsp", "train cat. closed")]["n"] == "4"
    assert rows[("table_ii", "rigid", "test cat. open")]["successes"] == "0"
    assert "| aograsp | 80.0 [37.6, 96.4] (4/5) |" in markdown
    assert "aograsp / rigid: all 4.00×, train cat. closed 3.00×" in markdown
    assert "| rigid | 1 (20 %) | 3 (60 %) | 1 (20 %) | 5 |" in markdown  # success, collision, missed
    assert tally(records, lambda r: ["all"])[("rigid", "all")] == [1, 5]


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory):
    from aograsp_drake.datagen.run import generate, plan_units

    root = tmp_path_factory.mktemp("data")
    units = plan_units(
        root, "val", ["Box"], 1, num_states=2, num_views=2, num_trials=30, seed=0
    ) + plan_units(root, "test", ["Oven"], 1, num_states=1, num_views=2, num_trials=30, seed=0)
    for split in ("val", "test"):
        chosen = [u for u in units if u.split == split]
        generate(chosen, {"test": True}, workers=0, show_progress=False)
    return root


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_quick_sim_evaluation_tables_count_the_episodes_and_resume_identically(tmp_path, tiny_dataset):
    from aograsp_drake.eval.__main__ import main

    data = tiny_dataset
    out = tmp_path / "sim"

    def sim_args(out):
        return [
            "sim",
            "--data",
            str(data),
            "--policies",
            "rigid,random",
            "--quick",
            "--out",
            str(out),
            "--workers",
            "0",
            "--no-progress",
        ]

    args = sim_args(out)
    assert main(args) == 0
    episodes = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    # 3 states (val closed + open, test closed) x 2 clouds x 2 policies.
    assert len(episodes) == 12
    totals = {
        r["policy"]: int(r["n"])
        for r in _rows(out / "tables.csv")
        if r["table"] == "table_ii" and r["group"] == "all"
    }
    assert totals == {"rigid": 6, "random": 6}
    assert (out / "success.png").stat().st_size > 1000 and "Table II" in (out / "report.md").read_text()
    first = (out / "tables.csv").read_bytes()
    assert main(args) == 0  # resumes: every job is done, the tables are rebuilt from the store
    assert (out / "tables.csv").read_bytes() == first
    again = tmp_path / "sim_again"
    assert main(sim_args(again)) == 0
    assert (again / "tables.csv").read_bytes() == first  # same seed -> identical tables


def test_point_metrics_split_each_held_out_split_by_state(tmp_path, tiny_dataset):
    from aograsp_drake.eval.__main__ import main
    from aograsp_drake.learning.checkpoint import save_pointscore_checkpoint
    from aograsp_drake.learning.pointscore_net import PointScoreNet

    checkpoint = tmp_path / "random.pt"
    save_pointscore_checkpoint(PointScoreNet(), checkpoint, {"note": "random init"})
    out = tmp_path / "points"
    assert (
        main(["points", "--data", str(tiny_dataset), "--checkpoint", str(checkpoint), "--out", str(out)]) == 0
    )
    rows = {(r["split"], r["state"]): r for r in _rows(out / "tables.csv")}
    # val: one closed and one open state of 2 clouds each; test: one closed state.
    assert set(rows) == {
        ("val", "all"),
        ("val", "closed"),
        ("val", "open"),
        ("test", "all"),
        ("test", "closed"),
    }
    assert [int(rows["val", s]["clouds"]) for s in ("all", "closed", "open")] == [4, 2, 2]
    # The per-state rows partition the same clouds: their top-1 hits add up to the split's.
    hits = {key: float(r["top1_positive_rate"]) * int(r["clouds"]) for key, r in rows.items()}
    assert hits["val", "all"] == pytest.approx(hits["val", "closed"] + hits["val", "open"])
    assert rows["test", "all"]["top1_positive_rate"] == rows["test", "closed"]["top1_positive_rate"]
    assert "| aograsp:random | held-out train cat. | closed | 2 |" in (out / "report.md").read_text()
    # One operating point per checkpoint: val's best-F threshold, on every split and state.
    thresholds = {r["calibrated_threshold"] for r in rows.values()}
    assert thresholds == {rows["val", "all"]["best_threshold"]}
    assert float(rows["val", "all"]["calibrated_fscore"]) == pytest.approx(
        float(rows["val", "all"]["best_fscore"]), nan_ok=True
    )  # NaN: val has no positive
    assert "F % at val's threshold" in (out / "report.md").read_text()


def test_realworld_evaluation_runs_suite_scenes_with_the_arm(tmp_path):
    from aograsp_drake.eval.__main__ import main

    out = tmp_path / "rw"
    assert (
        main(
            [
                "realworld",
                "--policies",
                "rigid,random",
                "--quick",
                "--max-jobs",
                "2",
                "--replays",
                "0",
                "--out",
                str(out),
                "--workers",
                "0",
                "--no-progress",
            ]
        )
        == 0
    )
    episodes = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert [e["policy"] for e in episodes] == ["rigid", "random"]
    assert all(e["scene"] == "closed_cylindrical_0" and e["outcome"] for e in episodes)
    # Every record says why proposals were passed over (a count per SkipReason, maybe none).
    assert all(isinstance(e["skip_reasons"], dict) for e in episodes)
    totals = {
        r["policy"]: int(r["n"])
        for r in _rows(out / "tables.csv")
        if r["table"] == "table_iii" and r["group"] == "all"
    }
    assert totals == {"rigid": 1, "random": 1}


def test_another_arm_suite_runs_without_the_papers_table(tmp_path, capsys):
    from aograsp_drake.eval.__main__ import main

    out = tmp_path / "dev"
    assert (
        main(
            [
                "realworld",
                "--suite",
                str(REPO_ROOT / "scenarios" / "procedural_val"),
                "--policies",
                "rigid",
                "--max-jobs",
                "1",
                "--replays",
                "0",
                "--out",
                str(out),
                "--workers",
                "0",
                "--no-progress",
            ]
        )
        == 0
    )
    episodes = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert [(e["scene"], e["cell"]) for e in episodes] == [("closed_box_0", "category=Box")]
    report = (out / "report.md").read_text()
    assert (
        report.startswith("# Arm suite procedural_val: rigid")
        and "paper" not in report.split("## Outcomes")[0]
    )
    assert main(["realworld", "--suite", str(tmp_path / "nowhere"), "--out", str(out)]) == 2
    assert "suite.csv not found" in capsys.readouterr().err
    scene_file = tmp_path / "closed_box_0.yaml"
    scene_file.write_text("random_seed: 1\n")
    assert main(["realworld", "--suite", str(scene_file), "--out", str(out)]) == 2
    assert "a file; a suite is a folder holding suite.csv" in capsys.readouterr().err
    dev = str(REPO_ROOT / "scenarios" / "procedural_val")
    assert main(["realworld", "--suite", dev, "--out", str(tmp_path / "neg"), "--max-jobs", "-1"]) == 2
    assert "--max-jobs: must be >= 0, got -1" in capsys.readouterr().err  # not all but the last


def test_replays_pick_the_first_successes_and_failures_of_each_policy(tmp_path):
    from aograsp_drake.eval.__main__ import _write_replays

    records = [
        dict(policy="rigid", success=s, scene=f"s{i}", outcome="success" if s else "missed")
        for i, s in enumerate([True, False, True, True, False])
    ]
    written = []
    replays = _write_replays(
        list(range(5)), records, tmp_path, 1, lambda job, path: written.append((job, path.name))
    )
    assert [job for job, _ in written] == [0, 1]
    assert list(replays.values()) == ["replays/rigid_success_s0.html", "replays/rigid_failure_s1.html"]


def test_bad_arguments_give_one_line_errors(tmp_path, capsys):
    from aograsp_drake.eval.__main__ import main

    assert main(["sim", "--policies", "rigid", "--out", str(tmp_path)]) == 2
    assert "sim needs --data" in capsys.readouterr().err
    assert main(["sim", "--data", str(tmp_path), "--policies", "rigid", "--out", str(tmp_path)]) == 2
    assert "no manifest.json" in capsys.readouterr().err


def test_an_incompatible_checkpoint_is_one_clear_error(tmp_path, capsys):
    from aograsp_drake.eval.__main__ import main

    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a checkpoint")
    assert main(["realworld", "--checkpoint", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "aograsp:bad" in capsys.readouterr().err


def test_the_oracle_is_a_sim_only_policy():
    assert [s.label for s in parse_policies("oracle,random", allow_oracle=True)] == ["oracle", "random"]
    with pytest.raises(PolicyError, match="unknown oracle"):
        parse_policies("oracle")


def test_ratios_without_baseline_successes_show_the_counts():
    records = [_sim_record("aograsp", "val", "closed", s) for s in (True, False)]
    records += [_sim_record("rigid", "val", "closed", False)] * 2
    markdown, _ = build_report("sim", records, "t")
    assert "aograsp / rigid: all 1/2 vs 0/2" in markdown and "∞" not in markdown


def test_heatmap_figure_of_a_checkpoint_on_a_suite_scene(tmp_path):
    from aograsp_drake.eval.heatmaps import scene_cloud, write_heatmap_figure
    from aograsp_drake.learning.checkpoint import save_pointscore_checkpoint
    from aograsp_drake.learning.pointscore_net import PointScoreNet

    points_C = scene_cloud("closed_drawer_0")
    assert points_C.shape == (4096, 3) and (points_C[:, 2] > 0.3).all()  # in front of the camera
    checkpoint = tmp_path / "random.pt"
    save_pointscore_checkpoint(PointScoreNet(), checkpoint, {"note": "random init"})
    out = write_heatmap_figure(str(checkpoint), tmp_path / "heat.png", scenes=("closed_drawer_0",))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_only_the_oracles_jobs_depend_on_the_data_sets_heatmap_settings(tmp_path):
    from aograsp_drake.datagen.storage import write_json_atomic
    from aograsp_drake.eval.jobs import job_key
    from aograsp_drake.eval.sim import plan_sim_jobs

    shard = dict(
        file="shards/Oven_1_s00.npz",
        split="test",
        category="Oven",
        instance="Oven:1",
        instance_seed=1,
        state="closed",
        state_index=0,
        clouds=20,
        unit_key="u",
    )
    specs = parse_policies("rigid,oracle", allow_oracle=True)
    keys = []
    for normalization in ("k", "within_radius"):
        write_json_atomic(
            tmp_path / "manifest.json",
            dict(datagen_version="2", heatmap=dict(normalization=normalization), shards=[shard]),
        )
        keys.append(
            {
                job["policy"]["name"]: job_key(job)
                for job in plan_sim_jobs(tmp_path, specs, clouds_per_state=4)
            }
        )
    assert keys[0]["rigid"] == keys[1]["rigid"]
    assert keys[0]["oracle"] != keys[1]["oracle"]


def test_realworld_overrides_are_part_of_each_job_and_checked_up_front():
    from aograsp_drake.eval.jobs import job_key
    from aograsp_drake.eval.policies import PolicySpec
    from aograsp_drake.eval.realworld import RealWorldEvalError, episode_scenario, plan_realworld_jobs
    from aograsp_drake.scenario import episode_time_limit

    suite = REPO_ROOT / "scenarios" / "procedural_val"
    specs = [PolicySpec("rigid", "rigid")]
    plain = plan_realworld_jobs(specs, suite_dir=suite, scenes_per_cell=1)
    retried = plan_realworld_jobs(
        specs,
        suite_dir=suite,
        scenes_per_cell=1,
        overrides=["planner.max_attempts=3"],
    )
    assert "overrides" not in plain[0]  # without --set the keys are what they were
    assert {job_key(j) for j in plain}.isdisjoint(job_key(j) for j in retried)
    scenario = episode_scenario(retried[0])
    assert scenario.planner.max_attempts == 3 and episode_time_limit(scenario) == 36.0
    assert scenario.policy.name == "rigid"
    with pytest.raises(RealWorldEvalError, match="planner.max_attempt"):
        plan_realworld_jobs(specs, suite_dir=suite, overrides=["planner.max_attempt=3"])


def _arm_record(outcome: str, policy: str = "rigid", **fields) -> dict:
    """One realworld episode record of a closed cabinet scene, as the reports read it."""
    return dict(
        protocol="realworld",
        scene="s",
        state="closed",
        cell="handle=cylindrical",
        object="o",
        policy=policy,
        success=outcome == "success",
        outcome=outcome,
        **fields,
    )


def test_realworld_report_says_where_failed_episodes_ended():
    def record(outcome, guarded_stops=0, target_part="door"):
        return _arm_record(outcome, guarded_stops=guarded_stops, target_part=target_part)

    records = [record("success"), record("missed", 1), record("missed"), record("no_feasible_grasp")]
    records += [record("closed_instead"), record("slipped", 1)]
    records += [record("not_actuated", target_part=""), record("not_actuated")]
    markdown, _ = build_report("realworld", records, "t", paper_suite=False)
    section = markdown.split("## Where the failed episodes ended")[1]
    # planning 1, close 2, pull 4, other 0; 2 of the failures stopped on contact; 1 pull held
    # the object's body only.
    assert "| rigid | 1 | 2 | 4 | 0 | 2 | 1 |" in section
    assert "## Why no proposal was feasible" not in markdown  # records without skip_reasons


def test_realworld_report_says_how_the_pads_met_the_part():
    def record(outcome, angle=None):
        attempt = {"attempt": 1, "outcome": outcome}
        if angle is not None:
            attempt["pad_wedge_angle_deg"] = angle
        return _arm_record(outcome, attempts=[attempt])

    records = [record("success", 0.5), record("success", 50.0), record("slipped", 90.0)]
    records += [record("slipped", 89.0), record("missed"), record("no_feasible_grasp")]
    markdown, _ = build_report("realworld", records, "t", paper_suite=False)
    section = markdown.split("## How the pads met the part at the end of each close")[1]
    assert "| rigid | success | 2 | 0 | 1 | 1 |" in section
    assert "| rigid | slipped | 2 | 0 | 0 | 2 |" in section
    assert "| rigid | missed | 1 | 1 | 0 | 0 |" in section
    assert "no_feasible_grasp" not in section.split("##")[0]  # never closed
    older = [_arm_record("missed", attempts=[{"attempt": 1, "outcome": "missed"}])]
    assert "How the pads met" not in build_report("realworld", older, "t", paper_suite=False)[0]


def test_realworld_report_counts_why_no_proposal_was_feasible():
    def record(outcome, skip_reasons):
        return _arm_record(outcome, policy="aograsp", skip_reasons=skip_reasons)

    records = [
        record("no_feasible_grasp", {"unreachable": 10}),
        record("no_feasible_grasp", {"collision": 4, "unreachable": 6}),
        record("missed", {"unreachable": 3}),  # a grasp was found: not counted
    ]
    markdown, _ = build_report("realworld", records, "t", paper_suite=False)
    section = markdown.split("## Why no proposal was feasible (planning)")[1]
    assert (
        "| policy | no_feasible_grasp episodes | proposals: collision | proposals: unreachable |" in section
    )
    assert "| aograsp | 2 | 4 | 16 |" in section
