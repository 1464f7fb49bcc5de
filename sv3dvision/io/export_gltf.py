"""glTF 2.0 export (``.glb`` binary or ``.gltf`` with embedded buffers) of the solved scene.

Written directly from the specification (JSON + one binary buffer; no third-party writer, so
the io layer stays free of GUI/graphics packages and every field is under our control).

Axes
    glTF is Y-up (right-handed, +Y up, cameras look down -Z with +Y up). Every world point
    (metres, Z up) is written as ``A @ X`` with ``A = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]``,
    i.e. glTF (x, y, z) = world (x, z, -y). Blender's importer turns glTF's Y-up back into
    its own Z-up, so the scene reappears in the project's world coordinates there.
Camera
    One node ``photo_camera`` with a perspective camera: translation ``A C``, rotation the
    quaternion of ``A R^T diag(1, -1, -1)`` (R world-to-camera, OpenCV), ``yfov = 2 atan(H /
    2f)``, ``aspectRatio = W / H``. glTF cannot express a principal point away from the image
    centre or lens distortion.
Content
    One mesh per face (triangles, normals, TEXCOORD_0 and a PNG baseColorTexture when
    textured, else baseColorFactor = the face's colour with alpha = 1 - transparency),
    materials unlit (KHR_materials_unlit: the texture *is* the photo's light) and double
    sided; the measured points as a POINTS primitive and the measurement segments as LINES.
    glTF texture coordinates have their origin at the top-left of the image, so v is
    written as 1 - v.
"""

from __future__ import annotations

import base64
import json
import os
import struct
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from ..version import program_version
from .atomic import write_files
from .export_scene import ExportError, ExportScene
from .export_vrml import LINE_COLOR, POINT_COLOR, png_bytes

A_GLTF = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
FLOAT, UINT32 = 5126, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
POINTS, LINES, TRIANGLES = 0, 1, 4


class _Builder:
    """Accumulates the binary buffer and the JSON arrays."""

    def __init__(self) -> None:
        self.bin = bytearray()
        self.doc: dict[str, Any] = {
            "asset": {"version": "2.0", "generator": f"sv3dvision {program_version()}"},
            "scene": 0,
            "scenes": [{"nodes": []}],
            "nodes": [],
            "meshes": [],
            "materials": [],
            "accessors": [],
            "bufferViews": [],
            "buffers": [],
            "extensionsUsed": ["KHR_materials_unlit"],
        }

    def view(self, data: bytes, target: int | None = None) -> int:
        while len(self.bin) % 4:
            self.bin.append(0)
        bv: dict[str, Any] = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            bv["target"] = target
        self.bin.extend(data)
        self.doc["bufferViews"].append(bv)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, arr: np.ndarray, kind: str, target: int | None, minmax: bool = False) -> int:
        ctype = UINT32 if arr.dtype.kind in "iu" else FLOAT
        arr = np.ascontiguousarray(arr, dtype=np.uint32 if ctype == UINT32 else np.float32)
        acc: dict[str, Any] = {
            "bufferView": self.view(arr.tobytes(), target),
            "componentType": ctype,
            "count": int(arr.shape[0]),
            "type": kind,
        }
        if minmax:
            acc["min"] = [float(x) for x in arr.min(axis=0)]
            acc["max"] = [float(x) for x in arr.max(axis=0)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def material(
        self, name: str, color: tuple[float, float, float], alpha: float, texture: bytes | None
    ) -> int:
        pbr: dict[str, Any] = {
            "baseColorFactor": [float(c) for c in color] + [float(alpha)],
            "metallicFactor": 0.0,
            "roughnessFactor": 1.0,
        }
        if texture is not None:
            img = self.view(texture)
            self.doc.setdefault("images", []).append(
                {"bufferView": img, "mimeType": "image/png", "name": name}
            )
            self.doc.setdefault(
                "samplers", [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}]
            )
            self.doc.setdefault("textures", []).append(
                {"sampler": 0, "source": len(self.doc["images"]) - 1}
            )
            pbr["baseColorTexture"] = {"index": len(self.doc["textures"]) - 1}
            pbr["baseColorFactor"] = [1.0, 1.0, 1.0, 1.0]
        mat: dict[str, Any] = {
            "name": name,
            "pbrMetallicRoughness": pbr,
            "doubleSided": True,
            "extensions": {"KHR_materials_unlit": {}},
        }
        if alpha < 1.0 and texture is None:
            mat["alphaMode"] = "BLEND"
        self.doc["materials"].append(mat)
        return len(self.doc["materials"]) - 1

    def mesh_node(self, name: str, primitive: dict[str, Any]) -> None:
        self.doc["meshes"].append({"name": name, "primitives": [primitive]})
        self.doc["nodes"].append({"name": name, "mesh": len(self.doc["meshes"]) - 1})
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)


def camera_node(scene: ExportScene) -> tuple[dict[str, Any], dict[str, Any]]:
    """(camera, node) JSON of the solved camera (see the module doc)."""
    cam = scene.camera
    if cam is None:
        raise ExportError("the scene has no camera")
    M = A_GLTF @ cam.cam_to_world_gl()
    q = Rotation.from_matrix(M).as_quat()  # x, y, z, w (glTF's order)
    camera = {
        "name": "photo_camera",
        "type": "perspective",
        "perspective": {"yfov": cam.yfov, "aspectRatio": cam.width / cam.height, "znear": 0.01},
    }
    node = {
        "name": "photo_camera",
        "camera": 0,
        "rotation": [float(x) for x in q],
        "translation": [float(x) for x in A_GLTF @ cam.C],
    }
    return camera, node


