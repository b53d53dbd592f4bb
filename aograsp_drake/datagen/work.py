"""The unit of work: one object state -> one shard. A pure function of its `WorkUnit`
(everything it draws comes from the unit's seed), run by the local and the Ray backend alike.

Imports pydrake (through the lab and the renderer) only inside `run_work_unit`, so the
driver process stays light.
"""

from __future__ import annotations

import dataclasses as dc
import functools
import hashlib
import json
import re
import time
from pathlib import Path

import numpy as np

from aograsp_drake.datagen import DATAGEN_VERSION
from aograsp_drake.datagen.heatmap import (
    binary_labels,
    heatmap_parameters,
    mutual_correspondences,
    pseudo_gt_heatmap,
    visible_grasps,
)
from aograsp_drake.datagen.sampling import SamplingConfig, posed_handles, posed_part_boxes, sample_grasps
from aograsp_drake.datagen.storage import pack_ragged, shard_path, write_npz_atomic

CLOSED, OPEN = "closed", "open"


@dc.dataclass
class ViewConfig:
    num_views: int = 20
    width: int = 640
    height: int = 480
    fov_y_deg: float = 45.0
    num_points: int = 4096
    # Depth noise on by default for training: "realsense_d435", "zed2" or "none".
    noise: str = "realsense_d435"
    # Correspondences between two views: mutual nearest neighbours in W within this distance.
    match_tolerance: float = 0.005
    max_matches: int = 512


@dc.dataclass
class WorkUnit:
    """One object state. `state_index` 0 is the closed state, 1.. are random open states."""

    out_dir: str
    split: str
    category: str
    instance_seed: int
    state_index: int
    seed: int  # the run's seed: together with the fields above it seeds everything drawn
    num_trials: int = 300
    # Open states are drawn by `sample_open_joint_state` (each opened joint in [0.1, 1] of its
    # range) and then squeezed into [0.1, max_open_fraction]: a part at its upper limit cannot
    # move a success threshold further, so a fully open state would have no positives at all.
    max_open_fraction: float = 0.8
    views: ViewConfig = dc.field(default_factory=ViewConfig)
    sampling: SamplingConfig = dc.field(default_factory=SamplingConfig)
    # A bring-your-own object (a URDF/SDF with its metadata JSON, or a PartNet-Mobility-style
    # folder: `objects.resolve_object`) in place of the procedural instance category:seed.
    object_path: str | None = None

    @property
    def object_name(self) -> str:
        return self.object_path or f"{self.category}:{self.instance_seed}"

    @property
    def shard_name(self) -> str:
        if self.object_path:
            path = Path(self.object_path)
            # A folder's name, or a file's with its folder's (".../my_safe/model.sdf": my_safe-model).
            label = path.name if path.is_dir() or not path.suffix else f"{path.parent.name}-{path.stem}"
            stem = re.sub(r"[^A-Za-z0-9-]+", "-", label).strip("-") or "object"
            return f"{self.category}_{stem}_{self.instance_seed}_s{self.state_index:02d}"
        return f"{self.category}_{self.instance_seed}_s{self.state_index:02d}"

    @property
    def state_kind(self) -> str:
        return CLOSED if self.state_index == 0 else OPEN

    def key(self) -> str:
        """A hash of everything that decides the shard's contents (not where it goes)."""
        fields = dc.asdict(self)
        fields.pop("out_dir")
        if fields["object_path"] is None:  # keeps the keys of the shards made before it existed
            fields.pop("object_path")
        return hashlib.sha256(json.dumps(fields, sort_keys=True).encode()).hexdigest()[:16]

    def rng(self, stream: str) -> np.random.Generator:
        """An independent generator per purpose, so e.g. more trials leave the views unchanged."""
        entropy = [
            self.seed,
            self.instance_seed,
            self.state_index,
            int.from_bytes(hashlib.sha256(stream.encode()).digest()[:4], "little"),
        ]
        return np.random.default_rng(np.random.SeedSequence(entropy))


def unit_from_dict(data: dict) -> WorkUnit:
    data = dict(data)
    data["views"] = ViewConfig(**data["views"])
    data["sampling"] = SamplingConfig(**data["sampling"])
    return WorkUnit(**data)


