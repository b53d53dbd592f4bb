"""The floating-gripper labelling protocol on real-world-style library objects.

Grasps are built from the objects' metadata (handles, joints) or their collision geometry, so
the expected outcome follows from the geometry, not from a recorded label.
"""

import math

import numpy as np
import pytest
from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import Box
from pydrake.math import RigidTransform, RotationMatrix

from aograsp_drake.floating_gripper import FloatingGripperConfig, FloatingGripperLab
from aograsp_drake.grasping.handles import handle_grasp, joint_motion
from aograsp_drake.objects import resolve_object
from aograsp_drake.scenario import TaskConfig
from aograsp_drake.vocabulary import Outcome

CABINET = "cabinet_cylindrical_hinge_left"
OPEN_DEG = 40.0


@pytest.fixture(scope="module")
def cabinet():
    return resolve_object(CABINET)


@pytest.fixture(scope="module")
def cabinet_lab(cabinet):
    return FloatingGripperLab(cabinet)


@pytest.fixture(scope="module")
def open_cabinet_lab(cabinet):
    joint = cabinet.metadata["joints"][0]
    return FloatingGripperLab(cabinet, {joint["name"]: math.radians(OPEN_DEG)})


@pytest.fixture(scope="module")
def drawer():
    return resolve_object("drawer")


def _door(files):
    part = files.metadata["parts"][0]
    joint = next(j for j in files.metadata["joints"] if j["name"] == part["joint"])
    return part, joint, part["handles"][0]


def _translated(X_OG: RigidTransform, p_OG) -> RigidTransform:
    return RigidTransform(X_OG.rotation(), np.asarray(p_OG, float))


def test_config_nests_in_yaml_with_the_task_thresholds():
    config = yaml_load_typed(schema=FloatingGripperConfig, data="grip_force: 40.0\nstop_at_success: false\n")
    assert config.grip_force == 40.0 and config.stop_at_success is False
    assert config.revolute_success_deg == TaskConfig().revolute_success_deg == 10.0
    assert config.prismatic_success_m == TaskConfig().prismatic_success_m == 0.05
    assert config.time_step == 2e-3 and config.pull_stiffness == 1000.0


def test_handle_grasp_opens_the_closed_door(cabinet, cabinet_lab):
    part, joint, handle = _door(cabinet)
    result = cabinet_lab.run_trial(handle_grasp(handle))
    assert result.outcome == Outcome.SUCCESS and result.success, result
    assert (result.part_link, result.joint_name) == (part["link"], joint["name"])
    # The pull goes the opening way (+q) and stops soon after the threshold.
    assert math.radians(10.0) <= result.joint_displacement < math.radians(20.0)
    config = cabinet_lab.config
    assert 0.0 < result.sim_time < config.close_timeout + config.pull_duration
    assert set(result.phase_wall_times) == {"spawn", "close", "pull"}


def test_handle_grasp_pulls_the_drawer_out(drawer):
    part, joint, handle = _door(drawer)
    assert joint["type"] == "prismatic"
    result = FloatingGripperLab(drawer).run_trial(handle_grasp(handle))
    assert result.outcome == Outcome.SUCCESS, result
    assert result.part_link == part["link"]
    assert 0.05 <= result.joint_displacement < 0.1


def test_the_handle_grasp_moved_into_the_side_wall_collides(cabinet, cabinet_lab):
    _, _, handle = _door(cabinet)
    X_OG = RigidTransform(handle_grasp(handle))
    bbox_max = np.asarray(cabinet.metadata["bbox"]["max"])
    # TCP inside the +y side wall, 10 cm behind the front: the pads are in the wall.
    p_OG = [X_OG.translation()[0] - 0.1, bbox_max[1] - 0.009, X_OG.translation()[2]]
    result = cabinet_lab.run_trial(_translated(X_OG, p_OG))
    assert result.outcome == Outcome.COLLISION and not result.success
    assert result.sim_time == 0.0 and "pull" not in result.phase_wall_times
    assert cabinet_lab.is_colliding(_translated(X_OG, p_OG))
    assert not cabinet_lab.is_colliding(X_OG)


def test_a_grasp_in_free_space_in_front_of_the_door_misses(cabinet, cabinet_lab):
    _, _, handle = _door(cabinet)
    X_OG = RigidTransform(handle_grasp(handle))
    result = cabinet_lab.run_trial(_translated(X_OG, X_OG.translation() + [0.1, 0.0, 0.0]))
    assert result.outcome == Outcome.MISSED and not result.success
    assert result.sim_time == 0.0  # Nothing between the fingers: decided without simulating.


def test_pinching_the_fixed_top_panel_is_not_actuated(cabinet, open_cabinet_lab):
    """With the door open, pinch the carcass's top panel at its front edge (fingers above and
    below it, approaching into the cabinet): held, but nothing it holds can move."""
    wall = cabinet.metadata["params"]["wall"]
    bbox_min, bbox_max = (np.asarray(cabinet.metadata["bbox"][k]) for k in ("min", "max"))
    front_of_carcass = cabinet.metadata["params"]["depth"] / 2
    # Approach -x, fingers closing along z; y = +0.1 keeps the opened door (hinged at -y) clear.
    R_OG = RotationMatrix(np.column_stack([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]]))
    p_OG = [front_of_carcass - 0.015, 0.1, bbox_max[2] - wall / 2]
    assert bbox_min[1] < p_OG[1] < bbox_max[1]
    result = open_cabinet_lab.run_trial(RigidTransform(R_OG, p_OG))
    assert result.outcome == Outcome.NOT_ACTUATED and not result.success, result
    assert result.part_link == "" and result.sim_time > 0.0


