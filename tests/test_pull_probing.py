"""A sliding door (its part moves along its own face): pulling along the surface normal, as the
proposal plans, does not move it; probing the directions in the plane of its surface does. And
the probes' rules, on the planner alone: the planned direction keeps its force while a probe
pulls across (a lift-up door it held up must not fall shut), and a direction settles only on
motion along it. A drawer held shut harder than the usual pull opens only in the pull's second,
stronger round."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator
from test_grasp_planner import ALONE, _fixed_inputs

from aograsp_drake.diagram import MakeEpisodeDiagram
from aograsp_drake.gripper_model import travel_from_opening
from aograsp_drake.plant_assembly import MakeArmControllerPlant
from aograsp_drake.scenario import Scenario
from aograsp_drake.systems.grasp_planner import GraspPlanner, Phase, PlanState, in_plane_directions_G
from aograsp_drake.systems.grasp_proposer import WorldGraspProposal
from aograsp_drake.vocabulary import Outcome
from tests.conftest import own_object_scenario

DOOR_X, DOOR_Z = 0.35, 0.5  # the 2 cm panel's centre; its face toward the robot at x = 0.36
BAR_X = 0.395  # a vertical 2 x 2 cm bar handle 2.5 cm in front of the face


def _box(name: str, size, offset=(0.0, 0.0, 0.0), visual: bool = True) -> str:
    geometry = f"<geometry><box><size>{' '.join(map(str, size))}</size></box></geometry>"
    pose = f"<pose>{' '.join(map(str, offset))} 0 0 0</pose>"
    shape = f'<collision name="{name}">{pose}{geometry}</collision>'
    return shape + (f'<visual name="{name}">{pose}{geometry}</visual>' if visual else "")


def _panel_on_slide_sdf(axis=(0, 1, 0), dynamics="<damping>20.0</damping>") -> str:
    """The 2 cm panel with its bar handle on a prismatic joint along `axis` (world)."""
    return f"""<?xml version="1.0"?>
<sdf version="1.9"><model name="sliding_door">
  <link name="base"/>
  <link name="door">
    <pose>{DOOR_X} 0 {DOOR_Z} 0 0 0</pose>
    <inertial><mass>2.0</mass><inertia><ixx>0.03</ixx><iyy>0.02</iyy><izz>0.02</izz></inertia></inertial>
    {_box("panel", (0.02, 0.3, 0.3))}
    {_box("bar", (0.02, 0.02, 0.16), (BAR_X - DOOR_X, 0.0, 0.0))}
    {_box("post_top", (0.025, 0.01, 0.01), (0.0225, 0.0, 0.07), visual=False)}
    {_box("post_bottom", (0.025, 0.01, 0.01), (0.0225, 0.0, -0.07), visual=False)}
  </link>
  <joint name="slide" type="prismatic"><parent>base</parent><child>door</child>
    <axis><xyz>{" ".join(map(str, axis))}</xyz><limit><lower>0</lower><upper>0.3</upper></limit>
    <dynamics>{dynamics}</dynamics></axis></joint>
