"""Object scenes in Drake: load a library object, preview it in Meshcat, render pictures.

    python -m aograsp_drake.scenes show Microwave --seed 3      # joint sliders, Ctrl-C ends
    python -m aograsp_drake.scenes show cabinet_lshaped_hinge_up
    python -m aograsp_drake.scenes contact-sheet --out docs/objects_contact_sheet.png

Each subcommand is a small function taking the parsed arguments, registered in
`make_parser()`, so more subcommands can be added beside them.
"""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
from pathlib import Path

import numpy as np
from pydrake.geometry import (
    Box,
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    LightParameter,
    MakeRenderEngineVtk,
    RenderCameraCore,
    RenderEngineVtkParams,
    StartMeshcat,
)
from pydrake.math import RigidTransform
from pydrake.multibody.meshcat import JointSliders
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor
from pydrake.visualization import AddDefaultVisualization

from aograsp_drake.objects import CATEGORIES, ObjectFiles, list_named_objects, resolve_object
from aograsp_drake.objects.viewpoints import (
    fit_distance,
    look_at,
    posed_bbox,
    viewing_direction,
)
from aograsp_drake.scene_suite import PROCEDURAL_INSTANCES_PER_CATEGORY, PROCEDURAL_SCENES_PER_CELL

RENDERER = "vtk"
FLOOR_RGBA = np.array([0.82, 0.82, 0.8, 1.0])


def object_name(category_or_name: str, seed: int | None) -> str:
    """ "Microwave" + seed 3 → "Microwave:3"; real-world names and "Cat:seed" pass through."""
    if category_or_name in CATEGORIES:
        return f"{category_or_name}:{seed or 0}"
    return category_or_name


