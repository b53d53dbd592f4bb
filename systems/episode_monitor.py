"""Watches an episode's contacts and joint motion, for scoring.

Every `period` seconds it reads the plant's contact results, the object's state and the
planner's phase, and accumulates in its (abstract) state: which movable parts the gripper
pads touch when the actuation starts, whether that contact is kept through the actuation
(gaps shorter than `max_contact_gap` are forgiven: point contact chatters), how far the target
joint opened (+q, the object metadata's convention) and how far it closed, contact between the
robot and the object's fixed parts, and the deepest penetration seen. `aograsp_drake.scoring`
turns this record into an outcome. It also records how the pads press on the object at the end
of the close (`pad_wedge_angle_deg`, a diagnostic of why a grasp holds or slips; nothing
scores or plans with it). With retries (the planner's `attempt` input counts them) each
attempt gets a fresh record; the ones before stay in `previous_attempts`.
"""

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults
from pydrake.systems.framework import LeafSystem

from aograsp_drake.systems.grasp_planner import Phase


@dc.dataclass
class PartInfo:
    link: str
    joint: str
    joint_type: str  # revolute | prismatic
    body_index: int
    position_index: int  # index into the object model instance's positions


def pad_wedge_angle_deg(normal_left_W: np.ndarray | None, normal_right_W: np.ndarray | None) -> float:
    """How far (deg) the two pads' contact normals (each from the object into the pad) are
    from opposite: near 0 when the pads press on parallel faces from either side (a pinch
    that holds), near 90 when they press on two faces of one edge or corner (a wedge that
    squeezes the part out between them); nan when either pad has no contact."""
    if normal_left_W is None or normal_right_W is None:
        return float("nan")
    left = np.asarray(normal_left_W, float) / np.linalg.norm(normal_left_W)
    right = np.asarray(normal_right_W, float) / np.linalg.norm(normal_right_W)
    return float(np.degrees(np.arccos(np.clip(-left @ right, -1.0, 1.0))))


@dc.dataclass
class EpisodeRecord:
    target_part: str = ""
    parts_touched_at_start: list = dc.field(default_factory=list)
    q_target_start: float = float("nan")
    q_target_now: float = float("nan")
    # The furthest the target joint moved from its start toward open (+q) and toward closed (-q).
    max_target_opening: float = 0.0
    max_target_closing: float = 0.0
    contact_samples: int = 0
    contact_lost_samples: int = 0
    longest_contact_gap: float = 0.0
    current_gap: float = 0.0
    contact_at_end: bool = False
    touched_fixed_parts: bool = False
    max_penetration: float = 0.0
    # At the close's last sample: how far the pads' contact normals are from opposite (see
    # pad_wedge_angle_deg); nan when a pad touched nothing of the object.
    pad_wedge_angle_deg: float = float("nan")
    actuation_started: bool = False
    actuation_finished: bool = False
    attempt: int = 1
    previous_attempts: list = dc.field(default_factory=list)  # EpisodeRecords of earlier attempts