def joint_state(metadata: dict, unit: WorkUnit) -> dict[str, float]:
    from aograsp_drake.objects.viewpoints import closed_joint_state, sample_open_joint_state

    if unit.state_index == 0:
        return closed_joint_state(metadata)
    min_fraction = 0.1
    state = sample_open_joint_state(metadata, unit.rng("joint_state"), min_fraction=min_fraction)
    squeeze = (unit.max_open_fraction - min_fraction) / (1.0 - min_fraction)
    for joint in metadata["joints"]:
        lower, upper = joint["lower"], joint["upper"]
        fraction = (state[joint["name"]] - lower) / (upper - lower) if upper > lower else 0.0
        if fraction > 0.0:  # opened (closed joints stay exactly closed)
            state[joint["name"]] = float(
                lower + (min_fraction + (fraction - min_fraction) * squeeze) * (upper - lower)
            )
    return state


@functools.lru_cache(maxsize=256)
def _mesh_in_link_frame(path: str, scale: tuple):
    import trimesh

    mesh = trimesh.load(path, force="mesh")
    mesh.apply_scale(np.asarray(scale))
    return mesh


def object_surface_O(lab):
    """(the object's visual surface in O at the lab's joint state as one trimesh, the link name
    of each face). The lab welds the object at X_WO = I, so W = O."""
    import trimesh
    from pydrake.geometry import Mesh, Role

    plant, inspector = lab.plant, lab.scene_graph.model_inspector()
    context = plant.GetMyContextFromRoot(lab.diagram.CreateDefaultContext())
    instance = plant.GetModelInstanceByName("object")
    meshes, links = [], []
    for index in plant.GetBodyIndices(instance):
        body = plant.get_body(index)
        X_WB = plant.EvalBodyPoseInWorld(context, body)
        for gid in inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(index), Role.kIllustration):
            shape = inspector.GetShape(gid)
            if not isinstance(shape, Mesh) or not shape.source().is_path():
                continue
            mesh = _mesh_in_link_frame(str(shape.source().path()), tuple(shape.scale3())).copy()
            mesh.apply_transform((X_WB @ inspector.GetPoseInFrame(gid)).GetAsMatrix4())
            meshes.append(mesh)
            links.append(np.full(len(mesh.faces), body.name()))
    surface = trimesh.util.concatenate(meshes)
    # Visual OBJs split vertices per face (flat shading); merged vertices give the faces their
    # adjacency, which the edge sampler needs. Face order (and so face_links) is unchanged.
    surface.merge_vertices(merge_tex=True, merge_norm=True)
    return surface, np.concatenate(links)


def _noise_config(name: str):
    from aograsp_drake.perception import DepthNoiseConfig

    presets = {
        "realsense_d435": DepthNoiseConfig.realsense_d435,
        "zed2": DepthNoiseConfig.zed2,
        "none": lambda: None,
    }
    if name not in presets:
        raise ValueError(f"noise must be one of {sorted(presets)}, got {name!r}")
    return presets[name]()