def gltf_document(scene: ExportScene) -> tuple[dict[str, Any], bytes]:
    """The glTF JSON (without ``buffers``) and its binary buffer."""
    b = _Builder()
    for face in scene.faces:
        if scene.level == "wireframe":
            ring = np.array([[i, (i + 1) % len(face.vertices)] for i in range(len(face.vertices))])
            prim = {
                "attributes": {
                    "POSITION": b.accessor((A_GLTF @ face.vertices.T).T, "VEC3", ARRAY_BUFFER, True)
                },
                "indices": b.accessor(ring.reshape(-1), "SCALAR", ELEMENT_ARRAY_BUFFER),
                "mode": LINES,
                "material": b.material(f"outline_{face.id}", (0.1, 0.3, 1.0), 1.0, None),
            }
            b.mesh_node(f"outline_{face.id}", prim)
            continue
        P = (A_GLTF @ face.vertices.T).T
        N = np.tile(A_GLTF @ face.normal, (len(P), 1))
        attrs = {
            "POSITION": b.accessor(P, "VEC3", ARRAY_BUFFER, True),
            "NORMAL": b.accessor(N, "VEC3", ARRAY_BUFFER),
        }
        tex = None
        if face.texture is not None and face.uv is not None:
            uv = np.column_stack([face.uv[:, 0], 1.0 - face.uv[:, 1]])
            attrs["TEXCOORD_0"] = b.accessor(uv, "VEC2", ARRAY_BUFFER)
            tex = png_bytes(face.texture)
        prim = {
            "attributes": attrs,
            "indices": b.accessor(face.triangles.reshape(-1), "SCALAR", ELEMENT_ARRAY_BUFFER),
            "mode": TRIANGLES,
            "material": b.material(face.id, face.color, 1.0 - face.transparency, tex),
        }
        b.mesh_node(face.id, prim)
    if scene.points:
        P = (A_GLTF @ np.array(list(scene.points.values())).T).T
        b.mesh_node(
            "measured_points",
            {
                "attributes": {"POSITION": b.accessor(P, "VEC3", ARRAY_BUFFER, True)},
                "mode": POINTS,
                "material": b.material("points", POINT_COLOR, 1.0, None),
            },
        )
        b.doc["nodes"][-1]["extras"] = {"point_ids": list(scene.points)}
    if scene.lines:
        P = np.array([p for _, a, c in scene.lines for p in (a, c)])
        b.mesh_node(
            "measurement_lines",
            {
                "attributes": {
                    "POSITION": b.accessor((A_GLTF @ P.T).T, "VEC3", ARRAY_BUFFER, True)
                },
                "mode": LINES,
                "material": b.material("lines", LINE_COLOR, 1.0, None),
            },
        )
        b.doc["nodes"][-1]["extras"] = {"labels": [label for label, _, _ in scene.lines]}
    camera, node = camera_node(scene)
    b.doc["cameras"] = [camera]
    b.doc["nodes"].append(node)
    b.doc["scenes"][0]["nodes"].append(len(b.doc["nodes"]) - 1)
    b.doc["extras"] = {"world_frame": "project world (m, Z up) written as glTF (x, z, -y)"}
    while len(b.bin) % 4:
        b.bin.append(0)
    return b.doc, bytes(b.bin)


def glb_bytes(scene: ExportScene) -> bytes:
    """The scene as a binary glTF (.glb): 12-byte header, JSON chunk, BIN chunk."""
    doc, binary = gltf_document(scene)
    doc["buffers"] = [{"byteLength": len(binary)}]
    js = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    js += b" " * (-len(js) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    return (
        struct.pack("<4sII", b"glTF", 2, total)
        + struct.pack("<I4s", len(js), b"JSON")
        + js
        + struct.pack("<I4s", len(binary), b"BIN\x00")
        + binary
    )


def gltf_text(scene: ExportScene) -> str:
    """The scene as a single self-contained ``.gltf`` (buffer as a base64 data URI)."""
    doc, binary = gltf_document(scene)
    doc["buffers"] = [
        {
            "byteLength": len(binary),
            "uri": "data:application/octet-stream;base64,"
            + base64.b64encode(binary).decode("ascii"),
        }
    ]
    return json.dumps(doc, indent=1)


def gltf_files(
    scene: ExportScene, path: str | os.PathLike[str], binary: bool | None = None
) -> list[tuple[Path, bytes]]:
    """The one file of a glTF export (buffers embedded): a binary ``.glb`` or a text
    ``.gltf`` (``binary``; default: by the file's suffix)."""
    path = Path(path)
    if binary is None:
        binary = path.suffix.lower() != ".gltf"
    return [(path, glb_bytes(scene) if binary else gltf_text(scene).encode("utf-8"))]


def write_gltf(
    scene: ExportScene, path: str | os.PathLike[str], binary: bool | None = None
) -> list[Path]:
    """Write :func:`gltf_files` (atomically, or in place to a device or FIFO)."""
    return write_files(gltf_files(scene, path, binary))
