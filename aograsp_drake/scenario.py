"""The scenario schema: one typed YAML file describes a whole episode.

In the style of Drake's hardware_sim `Scenario`: plain dataclasses nesting Drake's own config
structs, loaded with `pydrake.common.yaml.yaml_load_typed`. `load_scenario` adds what Drake's
loader does not give: errors that name the file and the offending field path
(`robot.grip_force: expected a float, got 'abc'`), and `--set key.path=value` overrides that
are type-checked against the schema.
"""

import dataclasses as dc
import math
import typing
from pathlib import Path

import numpy as np
import yaml
from pydrake.common.schema import Transform
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.analysis import SimulatorConfig
from pydrake.systems.sensors import CameraConfig
from pydrake.visualization import VisualizationConfig

from aograsp_drake.grasping.proposals import ProposalParams
from aograsp_drake.gripper_geometry import GRIP_FORCE_RANGE, MAX_OPENING
from aograsp_drake.perception.noise import DepthNoiseConfig
from aograsp_drake.robot_models import PANDA_TUCKED_POSITIONS
from aograsp_drake.systems.grasp_planner import PlannerParams
from aograsp_drake.systems.operational_space_controller import OscParams
from aograsp_drake.vocabulary import POLICIES, Policy


class ScenarioError(ValueError):
    """A scenario file or override is malformed; the message is one line naming the problem."""


def make_transform(translation, rpy_deg=(0.0, 0.0, 0.0), base_frame: str | None = None) -> Transform:
    transform = Transform(RigidTransform(RollPitchYaw(np.deg2rad(rpy_deg)), np.asarray(translation, float)))
    transform.base_frame = base_frame
    return transform