class EpisodeMonitor(LeafSystem):
    def __init__(
        self,
        parts: list[PartInfo],
        gripper_body_indices: list[int],
        robot_body_indices: list[int],
        fixed_object_body_indices: list[int],
        target_part: str = "",
        period: float = 0.01,
        pad_body_indices: tuple[int, int] | None = None,
    ):
        """`pad_body_indices`: the (left, right) finger bodies (each carries its pad), whose
        contacts with the object give `pad_wedge_angle_deg` (None: not recorded)."""
        LeafSystem.__init__(self)
        self._parts = {part.body_index: part for part in parts}
        self._gripper = set(int(i) for i in gripper_body_indices)
        self._robot = set(int(i) for i in robot_body_indices)
        self._fixed = set(int(i) for i in fixed_object_body_indices)
        self._pads = tuple(int(i) for i in pad_body_indices) if pad_body_indices is not None else ()
        self._requested_target = target_part
        self._period = period
        self._contacts = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults())
        )
        nq = len(parts)
        self._object_state = self.DeclareVectorInputPort("object.state", 2 * nq) if nq else None
        self._phase = self.DeclareVectorInputPort("phase", 1)
        self._attempt = self.DeclareVectorInputPort("attempt", 1)
        self._record_index = self.DeclareAbstractState(AbstractValue.Make(EpisodeRecord()))
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, 0.0, self._update)
        self.DeclareAbstractOutputPort(
            "record", lambda: AbstractValue.Make(EpisodeRecord()), self._calc_record
        )

    def _touched(self, contacts: ContactResults) -> tuple[set, bool, float]:
        """Movable part bodies touched by the pads, whether the robot touches a fixed part, depth."""
        parts, fixed, depth = set(), False, 0.0
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            a, b = int(info.bodyA_index()), int(info.bodyB_index())
            depth = max(depth, float(info.point_pair().depth))
            for robot_body, other in ((a, b), (b, a)):
                if robot_body in self._gripper and other in self._parts:
                    parts.add(other)
                if robot_body in self._robot and other in self._fixed:
                    fixed = True
        return parts, fixed, depth

    def _pad_normals(self, contacts: ContactResults) -> list:
        """Per pad body: the force-weighted mean contact normal from the object into it (W)."""
        sums = {pad: np.zeros(3) for pad in self._pads}
        for i in range(contacts.num_point_pair_contacts()):
            info = contacts.point_pair_contact_info(i)
            a, b = int(info.bodyA_index()), int(info.bodyB_index())
            # nhat_BA_W points from B into A.
            for pad, other, sign in ((a, b, 1.0), (b, a, -1.0)):
                if pad in sums and (other in self._parts or other in self._fixed):
                    force = float(np.linalg.norm(info.contact_force()))
                    sums[pad] += sign * force * np.asarray(info.point_pair().nhat_BA_W)
        return [total if np.linalg.norm(total) > 1e-9 else None for total in sums.values()]

    def _update(self, context, state) -> None:
        record: EpisodeRecord = dc.replace(context.get_abstract_state(self._record_index).get_value())
        attempt = int(self._attempt.Eval(context)[0])
        if attempt > record.attempt:
            record = EpisodeRecord(attempt=attempt, previous_attempts=[*record.previous_attempts, record])
        phase = Phase(int(self._phase.Eval(context)[0]))
        contacts = self._contacts.Eval(context)
        touched, fixed, depth = self._touched(contacts)
        if phase == Phase.CLOSE and self._pads:
            record.pad_wedge_angle_deg = pad_wedge_angle_deg(*self._pad_normals(contacts))
        record.touched_fixed_parts |= fixed
        record.max_penetration = max(record.max_penetration, depth)
        q_object = self._object_state.Eval(context)[: len(self._parts)] if self._object_state else np.zeros(0)
        if phase == Phase.ACTUATE and not record.actuation_started:
            record.actuation_started = True
            record.parts_touched_at_start = sorted(self._parts[b].link for b in touched)
            target = self._choose_target(touched)
            if target is not None:
                record.target_part = target.link
                record.q_target_start = float(q_object[target.position_index])
        target = next((p for p in self._parts.values() if p.link == record.target_part), None)
        if phase == Phase.ACTUATE and target is not None:
            record.q_target_now = float(q_object[target.position_index])
            moved = record.q_target_now - record.q_target_start
            record.max_target_opening = max(record.max_target_opening, moved)
            record.max_target_closing = max(record.max_target_closing, -moved)
            record.contact_samples += 1
            if target.body_index in touched:
                record.current_gap = 0.0
            else:
                record.contact_lost_samples += 1
                record.current_gap += self._period
                record.longest_contact_gap = max(record.longest_contact_gap, record.current_gap)
            record.contact_at_end = target.body_index in touched
        if phase in (Phase.RELEASE, Phase.DONE) and record.actuation_started:
            record.actuation_finished = True
        state.get_mutable_abstract_state(self._record_index).set_value(record)

    def _choose_target(self, touched: set) -> PartInfo | None:
        if self._requested_target:
            return next((p for p in self._parts.values() if p.link == self._requested_target), None)
        candidates = [self._parts[b] for b in sorted(touched)]
        return candidates[0] if candidates else None

    def parts(self) -> list[PartInfo]:
        return list(self._parts.values())

    def _calc_record(self, context, output) -> None:
        output.set_value(context.get_abstract_state(self._record_index).get_value())
