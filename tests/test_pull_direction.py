"""benchmarks/pull_direction.py: where each proposal's pull starts against the part's true
opening direction."""

import json
import sys

from conftest import REPO_ROOT, one_scene_suite

# benchmarks/ is a folder of scripts run as `python benchmarks/NAME.py`, not an installed package.
sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
from pull_direction import main, start_kind, summarize  # noqa: E402


def test_summary_counts_where_the_pulls_start():
    rows = [
        dict(scene="a", state="closed", cosines=[0.9, -0.8, None]),
        dict(scene="b", state="open", cosines=[-0.95, 0.1]),
        dict(scene="c", state="open", cosines=[0.5]),
    ]
    assert [start_kind(c) for c in (0.31, 0.3, -0.29, -0.31, None)] == [
        "opening",
        "sideways",
        "sideways",
        "closing",
        "fixed",
    ]
    summary = summarize(rows)
    assert "closed top proposal : 1 / 0 / 0 / 0" in summary
    assert "closed all proposals: 1 / 0 / 1 / 1" in summary
    assert "open   top proposal : 1 / 0 / 1 / 0" in summary
    assert "open   all proposals: 1 / 1 / 1 / 0" in summary


def test_a_closed_door_is_pulled_open(tmp_path):
    """One development scene, a closed safe: its proposals lie on the door or its handle, or on
    the fixed body, and the top one's pull starts the opening way (a closed door seen from the
    front is pulled along its outward normal); a second run resumes without running it again."""
    suite = one_scene_suite(tmp_path, "closed_safe_0")
    out = tmp_path / "pull.jsonl"
    assert main(["--suite", str(suite), "--out", str(out)]) == 0
    (row,) = [json.loads(line) for line in out.read_text().splitlines()]
    assert row["scene"] == "closed_safe_0" and row["state"] == "closed" and row["cosines"]
    assert row["cosines"][0] is not None and row["cosines"][0] > 0.9
    assert all(c is None or -1.0 - 1e-9 <= c <= 1.0 + 1e-9 for c in row["cosines"])
    before = out.read_text()
    assert main(["--suite", str(suite), "--out", str(out)]) == 0
    assert out.read_text() == before