def look_at_transform(eye, target, base_frame: str | None = None) -> Transform:
    """A camera body pose (Drake camera: +z forward, +x right, +y down) looking at `target`."""
    z = np.asarray(target, float) - np.asarray(eye, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    transform = Transform(RigidTransform(RotationMatrix(np.column_stack([x, y, z])), np.asarray(eye, float)))
    transform.base_frame = base_frame
    return transform


@dc.dataclass
class RobotConfig:
    """The Franka Panda + Robotiq 2F-85."""

    # Pose of the arm's base link (panda_link0) in world.
    base_pose: Transform = dc.field(
        default_factory=lambda: make_transform([0.95, 0.0, 0.0], rpy_deg=[0.0, 0.0, 180.0])
    )
    initial_positions: list[float] = dc.field(default_factory=lambda: list(PANDA_TUCKED_POSITIONS))
    # Joint PD gains of the hold-still controller (per joint, scaled by the mass matrix).
    hold_kp: float = 400.0
    hold_kd: float = 40.0


@dc.dataclass
class GripperConfig:
    """The Robotiq 2F-85's finger drive."""

    # Squeeze force of the closed gripper on a grasped part (N); the 2F-85 allows 20-235 N.
    grip_force: float = 60.0
    # Distance between the pads at the start (m); 0.085 = fully open.
    initial_opening: float = MAX_OPENING
    # Finger PD gains. With the driver's overtravel, kp saturates the effort limit once a part
    # stops the pads, and kp / kd sets the free closing speed: 3000 * 0.2 / 5000 = 0.12 m/s
    # (the 2F-85: 0.02-0.15 m/s).
    kp: float = 3000.0
    kd: float = 5000.0


@dc.dataclass
class ObjectConfig:
    """The articulated object to open."""

    # A real-world-style name (`cabinet_cylindrical_hinge_left`, `drawer`, ...), a procedural
    # instance `Category:seed` (`Microwave:3`), or empty for no object.
    name: str = "cabinet_cylindrical_hinge_left"
    # Pose of the object frame O (bottom-centre of the footprint, +x out of the front) in world.
    # Above the floor, the station puts a table-like support block under the object.
    pose: Transform = dc.field(default_factory=lambda: make_transform([0.0, 0.0, 0.35]))
    # Joint positions by joint name; joints not listed start closed (q = 0).
    joint_positions: dict[str, float] = dc.field(default_factory=dict)
    # The movable link the task must open; empty = the first movable part with a handle.
    target_part: str = ""
    # Bring your own model: a URDF/SDFormat file and its metadata JSON (overrides `name`).
    model_file: str = ""
    metadata_file: str = ""
    # Parts that gravity turns (lids, drop-down doors, box flaps) stay where they are left, as a
    # real hinge's friction holds them: each such joint resists motion up to this many times the
    # largest torque that gravity and the part's own spring exert on it at rest
    # (plant_assembly.AddHingeFriction). 0: they swing freely.
    hinge_friction: float = 1.2


@dc.dataclass
class PerceptionConfig:
    """How the camera's images become the object's cloud."""

    # Sensor-like depth noise (off = clean renders), e.g. `depth_noise: {enabled: true}` for a
    # RealSense-D435-like model; see aograsp_drake/perception/noise.py for every field.
    depth_noise: DepthNoiseConfig = dc.field(default_factory=DepthNoiseConfig)
    num_points: int = 4096


@dc.dataclass
class PolicyConfig:
    """Which grasp-point scorer picks the grasp."""

    name: str = Policy.AOGRASP.value  # aograsp | rigid | random
    checkpoint: str = ""  # aograsp: a point-score checkpoint; empty = the shipped weights.


@dc.dataclass
class TaskConfig:
    """How the episode is scored (how long it pulls is `planner.actuation_duration`)."""

    revolute_success_deg: float = 10.0
    prismatic_success_m: float = 0.05


def _default_cameras() -> dict[str, CameraConfig]:
    return {
        "camera0": CameraConfig(
            name="camera0",
            width=640,
            height=480,
            fps=10.0,
            depth=True,
            label=True,
            rgb=True,
            clipping_near=0.1,
            clipping_far=5.0,
            z_near=0.1,
            z_far=5.0,
            X_PB=look_at_transform(eye=[1.3, -0.55, 1.3], target=[0.0, 0.0, 0.6]),
            renderer_class="RenderEngineVtk",
        )
    }


def _default_plant_config() -> MultibodyPlantConfig:
    # "similar": SAP's convex solver with Hunt-Crossley contact, so a squeezed part settles at F/k
    # instead of creeping as under SAP's linear model; it supports couplers and PD actuators.
    # 2 ms: the hand-placed grasps of tests/test_episode_end_to_end.py succeed at 1 and 2 ms, and
    # 2 ms halves the physics (benchmarks/episode_speed.py).
    return MultibodyPlantConfig(
        time_step=0.002, discrete_contact_approximation="similar", contact_model="point"
    )


def _default_visualization() -> VisualizationConfig:
    return VisualizationConfig(publish_period=1 / 32, publish_contacts=False, publish_proximity=False)


@dc.dataclass
class Scenario:
    random_seed: int = 0
    # Simulated seconds per attempt, an upper bound (the planner ends the episode when it is
    # done): an episode runs at most planner.max_attempts times this, so retries get their time.
    simulation_duration: float = 12.0
    simulator_config: SimulatorConfig = dc.field(
        default_factory=lambda: SimulatorConfig(target_realtime_rate=0.0, publish_every_time_step=False)
    )
    plant_config: MultibodyPlantConfig = dc.field(default_factory=_default_plant_config)
    robot: RobotConfig = dc.field(default_factory=RobotConfig)
    gripper: GripperConfig = dc.field(default_factory=GripperConfig)
    object: ObjectConfig = dc.field(default_factory=ObjectConfig)
    cameras: dict[str, CameraConfig] = dc.field(default_factory=_default_cameras)
    perception: PerceptionConfig = dc.field(default_factory=PerceptionConfig)
    policy: PolicyConfig = dc.field(default_factory=PolicyConfig)
    # Per-point scores -> ranked grasps (aograsp_drake/grasping/proposals.py).
    proposals: ProposalParams = dc.field(default_factory=ProposalParams)
    # The grasp planner's state machine (systems/grasp_planner.py).
    planner: PlannerParams = dc.field(default_factory=PlannerParams)
    # The operational-space controller (systems/operational_space_controller.py).
    controller: OscParams = dc.field(default_factory=OscParams)
    task: TaskConfig = dc.field(default_factory=TaskConfig)
    visualization: VisualizationConfig = dc.field(default_factory=_default_visualization)


def episode_time_limit(scenario: Scenario) -> float:
    """The simulated seconds an episode may take: `simulation_duration` for each attempt."""
    return scenario.simulation_duration * scenario.planner.max_attempts


def load_scenario(filename: str | Path, overrides: typing.Sequence[str] = ()) -> Scenario:
    """Loads and checks a scenario YAML; `overrides` are `dotted.path=yaml_value` strings."""
    path = Path(filename)
    if not path.is_file():
        raise ScenarioError(f"{path}: scenario file not found")
    text = path.read_text()
    try:
        tree = yaml.load(text, Loader=_TagTolerantLoader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise ScenarioError(f"{path}: not valid YAML{where}: {getattr(e, 'problem', e)}") from None
    if tree is None:
        # Drake's loader would fail on it with a TypeError about NoneType that names nothing.
        raise ScenarioError(
            f"{path}: the file is empty; a scenario is a YAML mapping of fields ({{}} for all defaults)"
        )
    _check_tree(tree, Scenario, path="", filename=path)
    try:
        scenario = yaml_load_typed(schema=Scenario, data=text)
    except Exception as e:  # Drake's loader raises several types; all mean "bad value".
        raise ScenarioError(f"{path}: {_one_line(e)}") from None
    for override in overrides:
        _apply_override(scenario, override, filename=path)
    _resolve_object_files(scenario, path)
    _check_values(scenario, path)
    return scenario


def dump_scenario(scenario: Scenario) -> str:
    return yaml_dump_typed(scenario)


# ---- field-path checking ---------------------------------------------------------------


class _TagTolerantLoader(yaml.SafeLoader):
    """Reads Drake's `!Variant` tags as plain nodes, so the tree can be walked."""


def _construct_tagged(loader, tag_suffix, node):
    if isinstance(node, yaml.MappingNode):
        return loader.construct_mapping(node, deep=True)
    if isinstance(node, yaml.SequenceNode):
        return loader.construct_sequence(node, deep=True)
    return loader.construct_scalar(node)


_TagTolerantLoader.add_multi_constructor("!", _construct_tagged)


def _schema_fields(schema) -> dict[str, typing.Any] | None:
    """Field name -> type for a dataclass or a Drake pybind config struct; None otherwise."""
    if dc.is_dataclass(schema):
        hints = typing.get_type_hints(schema)
        return {f.name: hints[f.name] for f in dc.fields(schema)}
    fields = getattr(schema, "__fields__", None)
    if isinstance(fields, (list, tuple)):
        return {f.name: f.type for f in fields}
    return None


def _describe(value) -> str:
    return f"{value!r}" if not isinstance(value, (dict, list)) else type(value).__name__


def _check_tree(value, schema, path: str, filename: Path) -> None:
    """Names the field path of unknown keys and of values of the wrong kind."""
    where = path or "<top level>"
    origin = typing.get_origin(schema)
    if origin is typing.Union or (origin is not None and str(origin) == "types.UnionType"):
        return  # Variants (`!Rpy`, focal lengths): Drake's loader checks them.
    fields = _schema_fields(schema)
    if fields is not None:
        if not isinstance(value, dict):
            raise ScenarioError(f"{filename}: {where}: expected a mapping of fields, got {_describe(value)}")
        for key, child in value.items():
            if key not in fields:
                known = ", ".join(sorted(fields))
                raise ScenarioError(f"{filename}: {_join(path, key)}: unknown field (known fields: {known})")
            _check_tree(child, fields[key], _join(path, key), filename)
        return
    if origin is dict:
        if not isinstance(value, dict):
            raise ScenarioError(f"{filename}: {where}: expected a mapping, got {_describe(value)}")
        (_, value_type) = typing.get_args(schema)
        for key, child in value.items():
            _check_tree(child, value_type, _join(path, str(key)), filename)
        return
    if origin is list:
        if not isinstance(value, list):
            raise ScenarioError(f"{filename}: {where}: expected a list, got {_describe(value)}")
        (item_type,) = typing.get_args(schema)
        for i, child in enumerate(value):
            _check_tree(child, item_type, f"{where}[{i}]", filename)
        return
    expected = {float: (int, float), int: (int,), str: (str,), bool: (bool,)}.get(schema)
    if expected is None:
        return
    if isinstance(value, bool) and schema is not bool:
        raise ScenarioError(f"{filename}: {where}: expected {schema.__name__}, got {_describe(value)}")
    if not isinstance(value, expected):
        raise ScenarioError(f"{filename}: {where}: expected {schema.__name__}, got {_describe(value)}")


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _one_line(error: Exception) -> str:
    return " ".join(str(error).split())[:400]


def _apply_override(scenario: Scenario, override: str, filename: Path) -> None:
    """Sets `a.b.c=value`, parsing `value` as YAML of the field's own type."""
    if "=" not in override:
        raise ScenarioError(f"--set {override!r}: expected KEY=VALUE, e.g. --set random_seed=3")
    key, raw = override.split("=", 1)
    parts = key.strip().split(".")
    owner = scenario
    for i, part in enumerate(parts):
        owner_fields = _schema_fields(type(owner)) if not isinstance(owner, dict) else None
        last = i == len(parts) - 1
        if isinstance(owner, dict):
            if part not in owner and not last:
                raise ScenarioError(f"--set {key}: no entry {part!r} (have: {', '.join(owner) or 'none'})")
            if last:
                value_type = typing.get_args(_dict_type_of(scenario, parts[:-1]))[1]
                owner[part] = _parse_typed(raw, value_type, key)
                return
            owner = owner[part]
            continue
        if owner_fields is None or part not in owner_fields:
            known = ", ".join(sorted(owner_fields or {}))
            raise ScenarioError(f"--set {key}: unknown field {part!r} (known fields: {known})")
        if last:
            setattr(owner, part, _parse_typed(raw, owner_fields[part], key))
            return
        owner = getattr(owner, part)


def _dict_type_of(scenario: Scenario, parts: list[str]):
    schema = Scenario
    for part in parts:
        schema = _schema_fields(schema)[part]
    return schema


def _parse_typed(raw: str, field_type, key: str):
    try:
        tree = yaml.load(raw, Loader=_TagTolerantLoader)
    except yaml.YAMLError as e:
        raise ScenarioError(f"--set {key}={raw}: not valid YAML: {getattr(e, 'problem', e)}") from None
    try:
        _check_tree(tree, field_type, key, filename=Path("--set"))
    except ScenarioError as e:
        raise ScenarioError(str(e).replace("--set: ", "--set ", 1)) from None
    # Drake's loader merges a mapping into the field's default, so a dict or list field needs an
    # empty one, not None.
    origin = typing.get_origin(field_type)
    default = dc.field(default_factory=origin) if origin in (dict, list) else dc.field(default=None)
    wrapper = dc.make_dataclass("Override", [("value", field_type, default)])
    try:
        return yaml_load_typed(schema=wrapper, data=f"value: {raw}").value
    except Exception as e:
        raise ScenarioError(f"--set {key}={raw}: {_one_line(e)}") from None


def _resolve_object_files(scenario: Scenario, filename: Path) -> None:
    """Bring-your-own model paths are relative to the scenario file (else to the cwd)."""
    for name in ("model_file", "metadata_file"):
        value = getattr(scenario.object, name)
        if value and not Path(value).is_absolute() and (filename.parent / value).is_file():
            setattr(scenario.object, name, str((filename.parent / value).resolve()))


def _check_values(scenario: Scenario, filename: Path) -> None:
    """Semantic checks that typing cannot express."""
    problems = []
    # Drake's RandomGenerator takes an unsigned 32-bit seed.
    if not 0 <= scenario.random_seed < 2**32:
        problems.append(f"random_seed: must be within [0, 2**32), got {scenario.random_seed}")
    if not scenario.simulation_duration > 0 or math.isinf(scenario.simulation_duration):
        problems.append(f"simulation_duration: must be a positive number, got {scenario.simulation_duration}")
    if len(scenario.robot.initial_positions) != 7:
        problems.append(
            f"robot.initial_positions: the Panda has 7 joints, got {len(scenario.robot.initial_positions)} values"
        )
    if not 0.0 <= scenario.gripper.initial_opening <= MAX_OPENING:
        problems.append(f"gripper.initial_opening: must be within [0, {MAX_OPENING}] m")
    low, high = GRIP_FORCE_RANGE
    if not low <= scenario.gripper.grip_force <= high:
        problems.append(
            f"gripper.grip_force: must be within [{low:g}, {high:g}] N, got {scenario.gripper.grip_force}"
        )
    if not 0.0 <= scenario.object.hinge_friction < math.inf:
        problems.append(
            f"object.hinge_friction: must be >= 0 and finite, got {scenario.object.hinge_friction}"
        )
    if scenario.perception.num_points < 1:
        problems.append(f"perception.num_points: must be positive, got {scenario.perception.num_points}")
    problems += [f"proposals.{p}" for p in scenario.proposals.problems()]
    problems += [f"planner.{p}" for p in scenario.planner.problems()]
    problems += [f"controller.{p}" for p in scenario.controller.problems()]
    if scenario.policy.name not in POLICIES:
        problems.append(f"policy.name: unknown policy {scenario.policy.name!r} ({', '.join(POLICIES)})")
    for name in ("model_file", "metadata_file"):
        value = getattr(scenario.object, name)
        if value and not Path(value).is_file():
            problems.append(f"object.{name}: file not found: {value}")
    problems += _validate(scenario)
    if problems:
        raise ScenarioError(f"{filename}: {problems[0]}")


def _validate(scenario: Scenario) -> list[str]:
    """The checks whose failure would otherwise surface deep inside Drake (`Failure at ...`) or
    as a traceback: non-finite numbers anywhere, unnamed joints, unusable model/metadata pairs."""
    problems = []
    _check_finite(scenario, "", problems)
    for name, camera in scenario.cameras.items():
        try:  # Drake validates a camera's intrinsics and clipping when it makes its models
            camera.MakeCameras()
        except RuntimeError as error:
            problems.append(f"cameras.{name}: {_one_line(error)}")
    for joint_name in scenario.object.joint_positions:
        if not str(joint_name).strip():
            problems.append("object.joint_positions: an empty joint name")
    problems += _check_object_files(scenario.object)
    return problems


def _check_finite(value, path: str, problems: list[str]) -> None:
    fields = _schema_fields(type(value))
    if fields is not None:
        for name in fields:
            _check_finite(getattr(value, name), _join(path, name), problems)
    elif isinstance(value, dict):
        for key, child in value.items():
            _check_finite(child, _join(path, str(key)), problems)
    elif isinstance(value, (list, tuple, np.ndarray)):
        array = np.asarray(value)
        if array.dtype.kind == "f":
            if not np.isfinite(array).all():
                problems.append(f"{path}: must be finite, got {[float(v) for v in array.ravel()]}")
        elif array.dtype.kind == "O":
            for i, child in enumerate(value):
                _check_finite(child, f"{path}[{i}]", problems)
    elif isinstance(value, float) and not math.isfinite(value):
        problems.append(f"{path}: must be finite, got {value}")


def _check_object_files(config: ObjectConfig) -> list[str]:
    """The station welds the model's link `base` to the world and reads the metadata's
    joints, parts and bbox; check both files for that now, not after Drake has parsed them."""
    import json
    import xml.etree.ElementTree as ET

    model, metadata = config.model_file, config.metadata_file
    if metadata and not model:
        return ["object.metadata_file: given without object.model_file (the model it describes)"]
    if not model or not Path(model).is_file():
        return []
    problems = []
    if metadata and Path(metadata).is_file():
        try:
            meta = json.loads(Path(metadata).read_text())
        except (ValueError, UnicodeDecodeError) as e:
            return [f"object.metadata_file: not valid JSON: {_one_line(e)}"]
        missing = {"joints", "parts", "bbox"} - set(meta if isinstance(meta, dict) else {})
        if missing:
            problems.append(f"object.metadata_file: metadata lacks {sorted(missing)}")
    elif Path(model).suffix.lower() != ".urdf" and not Path(model).with_suffix(".json").is_file():
        problems.append("object.model_file: an SDFormat model needs object.metadata_file")
    if Path(model).suffix.lower() == ".urdf":
        try:
            robot = ET.parse(model).getroot()
        except ET.ParseError as e:
            return problems + [f"object.model_file: not valid URDF XML: {e}"]
        links = [link.get("name") for link in robot.findall("link")]
        children = {child.get("link") for child in robot.findall("joint/child")}
        roots = [name for name in links if name not in children]
        if roots != ["base"]:
            problems.append(
                f"object.model_file: the station welds the model's root link 'base' to the world; "
                f"this URDF's root link is {', '.join(map(repr, roots)) or 'missing'} (rename it 'base')"
            )
    return problems