def add_object(plant, files: ObjectFiles, X_WO=RigidTransform(), model_name=None):
    """Parses the object into `plant` and welds its `base` link at X_WO. Returns the
    model instance."""
    parser = Parser(plant)
    if model_name is not None:
        parser.SetAutoRenaming(True)
    instance = parser.AddModels(str(files.model_path))[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", instance), X_WO)
    return instance


def set_joint_positions(plant, context, instance, joint_positions: dict):
    """Sets the named joints of `instance` (others untouched) in the plant context."""
    q = plant.GetPositions(context).copy()
    for name, value in joint_positions.items():
        q[plant.GetJointByName(name, instance).position_start()] = value
    plant.SetPositions(context, q)


def render_params() -> RenderEngineVtkParams:
    """A camera headlight plus a directional light from above (soft furniture-showroom
    shading; the default is the headlight alone)."""
    return RenderEngineVtkParams(
        lights=[
            LightParameter(type="directional", frame="camera", direction=[0, 0, 1], intensity=0.75),
            LightParameter(type="directional", frame="world", direction=[-0.4, 0.3, -1.0], intensity=0.55),
        ]
    )


def add_floor(plant):
    plant.RegisterVisualGeometry(
        plant.world_body(), RigidTransform([0, 0, -0.005]), Box(6.0, 6.0, 0.01), "floor", FLOOR_RGBA
    )


def object_scene_builder(files: ObjectFiles):
    """A builder holding the object (welded at the origin) on a floor, finalized, with a VTK
    renderer: (builder, plant, scene_graph, object instance); add sensors, then Build."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=0.0), builder)
    instance = add_object(plant, files)
    add_floor(plant)
    plant.Finalize()
    scene_graph.AddRenderer(RENDERER, MakeRenderEngineVtk(render_params()))
    return builder, plant, scene_graph, instance


def render_images(
    files: ObjectFiles, joint_positions: dict, X_OC, width=320, height=240, fov_y=np.radians(45.0)
):
    """(rgb H×W×3 uint8, depth H×W float32 metres, object mask H×W bool) of the object in
    the given joint state seen from X_OC (object welded at the world origin, on a floor),
    rendered by Drake's RgbdSensor with VTK on the CPU."""
    builder, plant, scene_graph, instance = object_scene_builder(files)
    core = RenderCameraCore(
        RENDERER, CameraInfo(width, height, fov_y), ClippingRange(0.05, 20.0), RigidTransform()
    )
    sensor = builder.AddSystem(
        RgbdSensor(
            scene_graph.world_frame_id(),
            RigidTransform(np.asarray(X_OC)),
            ColorRenderCamera(core, False),
            DepthRenderCamera(core, DepthRange(0.06, 19.0)),
        )
    )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    set_joint_positions(plant, plant_context, instance, joint_positions)
    sensor_context = sensor.GetMyContextFromRoot(context)
    rgb = np.array(sensor.color_image_output_port().Eval(sensor_context).data[:, :, :3])
    depth = np.array(sensor.depth_image_32F_output_port().Eval(sensor_context).data[:, :, 0])
    label = np.array(sensor.label_image_output_port().Eval(sensor_context).data[:, :, 0])
    bodies = [int(b) for b in plant.GetBodyIndices(instance)]
    return rgb, depth, np.isin(label, bodies)


def render_object(
    files: ObjectFiles, joint_positions: dict, X_OC, width=320, height=240, fov_y=np.radians(45.0)
) -> np.ndarray:
    """An RGB image (H×W×3 uint8); see `render_images`."""
    return render_images(files, joint_positions, X_OC, width, height, fov_y)[0]


def front_view(
    metadata: dict, joint_state=None, yaw_deg=30.0, elevation_deg=18.0, fov_y=np.radians(45.0), aspect=4 / 3
):
    """A fixed three-quarter view that fits the object in the given joint state."""
    bbox = posed_bbox(metadata, joint_state)
    direction = viewing_direction(np.radians(yaw_deg), np.radians(elevation_deg))
    centre = bbox.mean(axis=0)
    distance = fit_distance(bbox, direction, fov_y, aspect, margin=0.8)
    return look_at(centre + distance * direction, centre)


def open_fraction_state(metadata: dict, fraction: float) -> dict:
    return {j["name"]: fraction * j["upper"] for j in metadata["joints"]}


# ----------------------------------------------------------------------------------------
# Subcommands
# ----------------------------------------------------------------------------------------
def cmd_show(args) -> int:
    files = resolve_object(object_name(args.object, args.seed))
    meshcat = StartMeshcat()
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(time_step=0.0), builder)
    add_object(plant, files)
    add_floor(plant)
    plant.Finalize()
    AddDefaultVisualization(builder, meshcat)
    sliders = builder.AddSystem(JointSliders(meshcat, plant))
    diagram = builder.Build()
    print(f"{files.name}: {files.model_path}")
    print(f"Meshcat: {meshcat.web_url()}  (Ctrl-C to quit)")
    with contextlib.suppress(KeyboardInterrupt):
        sliders.Run(diagram, None)
    return 0


def contact_sheet_entries(seeds_per_category=3):
    """(label, object name, open fraction): category seeds open to various degrees (so the
    interiors show), the real-world-style objects closed."""
    entries = []
    for category in CATEGORIES:
        for seed in range(seeds_per_category):
            fraction = (0.0, 0.45, 0.8)[seed % 3]
            entries.append((f"{category}:{seed}", f"{category}:{seed}", fraction))
    for name in list_named_objects():
        # Cabinets a quarter open so that the hinge placement shows.
        fraction = {"drawer": 0.35, "cardboard_box": 0.35}.get(
            name, 0.25 if name.startswith("cabinet_") else 0.0
        )
        entries.append((name, name, fraction))
    return entries


