"""glTF 2.0 / GLB export of the sample room, read back with trimesh: meshes, texture
coordinates, textures and the camera node where the solved camera is."""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest
import trimesh

from sv3dvision.io.export_gltf import A_GLTF, write_gltf

from .sample_scene import projected, sample_scene, solved_sample


@pytest.fixture(scope="module", params=["glb", "gltf"])
def loaded(request, tmp_path_factory):
    path = tmp_path_factory.mktemp("gltf") / f"room.{request.param}"
    scene = sample_scene("textured")
    write_gltf(scene, path)
    return scene, path, trimesh.load(path)


def _same_set(A, B, tol):
    d = np.linalg.norm(np.asarray(A)[:, None, :] - np.asarray(B)[None, :, :], axis=2)
    return d.min(axis=1).max() < tol and d.min(axis=0).max() < tol


def test_meshes_uvs_and_textures(loaded):
    scene, path, tm = loaded
    for face in scene.faces:
        g = tm.geometry[face.id]
        # positions in glTF's Y-up frame: (x, y, z)_gltf = (x, z, -y)_world
        assert _same_set(g.vertices, (A_GLTF @ face.vertices.T).T, 1e-5)
        assert len(g.faces) == len(face.triangles)
        # trimesh returns UVs with the origin bottom-left, like ours: pair them by vertex
        gw = (np.linalg.inv(A_GLTF) @ g.vertices.T).T
        for X, uv in zip(gw, g.visual.uv):
            k = np.argmin(np.linalg.norm(face.vertices - X, axis=1))
            assert np.allclose(uv, face.uv[k], atol=1e-5)
        img = np.asarray(g.visual.material.baseColorTexture)
        assert img.shape[:2] == face.texture.shape[:2]
        assert np.array_equal(img[..., :3], face.texture)  # PNG: lossless


def test_points_and_lines(loaded):
    scene, _, tm = loaded
    pts = tm.geometry["measured_points"].vertices
    assert _same_set(pts, (A_GLTF @ np.array(list(scene.points.values())).T).T, 1e-5)
    assert "measurement_lines" in tm.geometry


def test_camera_node_is_the_solved_camera(loaded):
    scene, _, tm = loaded
    _, solution, _ = solved_sample()
    cam = solution.camera
    assert tm.has_camera
    T = tm.camera_transform
    assert np.allclose(T[:3, 3], A_GLTF @ cam.C, atol=1e-6)
    assert np.allclose(T[:3, :3], A_GLTF @ cam.R.T @ np.diag([1, -1, -1]), atol=1e-6)
    assert tm.camera.fov[1] == pytest.approx(
        np.degrees(2 * np.arctan(solution.height / (2 * cam.f))), abs=1e-6
    )
    # the glTF camera (looking down -Z, +Y up) projects the faces where the photo shows them
    W, H = solution.width, solution.height
    f = (H / 2) / np.tan(np.radians(tm.camera.fov[1]) / 2)
    X = np.vstack([face.vertices for face in scene.faces])
    q = (np.linalg.inv(T) @ np.column_stack([(A_GLTF @ X.T).T, np.ones(len(X))]).T)[:3]
    px = np.column_stack([(W - 1) / 2 + f * q[0] / -q[2], (H - 1) / 2 - f * q[1] / -q[2]])
    assert np.abs(px - projected(solution, X)).max() < 0.01


def test_glb_container_is_valid(tmp_path):
    scene = sample_scene("shaded")
    path = tmp_path / "s.glb"
    write_gltf(scene, path)
    data = path.read_bytes()
    magic, version, length = struct.unpack("<4sII", data[:12])
    assert (magic, version, length) == (b"glTF", 2, len(data))
    jlen, jtype = struct.unpack("<I4s", data[12:20])
    assert jtype == b"JSON" and jlen % 4 == 0
    doc = json.loads(data[20 : 20 + jlen])
    blen, btype = struct.unpack("<I4s", data[20 + jlen : 28 + jlen])
    assert btype == b"BIN\x00" and blen == doc["buffers"][0]["byteLength"]
    for bv in doc["bufferViews"]:
        assert bv["byteOffset"] % 4 == 0 and bv["byteOffset"] + bv["byteLength"] <= blen
    assert "images" not in doc  # shaded: colours, no textures
    assert doc["cameras"][0]["type"] == "perspective"
