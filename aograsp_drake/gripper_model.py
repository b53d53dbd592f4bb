"""Writes our Robotiq 2F-85 parallel-jaw model (URDF) from `gripper_geometry`.

The committed file `models/robotiq_2f85/robotiq_2f85.urdf` is this module's output; a test
checks that they agree, so the dimensions live in one place. Regenerate with
`python -m aograsp_drake.gripper_model`. No pydrake here.

Model: a rigid base (coupling + housing) whose frame is the mounting face (z toward the
fingertips), two fingers on prismatic joints along ±y, the right one coupled to the left by a
URDF <mimic> (Drake turns it into a coupler constraint; needs the SAP solver), one actuator on
the left finger. Joint position q is each finger's inward travel: 0 = fully open (85 mm
between the pads), MAX_TRAVEL = closed. A massless `tcp` link marks the frame G of
docs/conventions.md.
"""

from pathlib import Path

from aograsp_drake import gripper_geometry as gg
from aograsp_drake.paths import MODELS_DIR

URDF_PATH = MODELS_DIR / "robotiq_2f85" / "robotiq_2f85.urdf"
PACKAGE_URI = "package://aograsp_drake_models/robotiq_2f85/robotiq_2f85.urdf"
BASE_LINK = "robotiq_base"
TCP_LINK = "tcp"
LEFT_FINGER_JOINT = "left_finger_joint"
RIGHT_FINGER_JOINT = "right_finger_joint"
# The finger links (left: +y_G), each carrying its pad.
FINGER_BODIES = ("left_finger", "right_finger")
FINGER_ACTUATOR = "finger_motor"
# Pads stop 1 mm apart when closed on nothing: face-to-face box contact at zero distance
# makes FCL throw, and a real 2F-85 does not close fully flat either.
MAX_TRAVEL = gg.MAX_OPENING / 2 - 0.0005
PAD_FRICTION = (1.2, 1.0)  # static, dynamic: silicone pads.
BODY_FRICTION = (0.5, 0.4)
# Point-contact stiffness (N/m): a silicone pad gives about 1 mm under 100 N.
PAD_STIFFNESS = 1.0e5
BODY_STIFFNESS = 1.0e6
FINGER_MASS = 0.05
BASE_MASS = gg.MASS - 2 * FINGER_MASS


def opening_from_travel(q_left: float, q_right: float) -> float:
    """Distance between the pad faces (m) for the fingers' inward travels."""
    return gg.MAX_OPENING - q_left - q_right


def travel_from_opening(opening: float) -> float:
    """Each finger's inward travel that leaves `opening` metres between the pads."""
    return min(max((gg.MAX_OPENING - opening) / 2, 0.0), MAX_TRAVEL)


def _vec(values) -> str:
    return " ".join(f"{v:.6g}" for v in values)


def _box_inertia(mass, size):
    x, y, z = size
    return (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)


def _inertial(mass, size, xyz) -> str:
    ixx, iyy, izz = _box_inertia(mass, size)
    return (
        f'    <inertial>\n      <origin xyz="{_vec(xyz)}"/>\n      <mass value="{mass:.6g}"/>\n'
        f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>\n'
        "    </inertial>\n"
    )


def _box(name, size, xyz, rgba, friction, stiffness) -> str:
    geometry = f'<geometry><box size="{_vec(size)}"/></geometry>'
    visual = (
        f'    <visual name="{name}">\n      <origin xyz="{_vec(xyz)}"/>\n      {geometry}\n'
        f'      <material name="{name}_color"><color rgba="{_vec(rgba)}"/></material>\n'
        "    </visual>\n"
    )
    collision = (
        f'    <collision name="{name}">\n      <origin xyz="{_vec(xyz)}"/>\n      {geometry}\n'
        "      <drake:proximity_properties>\n"
        f'        <drake:mu_static value="{friction[0]}"/>\n'
        f'        <drake:mu_dynamic value="{friction[1]}"/>\n'
        f'        <drake:point_contact_stiffness value="{stiffness:.6g}"/>\n'
        '        <drake:hunt_crossley_dissipation value="1.0"/>\n'
        "      </drake:proximity_properties>\n    </collision>\n"
    )
    return visual + collision


