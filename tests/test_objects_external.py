"""Bring-your-own objects: a PartNet-Mobility-style folder and a plain URDF."""

import json

import numpy as np
import pytest
import trimesh
from pydrake.geometry import Convex, Role
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlantConfig
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from aograsp_drake.objects import resolve_object
from aograsp_drake.objects.external import (
    convex_decomposition,
    load_model,
    load_partnet_mobility,
)
from aograsp_drake.scenes import add_object

# A PartNet-Mobility-like cabinet: meshes y-up with the front at +z (ShapeNet style); the
# URDF's fixed root joint turns them z-up, front +x (SAPIEN's convention). The door's
# limits are [-1.5, 0], so the loader must flip it to make q = 0 closed and q > 0 open.
MOBILITY_URDF = """<?xml version="1.0"?>
<robot name="cabinet_like">
  <link name="base"/>
  <link name="link_0">
    <visual><geometry><mesh filename="textured_objs/door.obj"/></geometry></visual>
    <collision><geometry><mesh filename="textured_objs/door.obj"/></geometry></collision>
  </link>
  <joint name="joint_0" type="revolute">
    <origin xyz="0.2 0 0.21"/>
    <axis xyz="0 1 0"/>
    <child link="link_0"/><parent link="link_1"/>
    <limit lower="-1.5" upper="0.0"/>
  </joint>
  <link name="link_1">
    <visual><geometry><mesh filename="textured_objs/body.obj"/></geometry></visual>
    <collision><geometry><mesh filename="textured_objs/body.obj"/></geometry></collision>
  </link>
  <joint name="joint_1" type="fixed">
    <origin rpy="1.570796326794897 0 1.570796326794897" xyz="0 0 0"/>
    <child link="link_1"/><parent link="base"/>
  </joint>
</robot>
"""


def write_partnet_folder(folder):
    (folder / "textured_objs").mkdir(parents=True)
    # Body (y up, front +z): an open-front box of 5 walls, 0.4 wide, 0.5 tall, 0.4 deep.
    walls = [
        ([0.4, 0.02, 0.4], [0, -0.24, 0]),
        ([0.4, 0.02, 0.4], [0, 0.24, 0]),
        ([0.02, 0.5, 0.4], [-0.19, 0, 0]),
        ([0.02, 0.5, 0.4], [0.19, 0, 0]),
        ([0.4, 0.5, 0.02], [0, 0, -0.19]),
    ]
    body = trimesh.util.concatenate(
        [trimesh.creation.box(s, trimesh.transformations.translation_matrix(p)) for s, p in walls]
    )
    body.export(folder / "textured_objs" / "body.obj")
    # Door in the door link frame (hinge line at its origin, leaf toward -x, in front).
    door = trimesh.creation.box(
        [0.4, 0.5, 0.02], trimesh.transformations.translation_matrix([-0.2, 0, 0.011])
    )
    door.export(folder / "textured_objs" / "door.obj")
    (folder / "mobility.urdf").write_text(MOBILITY_URDF)
    (folder / "meta.json").write_text(json.dumps({"model_cat": "StorageFurniture"}))
    (folder / "mobility_v2.json").write_text(
        json.dumps(
            [
                {"id": 0, "parent": 1, "joint": "hinge", "name": "rotation_door"},
                {"id": 1, "parent": -1, "joint": "heavy", "name": "cabinet_frame"},
            ]
        )
    )


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("AOGRASP_CACHE", str(tmp_path / "cache"))


def simulate_push(files, effort, duration=1.0):
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=2e-3, discrete_contact_approximation="sap"), builder
    )
    add_object(plant, files)
    plant.Finalize()
    diagram = builder.Build()
    shapes = [
        scene_graph.model_inspector().GetShape(g)
        for g in scene_graph.model_inspector().GetAllGeometryIds(Role.kProximity)
    ]
    simulator = Simulator(diagram)
    plant_context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    plant.get_applied_generalized_force_input_port().FixValue(plant_context, [effort])
    simulator.AdvanceTo(duration)
    return shapes, plant.GetPositions(plant_context)[0]


def test_partnet_folder_loads_with_convex_colliders_and_derived_metadata(tmp_path, cache):
    folder = tmp_path / "12345"
    write_partnet_folder(folder)
    # "components" (one hull per connected piece) keeps the test fast; the default uses
    # coacd, which takes tens of seconds per mesh (cached).
    files = load_partnet_mobility(folder, decomposition="components")
    meta = files.metadata
    assert meta["category"] == "StorageFurniture"
    (joint,) = meta["joints"]
    assert joint["type"] == "revolute" and joint["lower"] == 0.0
    assert np.isclose(joint["upper"], 1.5)
    assert meta["parts"] == [{"link": "link_0", "joint": "joint_0", "kind": "door", "handles": []}]
    assert np.allclose(meta["bbox"]["min"][2], 0.0, atol=1e-6)  # O at the bottom centre.
    assert np.allclose(np.add(meta["bbox"]["min"][:2], meta["bbox"]["max"][:2]), 0, atol=1e-6)
    assert np.allclose(np.abs(joint["axis"]), [0, 0, 1], atol=1e-6)  # Side hinge, z up.
    shapes, q = simulate_push(files, effort=2.0)
    assert len(shapes) == 6 and all(isinstance(s, Convex) for s in shapes)
    assert 0.5 < q <= 1.5 + 0.02  # Positive effort opens it, up to its (flipped) limit.
    again = load_partnet_mobility(folder, decomposition="components")
    assert again.model_path == files.model_path  # Cached, keyed by the folder's content.
    assert again.model_path.stat().st_mtime_ns == files.model_path.stat().st_mtime_ns


def test_plain_urdf_gets_metadata_derived_from_its_joints(tmp_path, cache):
    folder = tmp_path / "mine"
    write_partnet_folder(folder)
    files = resolve_object(str(folder / "mobility.urdf"))  # A path resolves to load_model.
    assert files.name == "mobility"
    assert files.model_path == (folder / "mobility.urdf").resolve()
    assert [j["name"] for j in files.metadata["joints"]] == ["joint_0"]
    assert files.metadata["joints"][0]["lower"] == -1.5
    assert files.metadata["joints"][0]["closed_position"] == 0.0
    with pytest.raises(ValueError, match="metadata"):
        load_model(tmp_path / "model.sdf")


def test_convex_decomposition_components_are_convex_and_cover_the_parts():
    pieces = convex_decomposition(
        trimesh.util.concatenate(
            [
                trimesh.creation.box([0.1, 0.1, 0.1]),
                trimesh.creation.icosphere(radius=0.05).apply_translation([0.3, 0, 0]),
            ]
        ),
        method="components",
    )
    assert len(pieces) == 2 and all(p.is_convex for p in pieces)
    assert np.isclose(sum(p.volume for p in pieces), 0.001 + 4 / 3 * np.pi * 0.05**3, rtol=0.05)
