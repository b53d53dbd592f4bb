"""Camera-viewpoint and joint-state samplers (pure numpy), property-tested."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from aograsp_drake.objects.viewpoints import (
    DISTANCE_RANGE,
    ELEVATION_RANGE_DEG,
    YAW_RANGE_DEG,
    closed_joint_state,
    fit_distance,
    look_at,
    posed_bbox,
    sample_camera_pose,
    sample_joint_state,
    sample_open_joint_state,
    viewing_direction,
)

FOV_Y = np.radians(45.0)
ASPECT = 4.0 / 3.0

boxes = st.tuples(st.floats(0.15, 1.2), st.floats(0.15, 1.2), st.floats(0.15, 1.9)).map(
    lambda size: np.array([[-size[0] / 2, -size[1] / 2, 0.0], [size[0] / 2, size[1] / 2, size[2]]])
)


def project(X_OC, p_O, fov_y=FOV_Y, aspect=ASPECT):
    """Normalised image coordinates (−1..1 inside the frame) and depth of points."""
    p_C = (p_O - X_OC[:3, 3]) @ X_OC[:3, :3]
    tan_y = np.tan(fov_y / 2)
    return p_C[:, 0] / p_C[:, 2] / (tan_y * aspect), p_C[:, 1] / p_C[:, 2] / tan_y, p_C[:, 2]


@settings(max_examples=60, deadline=None)
@given(bbox=boxes, seed=st.integers(0, 2**31))
def test_camera_pose_follows_the_papers_ranges_and_sees_the_whole_object(bbox, seed):
    X_OC = sample_camera_pose(np.random.default_rng(seed), bbox)
    R, p = X_OC[:3, :3], X_OC[:3, 3]
    assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0)
    centre = bbox.mean(axis=0)
    offset = p - centre
    distance = np.linalg.norm(offset)
    yaw = np.degrees(np.arctan2(offset[1], offset[0]))
    elevation = np.degrees(np.arcsin(offset[2] / distance))
    assert YAW_RANGE_DEG[0] - 1e-6 <= yaw <= YAW_RANGE_DEG[1] + 1e-6
    assert ELEVATION_RANGE_DEG[0] - 1e-6 <= elevation <= ELEVATION_RANGE_DEG[1] + 1e-6
    assert distance >= DISTANCE_RANGE[0] - 1e-9
    if fit_distance(bbox, offset / distance) <= DISTANCE_RANGE[1]:
        assert distance <= DISTANCE_RANGE[1] + 1e-9
    # Drake camera convention: z forward onto the centre, x right (horizontal), y down.
    assert np.allclose(R[:, 2], -offset / distance)
    assert abs(R[2, 0]) < 1e-9 and R[2, 1] < 0
    corners = np.array([[bbox[i, 0], bbox[j, 1], bbox[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    u, v, depth = project(X_OC, corners)
    assert np.all(depth > 0) and np.all(np.abs(u) <= 1.0) and np.all(np.abs(v) <= 1.0)


def test_front_view_looks_along_minus_x():
    X_OC = look_at([2.0, 0.0, 0.5], [0.0, 0.0, 0.5])
    assert np.allclose(X_OC[:3, :3], [[0, 0, -1], [1, 0, 0], [0, -1, 0]])
    assert np.allclose(viewing_direction(0.0, 0.0), [1, 0, 0])


def test_yaw_covers_both_sides_of_the_front():
    rng = np.random.default_rng(0)
    bbox = np.array([[-0.2, -0.3, 0.0], [0.2, 0.3, 0.4]])
    yaws = [np.degrees(np.arctan2(*sample_camera_pose(rng, bbox)[[1, 0], 3] - [0, 0])) for _ in range(200)]
    assert min(yaws) < -45 and max(yaws) > 45


METADATA = {
    "joints": [
        {"name": "door_0_hinge", "type": "revolute", "lower": 0.0, "upper": 2.0, "closed_position": 0.0},
        {"name": "drawer_0_slide", "type": "prismatic", "lower": 0.0, "upper": 0.4, "closed_position": 0.0},
        {"name": "door_1_hinge", "type": "revolute", "lower": 0.0, "upper": 1.5, "closed_position": 0.0},
    ]
}


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_open_joint_states_are_within_limits_and_open_something(seed):
    state = sample_open_joint_state(METADATA, np.random.default_rng(seed), min_fraction=0.1)
    opened = 0
    for joint in METADATA["joints"]:
        q = state[joint["name"]]
        assert joint["lower"] <= q <= joint["upper"]
        if q > 0:
            assert q >= 0.1 * joint["upper"] - 1e-12
            opened += 1
    assert opened >= 1


def test_joint_state_sampler_mixes_closed_and_open_states():
    rng = np.random.default_rng(1)
    states = [sample_joint_state(METADATA, rng, closed_probability=0.3) for _ in range(400)]
    closed = sum(all(q == 0.0 for q in s.values()) for s in states)
    assert 80 < closed < 160
    assert closed_joint_state(METADATA) == {j["name"]: 0.0 for j in METADATA["joints"]}
    opened_per_joint = [sum(s[j["name"]] > 0 for s in states) for j in METADATA["joints"]]
    assert min(opened_per_joint) > 100  # Every part gets opened, not just the first.


def test_posed_bbox_follows_opening_parts():
    door = {
        "name": "door_0_hinge",
        "type": "revolute",
        "origin": [0.2, 0.2, 0.0],
        "axis": [0.0, 0.0, 1.0],
        "lower": 0.0,
        "upper": 2.0,
        "closed_position": 0.0,
    }
    drawer = {
        "name": "drawer_0_slide",
        "type": "prismatic",
        "origin": [0.2, 0.0, 0.5],
        "axis": [1.0, 0.0, 0.0],
        "lower": 0.0,
        "upper": 0.3,
        "closed_position": 0.0,
    }
    metadata = {
        "bbox": {"min": [-0.2, -0.2, 0.0], "max": [0.22, 0.2, 0.6]},
        "joints": [door, drawer],
        "parts": [
            {"joint": "door_0_hinge", "bbox": {"min": [0.2, -0.2, 0.0], "max": [0.22, 0.2, 0.4]}},
            {"joint": "drawer_0_slide", "bbox": {"min": [-0.15, -0.2, 0.4], "max": [0.22, 0.2, 0.6]}},
        ],
    }
    assert np.allclose(posed_bbox(metadata, {}), [[-0.2, -0.2, 0.0], [0.22, 0.2, 0.6]])
    opened = posed_bbox(metadata, {"door_0_hinge": np.pi / 2, "drawer_0_slide": 0.3})
    # The 0.4 m door hinged at y = +0.2 swings out to x = 0.2 + 0.4; the drawer to 0.52.
    assert np.isclose(opened[1][0], 0.6, atol=1e-6) and opened[1][0] > 0.52
    assert np.allclose(opened[0], [-0.2, -0.2, 0.0]) and np.isclose(opened[1][2], 0.6)