def cmd_contact_sheet(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    entries = contact_sheet_entries(args.seeds)
    columns = args.columns
    rows = int(np.ceil(len(entries) / columns))
    figure, axes = plt.subplots(rows, columns, figsize=(columns * 2.6, rows * 2.2))
    start = time.time()
    for ax, (label, name, fraction) in zip(axes.ravel(), entries):
        files = resolve_object(name)
        state = open_fraction_state(files.metadata, fraction)
        X_OC = front_view(files.metadata, state)
        k = args.supersample  # Render larger and average down: anti-aliased thin edges.
        image = render_object(files, state, X_OC, args.width * k, args.height * k)
        image = image.reshape(args.height, k, args.width, k, 3).mean(axis=(1, 3))
        image = image.astype(np.uint8)
        ax.imshow(image)
        suffix = f" ({int(fraction * 100)}% open)" if fraction else ""
        ax.set_title(label + suffix, fontsize=7)
    for ax in axes.ravel():
        ax.axis("off")
    figure.tight_layout(pad=0.3)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(out, dpi=args.dpi)
    print(f"wrote {out} ({len(entries)} objects, {time.time() - start:.1f} s)")
    return 0


def make_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m aograsp_drake.scenes",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", required=True)
    show = sub.add_parser("show", help="show an object in Meshcat with joint sliders")
    show.add_argument(
        "object", help=f"a category ({', '.join(CATEGORIES)}), a real-world name or Category:seed"
    )
    show.add_argument("--seed", type=int, default=0)
    show.set_defaults(func=cmd_show)
    sheet = sub.add_parser("contact-sheet", help="render every category and real-world object")
    sheet.add_argument("--out", default="docs/objects_contact_sheet.png")
    sheet.add_argument("--seeds", type=int, default=3, help="seeds per category")
    sheet.add_argument("--columns", type=int, default=7)
    sheet.add_argument("--width", type=int, default=320)
    sheet.add_argument("--height", type=int, default=240)
    sheet.add_argument("--dpi", type=int, default=110)
    sheet.add_argument("--supersample", type=int, default=2)
    sheet.set_defaults(func=cmd_contact_sheet)
    suite = sub.add_parser("make-suite", help="write a suite of scenario YAMLs")
    suite.add_argument(
        "suite",
        choices=["realworld", "procedural"],
        help="realworld: the paper's 120 hardware-style scenes; procedural: the development suite of "
        "held-out procedural instances (a closed and an open cell per category)",
    )
    suite.add_argument("--out", help="default: scenarios/realworld, scenarios/procedural_<split>")
    suite.add_argument("--seed", type=int, default=0)
    suite.add_argument("--split", default="val", choices=["val", "test"], help="procedural: whose instances")
    suite.add_argument(
        "--scenes-per-cell",
        type=int,
        default=PROCEDURAL_SCENES_PER_CELL,
        help="procedural: scenes per cell (default %(default)s)",
    )
    suite.add_argument(
        "--instances",
        type=int,
        default=PROCEDURAL_INSTANCES_PER_CATEGORY,
        help="procedural: instances per category (default %(default)s)",
    )
    family = suite.add_mutually_exclusive_group()
    family.add_argument(
        "--turned",
        action="store_true",
        help="procedural: the family of side-hinged doors turned to hinge on top and below "
        "(default --out scenarios/procedural_<split>_turned)",
    )
    family.add_argument(
        "--handles",
        action="store_true",
        help="procedural: the family of doors given the real-world-style cabinet's four handle kinds "
        "(default --out scenarios/procedural_<split>_handles)",
    )
    suite.set_defaults(func=cmd_make_suite)
    return parser


def cmd_make_suite(args) -> int:
    from aograsp_drake.scene_suite import write_procedural_suite, write_realworld_suite

    if args.suite == "realworld":
        out = args.out or "scenarios/realworld"
        paths = write_realworld_suite(Path(out), seed=args.seed)
    else:
        for flag, value in (("--scenes-per-cell", args.scenes_per_cell), ("--instances", args.instances)):
            if value < 1:
                print(f"error: {flag}: must be at least 1, got {value}", file=sys.stderr)
                return 2
        family = "turned" if args.turned else "handles" if args.handles else "categories"
        out = args.out or f"scenarios/procedural_{args.split}" + (
            "" if family == "categories" else f"_{family}"
        )
        paths = write_procedural_suite(
            Path(out),
            seed=args.seed,
            split=args.split,
            scenes_per_cell=args.scenes_per_cell,
            instances_per_category=args.instances,
            family=family,
        )
    print(f"wrote {len(paths)} scenes and suite.csv to {out}")
    return 0


def main(argv=None) -> int:
    args = make_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
