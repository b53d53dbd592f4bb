"""The Panda conversion: decimated visual meshes (the replay's size), collision untouched."""

import xml.etree.ElementTree as ET

import numpy as np
import trimesh

from aograsp_drake.robot_models import example_robot_data_dir, panda_arm_urdf


def _faces(path) -> int:
    return sum(len(mesh.faces) for mesh in trimesh.load(path, force="scene").geometry.values())


def test_visual_meshes_are_decimated_and_collision_is_untouched():
    urdf = panda_arm_urdf()
    source_dir = example_robot_data_dir()
    converted = ET.parse(urdf).getroot()
    source = ET.parse(source_dir / "urdf" / "panda_collision.urdf").getroot()
    total_source = total_converted = 0
    meshes = [mesh for link in converted.iter("link") for mesh in link.findall("visual/geometry/mesh")]
    assert len(meshes) == 8
    for mesh in meshes:
        name = mesh.get("filename")
        faces = _faces(urdf.parent / name)
        source_faces = _faces(source_dir / "meshes" / "visual" / name.replace(".gltf", ".dae"))
        # Decimated, but enough triangles left for the link's shape (>= 600 per link).
        assert 600 <= faces < 0.15 * source_faces, name
        total_source += source_faces
        total_converted += faces
    assert total_converted < 0.12 * total_source
    assert sum((urdf.parent / f"link{i}.gltf").stat().st_size for i in range(8)) < 1_000_000

    def collisions(robot):
        return {
            link.get("name"): [ET.tostring(c) for c in link.iter("collision")] for link in robot.iter("link")
        }

    source_collisions = collisions(source)
    for link, elements in collisions(converted).items():
        assert elements == source_collisions[link], link


def test_decimated_links_keep_their_extent_and_colours():
    urdf = panda_arm_urdf()
    source_dir = example_robot_data_dir()
    for i in range(8):
        source = trimesh.load(source_dir / "meshes" / "visual" / f"link{i}.dae", force="scene")
        converted = trimesh.load(urdf.parent / f"link{i}.gltf", force="scene")
        # Sorted extents: the conversion's quarter turn about x does not change them.
        np.testing.assert_allclose(np.sort(converted.extents), np.sort(source.extents), rtol=0.03, atol=0.003)
        colours = {tuple(m.visual.material.baseColorFactor) for m in converted.geometry.values()}
        source_colours = {tuple(m.visual.material.baseColorFactor) for m in source.geometry.values()}
        assert colours == source_colours, i