def _finger(side: str, sign: float) -> str:
    """A finger link whose frame sits on the pad's contact face at the TCP height."""
    pad_y = sign * gg.PAD_SIZE[1] / 2
    plate_y = sign * (gg.PAD_SIZE[1] + gg.FINGER_SIZE[1] / 2)
    body = _box(f"{side}_pad", gg.PAD_SIZE, (0, pad_y, 0), (0.15, 0.15, 0.15, 1), PAD_FRICTION, PAD_STIFFNESS)
    body += _box(
        f"{side}_finger_plate",
        gg.FINGER_SIZE,
        (0, plate_y, gg.FINGER_Z_CENTER),
        (0.55, 0.55, 0.58, 1),
        BODY_FRICTION,
        BODY_STIFFNESS,
    )
    return (
        f'  <link name="{side}_finger">\n'
        + _inertial(FINGER_MASS, gg.FINGER_SIZE, (0, plate_y, gg.FINGER_Z_CENTER))
        + body
        + "  </link>\n"
    )


def _finger_joint(side: str, sign: float, mimic: bool) -> str:
    mimic_tag = f'    <mimic joint="{LEFT_FINGER_JOINT}" multiplier="1" offset="0"/>\n' if mimic else ""
    return (
        f'  <joint name="{side}_finger_joint" type="prismatic">\n'
        f'    <parent link="{BASE_LINK}"/>\n    <child link="{side}_finger"/>\n'
        f'    <origin xyz="{_vec((0, sign * gg.MAX_OPENING / 2, gg.FLANGE_TO_TCP))}"/>\n'
        f'    <axis xyz="{_vec((0, -sign, 0))}"/>\n'
        f'    <limit lower="0" upper="{MAX_TRAVEL:.6g}" effort="{2 * gg.GRIP_FORCE_RANGE[1]:.6g}" velocity="0.15"/>\n'
        '    <dynamics damping="0.5"/>\n' + mimic_tag + "  </joint>\n"
    )


def make_urdf() -> str:
    coupling = (0.075, 0.075, 0.014)
    housing_length = gg.FLANGE_TO_TCP + gg.PALM_FACE_Z - coupling[2]
    housing = (gg.HOUSING_SIZE[0], gg.HOUSING_SIZE[1], housing_length)
    housing_z = coupling[2] + housing_length / 2
    base = (
        f'  <link name="{BASE_LINK}">\n'
        + _inertial(BASE_MASS, housing, (0, 0, housing_z))
        + _box(
            "coupling", coupling, (0, 0, coupling[2] / 2), (0.1, 0.1, 0.1, 1), BODY_FRICTION, BODY_STIFFNESS
        )
        + _box("housing", housing, (0, 0, housing_z), (0.2, 0.2, 0.22, 1), BODY_FRICTION, BODY_STIFFNESS)
        + "  </link>\n"
    )
    tcp = (
        f'  <link name="{TCP_LINK}"/>\n'
        f'  <joint name="tcp_joint" type="fixed">\n    <parent link="{BASE_LINK}"/>\n'
        f'    <child link="{TCP_LINK}"/>\n    <origin xyz="0 0 {gg.FLANGE_TO_TCP:.6g}"/>\n  </joint>\n'
    )
    transmission = (
        '  <transmission name="finger_transmission">\n'
        "    <type>transmission_interface/SimpleTransmission</type>\n"
        f'    <joint name="{LEFT_FINGER_JOINT}">\n'
        "      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>\n"
        "    </joint>\n"
        f'    <actuator name="{FINGER_ACTUATOR}"><mechanicalReduction>1</mechanicalReduction></actuator>\n'
        "  </transmission>\n"
    )
    return (
        '<?xml version="1.0"?>\n'
        "<!-- Generated by `python -m aograsp_drake.gripper_model` from aograsp_drake/gripper_geometry.py.\n"
        "     A parallel-jaw approximation of the Robotiq 2F-85 (see models/README.md). -->\n"
        '<robot name="robotiq_2f85" xmlns:drake="http://drake.mit.edu">\n'
        + base
        + _finger("left", +1.0)
        + _finger("right", -1.0)
        + _finger_joint("left", +1.0, mimic=False)
        + _finger_joint("right", -1.0, mimic=True)
        + tcp
        + transmission
        + "</robot>\n"
    )


def write_urdf(path: Path = URDF_PATH) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(make_urdf())
    return path


if __name__ == "__main__":
    print(write_urdf())
