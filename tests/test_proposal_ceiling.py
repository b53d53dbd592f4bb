"""benchmarks/proposal_ceiling.py: the arm's proposals tried with the floating gripper."""

import json
import sys

from conftest import REPO_ROOT, one_scene_suite

from aograsp_drake.vocabulary import TRIAL_OUTCOMES

# benchmarks/ is a folder of scripts run as `python benchmarks/NAME.py`, not an installed package.
sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
from proposal_ceiling import main, summarize  # noqa: E402


def test_summary_separates_the_grasp_choice_from_the_execution():
    rows = [
        # The arm failed a grasp that also fails floating; another proposal, out of reach, would hold.
        dict(
            scene="a",
            executed_floating="slipped",
            skipped={"0": "unreachable"},
            floating=[["success"], ["slipped"]],
        ),
        # The arm failed a grasp that holds floating: the execution lost it.
        dict(scene="b", executed_floating="success", skipped={}, floating=[["success", "collision"]]),
        # Nothing holds, not even floating.
        dict(scene="c", executed_floating="missed", skipped={}, floating=[["missed"], ["collision"]]),
        dict(scene="d", executed_floating="success", skipped={}, floating=[["success"]]),
    ]
    arm = {
        "a": dict(outcome="slipped", success=False),
        "b": dict(outcome="slipped", success=False),
        "c": dict(outcome="missed", success=False),
        "d": dict(outcome="success", success=True),
    }
    summary = summarize(rows, arm)
    assert "slipped -> slipped: 1" in summary and "slipped -> success: 1" in summary
    assert "success -> success: 1" in summary
    # a and b have a floating success; only b's is one the planner had not ruled out.
    assert (
        "failing scenes 3: with a proposal that succeeds floating 2, of which one not ruled out by the planner 1"
        in summary
    )


def test_one_scene_end_to_end_and_resume(tmp_path):
    """One development scene: the executed grasp and every proposal get a floating outcome; a
    second run with the same output file does not run the scene again."""
    suite = one_scene_suite(tmp_path, "closed_safe_0")
    out = tmp_path / "ceiling.jsonl"
    assert main(["--suite", str(suite), "--out", str(out)]) == 0
    (row,) = [json.loads(line) for line in out.read_text().splitlines()]
    assert row["scene"] == "closed_safe_0" and row["executed_index"] >= 0
    assert row["executed_floating"] in TRIAL_OUTCOMES
    assert row["floating"] and all(o in TRIAL_OUTCOMES for trial in row["floating"] for o in trial)
    out.write_text(out.read_text() + '{"scene": "trunc')  # a run killed mid-line
    assert main(["--suite", str(suite), "--out", str(out)]) == 0
    assert [json.loads(line)["scene"] for line in out.read_text().splitlines()] == ["closed_safe_0"]
