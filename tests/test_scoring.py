"""Episode scoring: only opening counts (no pydrake: the record is a plain dataclass)."""

import dataclasses as dc
import math

import pytest

from aograsp_drake.scenario import TaskConfig
from aograsp_drake.scoring import score_episode
from aograsp_drake.vocabulary import Outcome


@dc.dataclass
class _Record:
    target_part: str = "door_0"
    parts_touched_at_start: tuple = ("door_0",)
    max_target_opening: float = 0.0
    max_target_closing: float = 0.0
    actuation_started: bool = True
    longest_contact_gap: float = 0.0
    contact_at_end: bool = True
    touched_fixed_parts: bool = False
    max_penetration: float = 0.0


@pytest.mark.parametrize(
    "joint_type, opening, closing, contact_at_end, expected",
    [
        ("revolute", math.radians(12.0), 0.0, True, Outcome.SUCCESS),
        ("revolute", 0.0, math.radians(30.0), True, Outcome.CLOSED_INSTEAD),
        ("revolute", math.radians(3.0), math.radians(9.0), True, Outcome.NOT_ACTUATED),
        ("revolute", 0.0, math.radians(30.0), False, Outcome.SLIPPED),
        # Opened past the threshold at some point, then pushed back: it did open.
        ("revolute", math.radians(11.0), math.radians(20.0), True, Outcome.SUCCESS),
        ("prismatic", 0.06, 0.0, True, Outcome.SUCCESS),
        ("prismatic", 0.0, 0.06, True, Outcome.CLOSED_INSTEAD),
    ],
)
def test_only_opening_is_success(joint_type, opening, closing, contact_at_end, expected):
    record = _Record(max_target_opening=opening, max_target_closing=closing, contact_at_end=contact_at_end)
    fields = score_episode("", record, joint_type, TaskConfig())
    assert fields["outcome"] == expected
    assert fields["success"] == (expected == Outcome.SUCCESS)
    assert fields["joint_displacement"] == pytest.approx(opening, abs=1e-6)
    assert fields["joint_closing"] == pytest.approx(closing, abs=1e-6)


def test_a_plan_reason_decides_the_outcome():
    fields = score_episode(Outcome.MISSED, _Record(max_target_opening=1.0), "revolute", TaskConfig())
    assert fields["outcome"] == Outcome.MISSED and not fields["success"]


def test_attempts_are_scored_each_and_the_episode_by_its_best():
    from aograsp_drake.scoring import score_attempts

    missed = _Record(target_part="", actuation_started=False)
    # The planner gave up on this pull (it guessed not_actuated), but the door did open: the
    # monitor's record, not the planner's guess, scores a pull.
    opened = _Record(max_target_opening=math.radians(15.0))
    fields = score_attempts(
        [(0, Outcome.MISSED), (3, Outcome.NOT_ACTUATED)],
        [missed, opened],
        {"door_0": "revolute"},
        TaskConfig(),
    )
    assert fields["outcome"] == Outcome.SUCCESS and fields["attempt"] == 2
    assert [a["outcome"] for a in fields["attempts"]] == [Outcome.MISSED, Outcome.SUCCESS]
    # No success: the last attempt that took a proposal speaks for the episode.
    fields = score_attempts(
        [(0, Outcome.MISSED), (-1, Outcome.NO_FEASIBLE_GRASP)], [missed, _Record()], {}, TaskConfig()
    )
    assert fields["outcome"] == Outcome.MISSED and fields["attempt"] == 1
