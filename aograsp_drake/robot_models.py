"""Offline robot models: the Franka Panda arm, converted for Drake at first use.

The Panda comes from the `example-robot-data` PyPI package (Apache-2.0; its URDF derives
from franka_ros). We take its `panda_collision.urdf` (real inertias, collision as spheres and
cylinders that Drake handles fast), drop the Franka hand (we mount our own Robotiq 2F-85) and
convert the COLLADA visuals, which Drake cannot read, to glTF in a cache directory. Nothing is
downloaded and no third-party mesh is committed. No pydrake here.
"""

import hashlib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from aograsp_drake.atomic_io import atomic_write_bytes
from aograsp_drake.paths import cache_dir

# Bump when the conversion below changes, so stale caches are not reused.
PANDA_CONVERSION_VERSION = "4"

PANDA_ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
PANDA_FLANGE_LINK = "panda_link8"
PANDA_BASE_LINK = "panda_link0"
# The Franka hand sits on the flange rotated -45 deg about z; Robotiq's Franka coupling
# keeps that orientation, so the fingers close along the same direction as Franka's own.
FLANGE_TO_GRIPPER_YAW = -0.7853981633974483
# A comfortable, non-singular posture (elbow up, wrist pointing down and forward): the
# nominal posture of reaching IK.
PANDA_HOME_POSITIONS = (0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785)
# Folded back (TCP 0.29 m in front of the base, 0.36 m up): the start posture, which keeps the
# arm out of the camera's view of the object while it perceives.
PANDA_TUCKED_POSITIONS = (0.0, -1.3, 0.0, -2.9, 0.0, 2.0, 0.785)
# Torque limits of the real arm (N m), also in the URDF's <limit effort>.
PANDA_TORQUE_LIMITS = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)
# Franka's published joint velocity (rad/s, also the URDF's <limit velocity>) and acceleration
# (rad/s^2) limits: what planned trajectories stay within.
PANDA_VELOCITY_LIMITS = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
PANDA_ACCELERATION_LIMITS = (15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0)

_HAND_LINKS = {"panda_hand", "panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"}


class RobotModelError(RuntimeError):
    """A robot model could not be found or converted."""


def example_robot_data_dir() -> Path:
    """The `panda_description` folder that the example-robot-data wheel installs."""
    import sysconfig

    candidates = [
        Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data",
        Path(sysconfig.get_paths()["platlib"]) / "cmeel.prefix" / "share" / "example-robot-data",
    ]
    for candidate in candidates:
        if (candidate / "robots" / "panda_description" / "urdf").is_dir():
            return candidate / "robots" / "panda_description"
    raise RobotModelError(
        "The Panda model was not found: install the PyPI package 'example-robot-data==6.0.0' "
        f"(looked in {', '.join(str(c) for c in candidates)})."
    )


def panda_arm_urdf() -> Path:
    """Path of a Drake-loadable URDF of the 7-DoF Panda arm (no hand), building it if needed."""
    source_dir = example_robot_data_dir()
    source_urdf = source_dir / "urdf" / "panda_collision.urdf"
    digest = hashlib.sha256(source_urdf.read_bytes()).hexdigest()[:12]
    out_dir = cache_dir("panda", f"v{PANDA_CONVERSION_VERSION}-{digest}")
    out_urdf = out_dir / "panda_arm.urdf"
    if out_urdf.exists():
        return out_urdf
    tree = ET.parse(source_urdf)
    robot = tree.getroot()
    _remove_hand(robot)
    for mesh in robot.iter("mesh"):
        mesh.set("filename", _convert_visual_mesh(source_dir, mesh.get("filename"), out_dir))
    for joint in robot.iter("joint"):
        for child in list(joint):
            # safety_controller and franka_ros' extra dynamics attributes are not Drake's.
            if child.tag == "safety_controller" or child.tag == "dynamics":
                joint.remove(child)
    for joint_name in PANDA_ARM_JOINTS:
        _add_transmission(robot, joint_name)
    _write_atomically(out_urdf, ET.tostring(robot, encoding="unicode").encode())
    return out_urdf


def _add_transmission(robot: ET.Element, joint_name: str) -> None:
    """Drake makes an actuator (torque-limited by the joint's effort) per transmission."""
    transmission = ET.SubElement(robot, "transmission", name=f"{joint_name}_transmission")
    ET.SubElement(transmission, "type").text = "transmission_interface/SimpleTransmission"
    joint = ET.SubElement(transmission, "joint", name=joint_name)
    ET.SubElement(joint, "hardwareInterface").text = "hardware_interface/EffortJointInterface"
    actuator = ET.SubElement(transmission, "actuator", name=f"{joint_name}_motor")
    ET.SubElement(actuator, "mechanicalReduction").text = "1"


def _remove_hand(robot: ET.Element) -> None:
    for element in list(robot):
        if (
            element.tag == "link"
            and element.get("name") in _HAND_LINKS
            or element.tag == "joint"
            and element.find("child").get("link") in _HAND_LINKS
        ):
            robot.remove(element)


def _convert_visual_mesh(source_dir: Path, uri: str, out_dir: Path) -> str:
    """Converts one `package://example-robot-data/...` COLLADA visual to embedded glTF."""
    import trimesh

    relative = uri.split("panda_description/", 1)[1]
    source = source_dir / relative
    target = out_dir / (Path(relative).with_suffix(".gltf").name)
    if not target.exists():
        scene = trimesh.load(source, force="scene")
        _decimate(scene)
        # glTF is y-up and Drake turns it z-up on load (+90 deg about x); undo that here.
        scene.apply_transform(trimesh.transformations.rotation_matrix(-np.pi / 2, [1.0, 0.0, 0.0]))
        files = trimesh.exchange.gltf.export_gltf(scene, embed_buffers=True)
        (data,) = files.values()
        _write_atomically(target, data)
    return target.name


# The visual meshes are CAD tessellations, ~126k triangles for the 8 links (13 MB of glTF, most of
# an episode's HTML replay). Quadric decimation to this share of each part's triangles keeps the
# Panda's silhouette and its coloured parts; small parts (caps, logos) are kept as they are.
# Visual only: collision uses the URDF's spheres and cylinders.
_VISUAL_FACE_FRACTION = 0.08
_MIN_DECIMATED_FACES = 120


def _decimate(scene) -> None:
    """Replaces each large geometry of a trimesh Scene by its quadric decimation, same material."""
    import trimesh

    for name, mesh in list(scene.geometry.items()):
        if len(mesh.faces) <= 2 * _MIN_DECIMATED_FACES:
            continue
        material = mesh.visual.material
        # COLLADA repeats a vertex per face corner; the decimation needs the shared vertices.
        mesh.merge_vertices(merge_tex=True, merge_norm=True)
        target = max(_MIN_DECIMATED_FACES, int(len(mesh.faces) * _VISUAL_FACE_FRACTION))
        simplified = mesh.simplify_quadric_decimation(face_count=target)
        simplified.visual = trimesh.visual.TextureVisuals(material=material)
        scene.geometry[name] = simplified


def _write_atomically(path: Path, data: bytes) -> None:
    atomic_write_bytes(path, data)