def test_handle_and_door_edge_grasps_open_the_open_door_further(cabinet, open_cabinet_lab):
    part, joint, handle = _door(cabinet)
    X_OP = joint_motion(joint, math.radians(OPEN_DEG))
    result = open_cabinet_lab.run_trial(handle_grasp(handle, X_OP))
    assert result.outcome == Outcome.SUCCESS, result
    assert result.joint_displacement >= math.radians(10.0)

    # The door's free edge from its largest collision box (closed pose, door frame = O):
    # approach toward the hinge in the door's plane, fingers closing across its thickness.
    plant, inspector = open_cabinet_lab.plant, open_cabinet_lab.scene_graph.model_inspector()
    door = plant.GetBodyByName(part["link"])
    boxes = [
        (inspector.GetShape(g), inspector.GetPoseInFrame(g))
        for g in plant.GetCollisionGeometriesForBody(door)
        if isinstance(inspector.GetShape(g), Box)
    ]
    box, X_OBox = max(boxes, key=lambda b: np.prod(b[0].size()))
    axis, normal = np.asarray(joint["axis"]), np.asarray(handle["normal"])
    to_edge = np.cross(axis, normal)
    if to_edge @ (X_OBox.translation() - np.asarray(joint["origin"])) < 0:
        to_edge = -to_edge
    half_extent = np.abs(X_OBox.rotation().matrix().T @ to_edge) @ (box.size() / 2)
    # 15 cm above the handle's centre, clear of the bar; the TCP 15 mm in from the edge.
    p_OG = X_OBox.translation() + to_edge * (half_extent - 0.015) + np.array([0.0, 0.0, 0.15])
    R_OG = RotationMatrix(np.column_stack([np.cross(normal, -to_edge), normal, -to_edge]))
    result = open_cabinet_lab.run_trial(X_OP @ RigidTransform(R_OG, p_OG).GetAsMatrix4())
    assert result.outcome == Outcome.SUCCESS, result
    assert result.part_link == part["link"]


def test_a_too_weak_grip_slips_off_the_drawer_handle(drawer):
    _, _, handle = _door(drawer)
    lab = FloatingGripperLab(drawer, config=FloatingGripperConfig(grip_force=1.0))
    result = lab.run_trial(handle_grasp(handle))
    assert result.outcome == Outcome.SLIPPED and not result.success, result
    assert result.joint_displacement < 0.05


def test_the_same_grasp_gives_the_same_result(cabinet, cabinet_lab):
    _, _, handle = _door(cabinet)
    X_OG = RigidTransform(handle_grasp(handle)) @ RigidTransform(
        RotationMatrix.MakeZRotation(0.2), [0.0, 0.004, 0.01]
    )
    first, again = cabinet_lab.run_trials([X_OG, X_OG])
    fresh = FloatingGripperLab(cabinet).run_trial(X_OG)
    for other in (again, fresh):
        assert (other.outcome, other.part_link, other.sim_time) == (
            first.outcome,
            first.part_link,
            first.sim_time,
        )
        assert other.joint_displacement == first.joint_displacement
    assert first.outcome == Outcome.SUCCESS


def test_skipping_the_free_stroke_keeps_the_label(cabinet):
    _, _, handle = _door(cabinet)
    full = FloatingGripperLab(cabinet, config=FloatingGripperConfig(skip_free_stroke=False))
    skipped = FloatingGripperLab(cabinet)
    result_full, result_skipped = (
        full.run_trial(handle_grasp(handle)),
        skipped.run_trial(handle_grasp(handle)),
    )
    assert result_full.outcome == result_skipped.outcome == Outcome.SUCCESS
    assert abs(result_full.joint_displacement - result_skipped.joint_displacement) < math.radians(2.0)
    # The skipped stroke (~33 mm at 0.15 m/s) is simulated time saved.
    assert result_full.sim_time - result_skipped.sim_time > 0.1


def test_a_bad_pose_is_an_error_and_the_batch_goes_on(cabinet, cabinet_lab):
    _, _, handle = _door(cabinet)
    good = handle_grasp(handle)
    not_rigid = good.copy()
    not_rigid[:3, :3] *= 2.0
    results = cabinet_lab.run_trials([np.full((4, 4), np.nan), not_rigid, good])
    assert [r.outcome for r in results] == [Outcome.ERROR, Outcome.ERROR, Outcome.SUCCESS]
    assert "finite" in results[0].message and "rigid" in results[1].message


def test_a_pull_that_shuts_the_door_is_closed_instead(cabinet):
    """The same handle grasp on the open door, dragged along the arc backwards (toward closed):
    the joint moves past the threshold, but moving is not opening."""
    part, joint, handle = _door(cabinet)
    lab = FloatingGripperLab(
        cabinet, {joint["name"]: math.radians(OPEN_DEG)}, config=FloatingGripperConfig(pull_speed=-0.2)
    )
    result = lab.run_trial(handle_grasp(handle, joint_motion(joint, math.radians(OPEN_DEG))))
    assert result.outcome == Outcome.CLOSED_INSTEAD and not result.success, result
    assert result.joint_displacement <= -math.radians(10.0)
