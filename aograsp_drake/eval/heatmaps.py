"""Pictures of a checkpoint's per-point scores (docs/model_heatmaps.png): real-world-style suite
scenes rendered through the robot's camera, and held-out dataset clouds beside their
pseudo-ground-truth heatmaps. Each cloud is drawn as its camera sees it (x right, y down)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from aograsp_drake.eval.realworld import SUITE_DIR

SCENES = ("closed_cylindrical_0", "open_left_0", "closed_drawer_0", "open_microwave_0")


def scene_cloud(scene: str, suite_dir: Path = SUITE_DIR, seed: int = 0) -> np.ndarray:
    """The segmented camera-frame cloud of a suite scene's object, as the robot's camera0
    would see it (same pose, intrinsics and depth-noise model; robot not rendered)."""
    from pydrake.math import RigidTransform

    from aograsp_drake.datagen.render import StateCamera
    from aograsp_drake.perception import extract_segmented_cloud
    from aograsp_drake.scenario import load_scenario
    from aograsp_drake.station import resolve_scenario_object

    scenario = load_scenario(Path(suite_dir) / f"{scene}.yaml")
    camera_config = scenario.cameras["camera0"]
    X_WO = RigidTransform(scenario.object.pose.GetDeterministicValue())
    # The depth sensor's pose: the camera body in world (X_PB, parent = world) then X_BD.
    X_WC = RigidTransform(camera_config.X_PB.GetDeterministicValue()) @ RigidTransform(
        camera_config.X_BD.GetDeterministicValue()
    )
    X_OC = (X_WO.inverse() @ X_WC).GetAsMatrix4()
    fov_y = 2.0 * np.arctan(camera_config.height / (2.0 * camera_config.focal_y()))
    camera = StateCamera(
        resolve_scenario_object(scenario),
        scenario.object.joint_positions,
        camera_config.width,
        camera_config.height,
        fov_y,
    )
    depth, label = camera.render(X_OC)
    noise = scenario.perception.depth_noise
    cloud = extract_segmented_cloud(
        depth,
        label,
        camera.intrinsics,
        camera.object_labels,
        X_OC,
        noise=noise if noise.enabled else None,
        rng=np.random.default_rng(seed),
    )
    return cloud.points_C


def dataset_clouds(data_dir: Path) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Per held-out split and state, the cloud with the most heat: (title, points_C, heatmap)."""
    from aograsp_drake.datagen.figure import pick_clouds
    from aograsp_drake.datagen.splits import HELD_OUT_SPLITS

    return pick_clouds(
        Path(data_dir), group=lambda entry: (entry["split"], entry["state"]), splits=HELD_OUT_SPLITS
    )


def _draw(axes, points_C, values, title, vmin=0.0, vmax=1.0):
    order = np.argsort(values)  # hot points drawn last, on top
    axes.scatter(
        points_C[order, 0] / points_C[order, 2],
        points_C[order, 1] / points_C[order, 2],
        c=values[order],
        cmap="jet",
        vmin=vmin,
        vmax=max(vmax, vmin + 1e-9),
        s=1.2,
    )
    axes.invert_yaxis()
    axes.set_aspect("equal")
    axes.set_title(title, fontsize=8)
    axes.axis("off")


def write_heatmap_figure(
    checkpoint: str | None, out: Path, data_dir: Path | None = None, scenes: tuple[str, ...] = SCENES
) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from aograsp_drake.atomic_io import atomic_output
    from aograsp_drake.learning.scorer import AOGraspNetworkScorer

    scorer = AOGraspNetworkScorer.from_checkpoint(checkpoint)
    panels = [(f"suite {scene}: predicted", scene_cloud(scene), None) for scene in scenes]
    for title, points_C, heat in dataset_clouds(data_dir) if data_dir else []:
        panels.append((f"{title}: predicted", points_C, None))
        panels.append((f"{title}: pseudo-GT", points_C, heat))
    columns = 4
    rows = int(np.ceil(len(panels) / columns))
    figure, axes = plt.subplots(rows, columns, figsize=(3.3 * columns, 3.0 * rows), squeeze=False)
    for ax, (title, points_C, heat) in zip(axes.ravel(), panels):
        points_C = np.asarray(points_C, dtype=np.float64)
        if heat is not None:
            _draw(ax, points_C, np.asarray(heat, dtype=np.float64), f"{title} (max {np.max(heat):.2f})")
            continue
        # Predicted scores in the cloud's own range: the ranking (which point a grasp is
        # planned at) shows even when every score is small.
        scores = scorer.score_points(points_C, None)
        _draw(
            ax,
            points_C,
            scores,
            f"{title} ({scores.min():.2f}–{scores.max():.2f})",
            scores.min(),
            scores.max(),
        )
    for ax in axes.ravel()[len(panels) :]:
        ax.axis("off")
    figure.suptitle(
        f"AO-Grasp scores of {Path(scorer_path(checkpoint)).name}, blue → red over each cloud's own score "
        "range (pseudo-GT: 0 → 1); camera view",
        fontsize=10,
    )
    figure.tight_layout()
    with atomic_output(Path(out)) as tmp:
        figure.savefig(tmp, dpi=100, format="png")
    plt.close(figure)
    return Path(out)


def scorer_path(checkpoint: str | None) -> Path:
    from aograsp_drake.learning.scorer import resolve_checkpoint

    return resolve_checkpoint(checkpoint)
