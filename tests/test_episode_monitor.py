"""EpisodeMonitor's grasp diagnostic: how far the pads' contact normals are from opposite."""

import math

import numpy as np
import pytest

from aograsp_drake.systems.episode_monitor import EpisodeRecord, pad_wedge_angle_deg


def test_opposite_normals_are_a_pinch_and_perpendicular_ones_a_wedge():
    # Normals point from the object into each pad: a pinch across a slab presses +y and -y.
    assert pad_wedge_angle_deg([0.0, 3.0, 0.0], [0.0, -0.5, 0.0]) == pytest.approx(0.0, abs=1e-6)
    # Across an edge: one pad on the top face (+z), the other on the front face (+x).
    assert pad_wedge_angle_deg([0.0, 0.0, 2.0], [1.0, 0.0, 0.0]) == pytest.approx(90.0)
    tilted = [math.cos(math.radians(30.0)), math.sin(math.radians(30.0)), 0.0]
    assert pad_wedge_angle_deg(tilted, [-1.0, 0.0, 0.0]) == pytest.approx(30.0)


def test_a_pad_without_contact_gives_nan():
    assert math.isnan(pad_wedge_angle_deg(None, np.array([1.0, 0.0, 0.0])))
    assert math.isnan(pad_wedge_angle_deg(np.array([1.0, 0.0, 0.0]), None))
    assert math.isnan(EpisodeRecord().pad_wedge_angle_deg)
