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
