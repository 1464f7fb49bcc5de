"""OBJ+MTL and PLY export of the sample room, read back with trimesh."""

from __future__ import annotations

import numpy as np
import trimesh

from sv3dvision.io.export_mesh import write_obj, write_ply

from .sample_scene import sample_scene


def test_obj_with_mtl_and_textures(tmp_path):
    scene = sample_scene("textured")
    files = write_obj(scene, tmp_path / "room.obj")
    assert (tmp_path / "room.mtl") in files
    mtl = (tmp_path / "room.mtl").read_text()
    assert mtl.count("map_Kd room_") == sum(f.texture is not None for f in scene.faces)
    tm = trimesh.load(tmp_path / "room.obj")
    geoms = list(tm.geometry.values())
    assert len(geoms) == len(scene.faces)
    assert sum(len(g.faces) for g in geoms) == sum(len(f.triangles) for f in scene.faces)
    V = np.vstack([g.vertices for g in geoms])
    W = np.vstack([f.vertices for f in scene.faces])
    d = np.linalg.norm(V[:, None] - W[None], axis=2)
    assert d.min(axis=1).max() < 2e-6 and d.min(axis=0).max() < 2e-6  # world frame, Z up
    for g in geoms:  # textured, with the texture image of the right size
        assert g.visual.kind == "texture" and len(g.visual.uv) == len(g.vertices)
        face = next(
            f
            for f in scene.faces
            if len(f.vertices) == len(g.vertices)
            and np.allclose(np.sort(f.vertices, axis=0), np.sort(g.vertices, axis=0), atol=2e-6)
        )
        assert np.asarray(g.visual.material.image).shape[:2] == face.texture.shape[:2]


def test_ply_faces_and_colours(tmp_path):
    scene = sample_scene("shaded")
    write_ply(scene, tmp_path / "room.ply")
    tm = trimesh.load(tmp_path / "room.ply", process=False)
    assert len(tm.faces) == sum(len(f.triangles) for f in scene.faces)
    assert np.allclose(tm.vertices, np.vstack([f.vertices for f in scene.faces]), atol=2e-6)
    first = np.array(scene.faces[0].color) * 255
    assert np.allclose(tm.visual.vertex_colors[0, :3], np.round(first), atol=1)