def run_work_unit(unit_or_dict) -> dict:
    """Labels, renders and writes one object state's shard; returns its summary (counts, plus
    `wall_time` and `trial_time` which are not stored). Deterministic in the unit."""
    from aograsp_drake.datagen.render import StateCamera
    from aograsp_drake.floating_gripper import FloatingGripperLab
    from aograsp_drake.objects import GENERATOR_VERSION, resolve_object
    from aograsp_drake.objects.viewpoints import posed_bbox, sample_camera_pose
    from aograsp_drake.perception import extract_segmented_cloud

    unit = unit_or_dict if isinstance(unit_or_dict, WorkUnit) else unit_from_dict(unit_or_dict)
    start = time.perf_counter()
    files = resolve_object(unit.object_name)
    metadata = files.metadata
    joint_positions = joint_state(metadata, unit)

    # Grasps and their labels.
    lab = FloatingGripperLab(files, joint_positions)
    surface_O, face_links = object_surface_O(lab)
    candidates = sample_grasps(
        surface_O,
        posed_handles(metadata, joint_positions),
        unit.rng("grasps"),
        dc.replace(unit.sampling, num_grasps=unit.num_trials),
        posed_part_boxes(metadata, joint_positions),
    )
    tic = time.perf_counter()
    results = lab.run_trials(candidates.X_OG)
    trial_time = time.perf_counter() - tic
    success = np.array([r.success for r in results], dtype=bool)
    # The surface link each grasp point lies on (where it was sampled), beside the held link.
    _, _, nearest_face = (
        surface_O.nearest.on_surface(candidates.p_OS) if len(candidates) else (None, None, [])
    )
    surface_link = face_links[np.asarray(nearest_face, dtype=np.int64)]

    # Views.
    views = unit.views
    fov_y = np.radians(views.fov_y_deg)
    camera = StateCamera(files, joint_positions, views.width, views.height, fov_y)
    bbox_O = posed_bbox(metadata, joint_positions)
    view_rng, noise_rng = unit.rng("views"), unit.rng("noise")
    noise = _noise_config(views.noise)
    points_C, points_W, X_WC_list, skipped = [], [], [], 0
    for _ in range(views.num_views):
        X_WC = sample_camera_pose(view_rng, bbox_O, fov_y=fov_y, aspect=views.width / views.height)
        depth, label = camera.render(X_WC)
        cloud = extract_segmented_cloud(
            depth,
            label,
            camera.intrinsics,
            camera.object_labels,
            X_WC,
            num_points=views.num_points,
            noise=noise,
            rng=noise_rng,
        )
        if cloud.is_empty:
            skipped += 1
            continue
        points_C.append(cloud.points_C), points_W.append(cloud.points_W), X_WC_list.append(X_WC)
    num_clouds = len(points_C)
    heatmaps = [pseudo_gt_heatmap(p, candidates.p_OS, success) for p in points_W]
    binaries = [binary_labels(p, candidates.p_OS, success) for p in points_W]
    visible = [visible_grasps(p, candidates.p_OS) for p in points_W]
    visible_offsets, visible_values = pack_ragged(visible, np.int32)
    match_rng = unit.rng("matches")
    pairs = [(a, b) for a in range(num_clouds) for b in range(a + 1, num_clouds)]
    from scipy.spatial import cKDTree

    trees = [cKDTree(np.asarray(p, dtype=np.float64)) for p in points_W]
    matches = [
        mutual_correspondences(
            points_W[a], points_W[b], views.match_tolerance, views.max_matches, match_rng, trees[a], trees[b]
        )
        for a, b in pairs
    ]
    match_offsets, match_values = pack_ragged(matches, np.int16, width=2)

    outcomes, counts = np.unique([r.outcome for r in results], return_counts=True)
    summary = dict(
        shard=unit.shard_name,
        split=unit.split,
        category=unit.category,
        instance=unit.object_name,
        instance_seed=unit.instance_seed,
        state=unit.state_kind,
        state_index=unit.state_index,
        clouds=num_clouds,
        skipped_views=skipped,
        pairs=len(pairs),
        trials=len(results),
        positives=int(success.sum()),
        outcomes={str(o): int(c) for o, c in zip(outcomes, counts)},
        visible_positives=int(sum(int(success[v].sum()) for v in visible)),
    )
    info = dict(
        summary,
        unit_key=unit.key(),
        unit=dict(dc.asdict(unit), out_dir=None),
        joint_positions=joint_positions,
        datagen_version=DATAGEN_VERSION,
        object_generator_version=GENERATOR_VERSION,
        object_metadata_name=metadata.get("name"),
        heatmap=heatmap_parameters(),
    )
    num_points = views.num_points
    arrays = dict(
        info=np.array(json.dumps(info, sort_keys=True)),
        points_C=np.array(points_C, dtype=np.float32).reshape(num_clouds, num_points, 3),
        X_WC=np.array(X_WC_list, dtype=np.float64).reshape(num_clouds, 4, 4),
        heatmap=np.array(heatmaps, dtype=np.float32).reshape(num_clouds, num_points),
        binary=np.array(binaries, dtype=np.uint8).reshape(num_clouds, num_points),
        visible_offsets=visible_offsets,
        visible_trials=visible_values,
        pairs=np.array(pairs, dtype=np.int16).reshape(-1, 2),
        match_offsets=match_offsets,
        matches=match_values,
        trial_X_OG=candidates.X_OG.astype(np.float64),
        trial_point_O=candidates.p_OS.astype(np.float64),
        trial_success=success,
        trial_outcome=np.array([r.outcome for r in results], dtype="<U16"),
        trial_part_link=np.array([r.part_link for r in results], dtype="<U64"),
        trial_joint_displacement=np.array([r.joint_displacement for r in results], dtype=np.float64),
        trial_surface_link=surface_link.astype("<U64"),
        trial_source=candidates.source,
        trial_orientation=candidates.orientation,
    )
    write_npz_atomic(shard_path(Path(unit.out_dir), unit.shard_name), arrays)
    return dict(summary, wall_time=time.perf_counter() - start, trial_time=trial_time)