</model></sdf>
"""


def _panel_on_slide_scenario(tmp_path, axis=(0, 1, 0), dynamics="<damping>20.0</damping>") -> Scenario:
    joint = {"name": "slide", "type": "prismatic", "axis": list(axis), "origin": [DOOR_X, 0, DOOR_Z]}
    metadata = {
        "joints": [dict(joint, lower=0.0, upper=0.3)],
        "parts": [{"link": "door", "joint": "slide", "kind": "door", "handles": []}],
        "bbox": {"min": [0.34, -0.15, 0.35], "max": [0.405, 0.15, 0.65]},
    }
    return own_object_scenario(tmp_path, "door", _panel_on_slide_sdf(axis, dynamics), metadata)


def _scenario(tmp_path, probe_in_plane: bool) -> Scenario:
    """A sliding door: the panel slides along its own face (world y)."""
    scenario = _panel_on_slide_scenario(tmp_path)
    scenario.planner.probe_in_plane = probe_in_plane
    return scenario


def _pull_the_bar(scenario: Scenario) -> tuple[float, Phase]:
    """Grasps the bar (fingers closing across it, along y) and pulls along the surface normal
    (+x, toward the robot) as planned; returns the door's travel and the phase reached."""
    R_WG = RotationMatrix(np.column_stack([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))
    X_WG = RigidTransform(R_WG, [BAR_X, 0.0, DOOR_Z])
    proposal = WorldGraspProposal(X_WG, np.array([0.0, 0.0, -1.0]), 1.0, 1.0, 0, X_WG.translation())
    diagram = MakeEpisodeDiagram(scenario, fixed_proposals=[proposal])
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    station = diagram.GetSubsystemByName("station")
    planner = diagram.GetSubsystemByName("planner")
    t = 0.0
    while t < 14.0:
        t += 0.1
        simulator.AdvanceTo(t)
        plan = planner.GetOutputPort("plan").Eval(planner.GetMyContextFromRoot(context))
        if plan.phase in (Phase.RELEASE, Phase.DONE):
            break
    q_door = station.GetOutputPort("object.state").Eval(station.GetMyContextFromRoot(context))[0]
    return float(q_door), plan


@pytest.mark.parametrize("probe_in_plane", [False, True], ids=["planned_direction", "probing"])
def test_a_sliding_door_opens_only_when_the_pull_probes_in_plane(tmp_path, probe_in_plane):
    travel, plan = _pull_the_bar(_scenario(tmp_path, probe_in_plane))
    assert plan.phase == Phase.RELEASE, plan.reason  # grasped and pulled to the end
    if not probe_in_plane:
        assert abs(travel) < 0.01  # along the normal the door cannot move
        assert plan.probes == 0
    else:
        assert travel > 0.05  # the scenario's prismatic success threshold
        # It settled on the in-plane direction that opens the door, world +y (the first or the
        # second probe: the executed grasp may be the proposal turned 180° about its approach).
        assert plan.probes in (1, 2) and not plan.pull_stuck
        assert np.allclose(plan.X_WG.rotation() @ plan.pull_direction_G, [0.0, 1.0, 0.0], atol=0.2)


# A drawer held shut by a preloaded spring: 50 N at q = 0 (200 N/m, its rest 25 cm behind the
# stop), more than the pull's 40 N at a standstill, less than twice that.
STIFF_DRAWER = "".join(
    [
        "<damping>20.0</damping>",
        "<spring_reference>-0.25</spring_reference>",
        "<spring_stiffness>200</spring_stiffness>",
    ]
)


@pytest.mark.parametrize("stuck_pull_force_scale", [1.0, 2.0], ids=["one_round", "second_round_2x"])
def test_a_drawer_held_shut_harder_than_the_pull_opens_in_the_second_round(tmp_path, stuck_pull_force_scale):
    """Pulled along the drawer's rail (the surface normal), as planned: the usual force and the
    probes leave it shut; the second round at twice the force opens it past 5 cm."""
    scenario = _panel_on_slide_scenario(tmp_path, axis=(1, 0, 0), dynamics=STIFF_DRAWER)
    scenario.object.hinge_friction = 0.0
    scenario.planner.stuck_pull_force_scale = stuck_pull_force_scale
    travel, plan = _pull_the_bar(scenario)
    assert plan.phase == Phase.RELEASE, plan.reason
    if stuck_pull_force_scale == 1.0:
        assert abs(travel) < 0.005 and plan.pull_stuck and not plan.escalated
    else:
        assert travel > 0.05 and plan.escalated and not plan.pull_stuck


# A drawer on a spring (800 N/m from q = 0): it gives at once, and the usual pull holds it about
# 4 cm out, short of the 5 cm threshold; one and a half times the force, about 6 cm.
SPRUNG_DRAWER = (
    "<damping>20.0</damping><spring_reference>0</spring_reference><spring_stiffness>800</spring_stiffness>"
)


@pytest.mark.parametrize("stall_window", [0.0, 0.5], ids=["no_stall_step", "stall_step"])
def test_a_drawer_that_gives_and_stalls_short_opens_with_the_stall_step(tmp_path, stall_window):
    """The pull settles on the rail (the drawer gave 2 cm within the first second), then the
    drawer stalls against its spring; with stall_window > 0 the pull goes on at
    stuck_pull_force_scale (1.5) times the force and opens it past 5 cm."""
    scenario = _panel_on_slide_scenario(tmp_path, axis=(1, 0, 0), dynamics=SPRUNG_DRAWER)
    scenario.object.hinge_friction = 0.0
    scenario.planner.stall_window = stall_window
    travel, plan = _pull_the_bar(scenario)
    assert plan.phase == Phase.RELEASE, plan.reason
    assert plan.probes == 0 and not plan.pull_stuck  # it settled on the planned direction
    if stall_window == 0.0:
        assert 0.02 < travel < 0.05 and not plan.escalated
    else:
        assert travel > 0.05 and plan.escalated


@pytest.mark.parametrize(
    "planned_G",
    [(0.0, 0.0, -1.0), (0.0, 1.0, 0.0), (0.0, -0.96, 0.28), (0.6, 0.0, -0.8), (0.3, 0.3, 0.9)],
    ids=["back_along_approach", "along_closing_axis", "edge_grasp", "tilted", "forward"],
)
def test_probe_directions_lie_in_the_plane_across_the_planned_pull(planned_G):
    planned = np.asarray(planned_G) / np.linalg.norm(planned_G)
    directions = in_plane_directions_G(planned)
    assert len(directions) == 4
    for direction in directions:
        assert np.linalg.norm(direction) == pytest.approx(1.0)
        # Across the planned pull, never back along it: an edge grasp already pulls along ±y_G,
        # and probing -y_G there shut a box flap that had opened up to its stop.
        assert abs(direction @ planned) < 1e-9
    u, minus_u, v, minus_v = directions
    assert np.allclose(minus_u, -u) and np.allclose(minus_v, -v)
    assert abs(u @ v) < 1e-9


def test_probe_directions_for_a_face_pull_are_the_pads_axes():
    # The sliding door's case: pulling back along the approach, the probes are ±y_G, then ±x_G.
    directions = in_plane_directions_G(np.array([0.0, 0.0, -1.0]))
    assert np.allclose(directions[0], [0.0, 1.0, 0.0]) and np.allclose(directions[1], [0.0, -1.0, 0.0])
    assert np.allclose(np.abs(directions[2]), [1.0, 0.0, 0.0])


# ---- the planner alone, pulling: its inputs fixed, the hand held still ----------------------

PLANNED_G = np.array([0.0, 0.0, -1.0])  # back along the approach


def _planner_at_home(**changes) -> tuple[GraspPlanner, np.ndarray]:
    """The planner with ALONE's settings (and `changes` to them), and the home posture."""
    scenario = Scenario()
    home = np.asarray(scenario.robot.initial_positions, float)
    params = dataclasses.replace(ALONE, **changes)
    return GraspPlanner(MakeArmControllerPlant(scenario.robot.base_pose), home, params), home


@pytest.fixture(scope="module")
def pulling_planner():
    return _planner_at_home()


def _one_round(p) -> float:
    """How long a pull that nothing moves takes over the planned direction and its probes."""
    return p.pull_probe_time + len(in_plane_directions_G(PLANNED_G)) * p.probe_time


def _pulling_context(planner, q, probes=0, moved_W=np.zeros(3), planned_G=PLANNED_G, **plan_fields):
    """The planner at the start of a pull (probes = 0), or of probe `probes` (its direction from
    in_plane_directions_G) with the hand `moved_W` from where that probe started; `plan_fields`
    set the rest of its PlanState (e.g. the attempt's pull_force_scale; probe_start=-1.0: a pull
    already settled)."""
    context = _fixed_inputs(planner, [], [], q)
    X_WG = planner._fk(q)
    pull_G = planned_G if probes == 0 else in_plane_directions_G(planned_G)[probes - 1]
    fields = dict(
        phase=Phase.ACTUATE,
        X_WG=X_WG,
        q_grasp=np.array(q),
        direction_G=planned_G,
        pull_direction_G=pull_G,
        actuation_start=0.0,
        p_WG_actuation_start=X_WG.translation(),
        probes=probes,
        probe_start=0.0,
        p_WG_probe_start=X_WG.translation() - np.asarray(moved_W, float),
    )
    context.SetAbstractState(0, PlanState(**(fields | plan_fields)))
    return context


def _command(planner, context):
    return planner.GetOutputPort("command").Eval(context)


def test_while_a_probe_pulls_across_the_planned_direction_keeps_its_force(pulling_planner):
    planner, q = pulling_planner
    p = planner.params()
    assert p.probe_hold_force > 0.0
    context = _pulling_context(planner, q)
    simulator = Simulator(planner, context)
    # The planned pull alone (a velocity servo along it, no feed-forward force) ...
    simulator.AdvanceTo(0.5 * p.pull_probe_time)
    assert np.allclose(_command(planner, context).wrench_G, 0.0)
    # ... has not moved the (still) hand after pull_probe_time: the first probe pulls across,
    # and the planned direction keeps probe_hold_force as a feed-forward force.
    simulator.AdvanceTo(p.pull_probe_time + 0.05)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.probes == 1
    command = _command(planner, context)
    np.testing.assert_allclose(command.wrench_G[3:], p.probe_hold_force * PLANNED_G, atol=1e-9)
    np.testing.assert_allclose(command.wrench_G[:3], 0.0)
    servo_W = command.V_WD[3:] / np.linalg.norm(command.V_WD[3:])
    probe_W = plan.X_WG.rotation() @ in_plane_directions_G(PLANNED_G)[0]
    np.testing.assert_allclose(servo_W, probe_W, atol=1e-6)
    # When no direction gives, the pull goes back to the planned one, and the hold ends: a
    # second round at stuck_pull_force_scale, then (nothing gave again) stuck.
    one_round = _one_round(p)
    simulator.AdvanceTo(one_round + 0.05)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert p.stuck_pull_force_scale > 1.0 and plan.escalated and not plan.pull_stuck
    assert np.allclose(_command(planner, context).wrench_G, 0.0)
    simulator.AdvanceTo(2 * one_round + 0.05)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.pull_stuck
    assert np.allclose(_command(planner, context).wrench_G, 0.0)


def test_the_hold_never_presses_down(pulling_planner):
    """A lid whose planned pull points out and down: the hold keeps the outward part only, so it
    does not press the lid shut while a probe lifts it."""
    planner, q = pulling_planner
    p = planner.params()
    R_WG = planner._fk(q).rotation()
    out_and_down_W = np.array([1.0, 0.0, -1.0]) / np.sqrt(2.0)
    planned_G = R_WG.inverse() @ out_and_down_W
    context = _pulling_context(planner, q, probes=1, planned_G=planned_G)
    Simulator(planner, context).AdvanceTo(0.5 * p.probe_time)
    hold_W = R_WG @ _command(planner, context).wrench_G[3:]
    np.testing.assert_allclose(
        hold_W, p.probe_hold_force * np.array([out_and_down_W[0], 0.0, 0.0]), atol=1e-9
    )


@pytest.mark.parametrize("along_probe", [True, False], ids=["moved_along_it", "moved_across_it"])
def test_a_probe_settles_only_when_the_hand_moved_along_it(pulling_planner, along_probe):
    planner, q = pulling_planner
    p = planner.params()
    R_WG = planner._fk(q).rotation()
    probe_W = R_WG @ in_plane_directions_G(PLANNED_G)[0]
    # Across: along the planned pull's axis, as a lift-up door falling shut under its weight
    # carries the hand (the old rule took any 2 cm of motion).
    across_W = R_WG @ PLANNED_G
    moved_W = 1.5 * p.min_pull_progress * (probe_W if along_probe else across_W)
    context = _pulling_context(planner, q, probes=1, moved_W=moved_W)
    Simulator(planner, context).AdvanceTo(p.probe_time + 0.05)
    plan = planner.GetOutputPort("plan").Eval(context)
    if along_probe:
        assert plan.probes == 1 and plan.probe_start < 0.0  # settled on it
        np.testing.assert_allclose(R_WG @ plan.pull_direction_G, probe_W, atol=0.05)
    else:
        assert plan.probes == 2 and plan.probe_start > 0.0  # the next probe is under way
        np.testing.assert_allclose(plan.pull_direction_G, in_plane_directions_G(PLANNED_G)[1], atol=1e-9)


def test_after_a_part_that_did_not_give_the_retry_pulls_harder():
    """A pull that no probe moved goes on for the rest of its time, as with one attempt, and then
    ends the attempt `not_actuated`; the next attempt pulls with retry_pull_force_scale times the
    force (the servo's damping and the probes' hold), and a second such attempt does not raise
    it again."""
    planner, home = _planner_at_home(max_attempts=3, retry_pull_force_scale=2.0, stuck_pull_force_scale=1.0)
    params = planner.params()
    context = _pulling_context(planner, home)
    before = _command(planner, context)
    # The pull's time: actuation_duration, plus that of the directions that did not give.
    pull_end = params.actuation_duration + _one_round(params)
    simulator = Simulator(planner, context)
    simulator.AdvanceTo(_one_round(params) + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.pull_stuck and plan.phase == Phase.ACTUATE and not plan.attempts
    simulator.AdvanceTo(pull_end + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.attempts[-1][1] == Outcome.NOT_ACTUATED and plan.retrying
    assert plan.pull_force_scale == 2.0
    # A retry that does not give either keeps twice the force: the scale is not compounded.
    second = _pulling_context(planner, home, attempt=2, pull_force_scale=2.0)
    Simulator(planner, second).AdvanceTo(pull_end + 0.1)
    plan = planner.GetOutputPort("plan").Eval(second)
    assert plan.attempts[-1][1] == Outcome.NOT_ACTUATED and plan.retrying
    assert plan.pull_force_scale == 2.0
    # The same still hand at the start of the retry's pull: twice the force along -z_G.
    after = _command(planner, _pulling_context(planner, home, pull_force_scale=2.0))
    speed_G = planner._fk(home).rotation().inverse() @ after.V_WD[3:]
    np.testing.assert_allclose(after.damping_G[3:] * speed_G, 2.0 * before.damping_G[3:] * speed_G, atol=1e-9)
    assert after.damping_G[5] * params.pull_speed == pytest.approx(
        2.0 * params.pull_damping * params.pull_speed
    )
    probing = _pulling_context(planner, home, probes=1, pull_force_scale=2.0)
    hold_G = _command(planner, probing).wrench_G[3:]
    np.testing.assert_allclose(hold_G, 2.0 * params.probe_hold_force * PLANNED_G, atol=1e-9)


def test_a_pull_that_no_direction_moved_is_tried_again_harder_before_it_ends():
    """With stuck_pull_force_scale = 2, a pull whose planned direction and probes all failed
    goes round once more at twice the force; only when that fails too is it `not_actuated`."""
    planner, home = _planner_at_home(max_attempts=2, stuck_pull_force_scale=2.0)
    params = planner.params()
    context = _pulling_context(planner, home)
    before = _command(planner, context)
    one_round = _one_round(params)
    simulator = Simulator(planner, context)
    simulator.AdvanceTo(one_round + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.escalated and plan.probes == 0 and not plan.attempts
    np.testing.assert_allclose(plan.pull_direction_G, PLANNED_G)
    after = _command(planner, context)
    assert after.damping_G[5] == pytest.approx(2.0 * params.pull_damping)
    assert before.damping_G[5] == pytest.approx(params.pull_damping)
    simulator.AdvanceTo(2 * one_round + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.pull_stuck and not plan.attempts  # stuck: the planned direction, to the pull's end
    simulator.AdvanceTo(params.actuation_duration + 2 * one_round + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.attempts[-1][1] == Outcome.NOT_ACTUATED


@pytest.mark.parametrize("moved_fraction, gave_way", [(1.5, True), (0.5, False)])
def test_a_part_that_gives_after_every_direction_failed_is_not_abandoned(moved_fraction, gave_way):
    """With attempts left, a pull that got stuck is judged at its end: a hand that has moved
    min_pull_progress since (a flap that gives late) ends the episode as executed, as with one
    attempt; one that has not ends the attempt `not_actuated`, and the next one follows."""
    planner, home = _planner_at_home(max_attempts=3)
    params = planner.params()
    X_WG = planner._fk(home)
    moved_W = X_WG.rotation() @ PLANNED_G * moved_fraction * params.min_pull_progress
    context = _pulling_context(
        planner, home, probe_start=-1.0, pull_stuck=True, p_WG_stuck=X_WG.translation() - moved_W
    )
    Simulator(planner, context).AdvanceTo(params.actuation_duration + params.release_time + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    if gave_way:
        assert plan.phase == Phase.DONE and plan.attempts == [(-1, "")] and not plan.retrying
    else:
        assert plan.attempts == [(-1, Outcome.NOT_ACTUATED)] and plan.retrying


def test_a_settled_pull_that_stalls_goes_on_harder_once():
    """Stall windows along a settled pull (the planner alone, its hand held still): a window in
    which the hand moved stall_progress or more changes nothing; the next, in which it stood
    still, raises the force to stuck_pull_force_scale for the rest of the pull."""
    planner, home = _planner_at_home(stall_window=0.5, stall_progress=0.01, stuck_pull_force_scale=1.5)
    params = planner.params()
    X_WG = planner._fk(home)
    moved_W = X_WG.rotation() @ PLANNED_G * 1.5 * params.stall_progress
    context = _pulling_context(
        planner, home, probe_start=-1.0, stall_start=0.0, p_WG_stall_start=X_WG.translation() - moved_W
    )
    before = _command(planner, context)
    simulator = Simulator(planner, context)
    simulator.AdvanceTo(params.stall_window + 0.05)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert not plan.escalated and plan.stall_start > 0.0  # it moved: a new window began
    simulator.AdvanceTo(2 * params.stall_window + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    assert plan.escalated and not plan.pull_stuck and not plan.attempts
    assert _command(planner, context).damping_G[5] == pytest.approx(1.5 * before.damping_G[5])


def _pads_apart(planner, context, opening: float) -> None:
    """The gripper still, its pads `opening` metres apart."""
    travel = travel_from_opening(opening)
    planner.GetInputPort("gripper.state").FixValue(context, np.array([travel, travel, 0.0, 0.0]))


@pytest.mark.parametrize("opening, missed", [(0.0027, False), (0.0010, True)])
def test_a_close_on_a_thin_flap_is_not_missed(opening, missed):
    """A close that stalls with the pads 2.7 mm apart holds a thin flap (a 3 mm cardboard flap
    squeezed) and goes on to the pull; at 1 mm (the fingers' stop) it closed on nothing."""
    planner, home = _planner_at_home()
    context = _pulling_context(planner, home, phase=Phase.CLOSE, phase_start=0.0)
    _pads_apart(planner, context, opening)
    Simulator(planner, context).AdvanceTo(planner.params().close_min_time + 0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    if missed:
        assert plan.attempts == [(-1, Outcome.MISSED)]
    else:
        assert not plan.attempts and plan.phase == Phase.ACTUATE
        assert plan.close_opening == pytest.approx(opening)


@pytest.mark.parametrize("opening, slipped", [(0.0018, False), (0.0010, True)])
def test_a_thin_part_squeezed_in_the_pull_has_not_slipped(opening, slipped):
    """With attempts left, the pull ends `slipped` when the pads close up: a thin flap that the
    close ended on at 2.5 mm and the pull squeezes to 1.8 mm (below missed_opening, 2 mm) still
    holds; the pads closed to 1 mm (the fingers' stop) have lost it."""
    planner, home = _planner_at_home(max_attempts=3)
    assert planner.params().missed_opening == 0.002
    context = _pulling_context(planner, home, close_opening=0.0025)
    _pads_apart(planner, context, opening)
    Simulator(planner, context).AdvanceTo(0.1)
    plan = planner.GetOutputPort("plan").Eval(context)
    if slipped:
        assert plan.attempts == [(-1, Outcome.SLIPPED)] and plan.phase == Phase.RELEASE
    else:
        assert not plan.attempts and plan.phase == Phase.ACTUATE
