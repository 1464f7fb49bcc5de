"""Wavefront OBJ (+ MTL) and PLY export of the faces' geometry.

Both keep the project's world frame as is (metres, Z up, floor Z = 0), stated in a header
comment; an importer that assumes Y up (Blender's OBJ default) must be told "Z up".

OBJ
    ``v``/``vt``/``vn``/``f`` per face, one ``usemtl`` per face; the MTL gives ``Kd`` (the
    face's colour), ``d`` (1 - transparency) and, for textured faces, ``map_Kd`` naming a PNG
    written beside the .obj (OBJ texture coordinates have their origin bottom-left, as ours).
PLY
    ASCII, one vertex list (x, y, z, red, green, blue: the face's mean colour) and one face
    list (vertex_indices, triangles); each face has its own vertices so colours stay per face.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..version import program_version
from .atomic import write_files
from .export_scene import ExportScene
from .export_vrml import png_bytes, texture_file_names, unique_names

HEADER = "sv3dvision {v}: world frame, metres, Z up (floor Z = 0)"


def _f(x: float) -> str:
    return f"{float(x):.6f}"


def obj_texts(
    scene: ExportScene, mtl_name: str, texture_names: dict[str, str] | list[str | None]
) -> tuple[str, str]:
    """(OBJ text, MTL text). ``texture_names``: each face's texture file (a list parallel to
    ``scene.faces``, None for none; or {face id: name})."""
    if isinstance(texture_names, dict):
        texture_names = [texture_names.get(f.id) for f in scene.faces]
    obj = [f"# {HEADER.format(v=program_version())}", f"mtllib {mtl_name}"]
    mtl = [f"# {HEADER.format(v=program_version())}"]
    nv = nt = nn = 0
    for face, name, tex in zip(scene.faces, unique_names(f.id for f in scene.faces), texture_names):
        mtl += [
            f"newmtl {name}",
            "Ka 0 0 0",
            "Ks 0 0 0",
            "illum 1",
            "Kd " + " ".join(_f(c) for c in face.color),
            f"d {_f(1.0 - face.transparency)}",
        ]
        if tex:
            mtl[-2] = "Kd 1 1 1"
            mtl.append(f"map_Kd {tex}")
        obj += [f"o {name}", f"usemtl {name}"]
        obj += [f"v {_f(x)} {_f(y)} {_f(z)}" for x, y, z in face.vertices]
        has_uv = tex is not None and face.uv is not None
        if has_uv and face.uv is not None:  # (has_uv says so; mypy needs it spelt out)
            obj += [f"vt {_f(s)} {_f(t)}" for s, t in face.uv]
        obj.append("vn " + " ".join(_f(c) for c in face.normal))
        for tri in face.triangles:
            if has_uv:
                obj.append("f " + " ".join(f"{nv + i + 1}/{nt + i + 1}/{nn + 1}" for i in tri))
            else:
                obj.append("f " + " ".join(f"{nv + i + 1}//{nn + 1}" for i in tri))
        nv += len(face.vertices)
        nt += len(face.vertices) if has_uv else 0
        nn += 1
    return "\n".join(obj) + "\n", "\n".join(mtl) + "\n"


def obj_files(scene: ExportScene, path: str | os.PathLike[str]) -> list[tuple[Path, bytes]]:
    """The files of an OBJ export, (path, bytes) each: (textured level) one PNG per textured
    face (unique names), the .mtl beside the .obj, the .obj last."""
    path = Path(path)
    files: list[tuple[Path, bytes]] = []
    names: list[str | None] = [None] * len(scene.faces)
    if scene.level == "textured":
        unique = texture_file_names(path, [f.id for f in scene.faces])
        for k, (face, name) in enumerate(zip(scene.faces, unique)):
            if face.texture is not None:
                files.append((path.parent / name, png_bytes(face.texture)))
                names[k] = name
    mtl_path = path.with_suffix(".mtl")
    obj, mtl = obj_texts(scene, mtl_path.name, names)
    # file names that are not UTF-8 are written as their own bytes, so the links resolve
    return files + [
        (mtl_path, mtl.encode("utf-8", "surrogateescape")),
        (path, obj.encode("utf-8", "surrogateescape")),
    ]


def write_obj(scene: ExportScene, path: str | os.PathLike[str]) -> list[Path]:
    """Write :func:`obj_files` as one set (all or nothing, the .obj last)."""
    return write_files(obj_files(scene, path))


def ply_text(scene: ExportScene) -> str:
    verts: list[str] = []
    faces: list[str] = []
    for face in scene.faces:
        base = len(verts)
        rgb = [int(round(255 * min(max(c, 0.0), 1.0))) for c in face.color]
        verts += [
            f"{_f(x)} {_f(y)} {_f(z)} {rgb[0]} {rgb[1]} {rgb[2]}" for x, y, z in face.vertices
        ]
        faces += [f"3 {base + a} {base + b} {base + c}" for a, b, c in face.triangles]
    head = [
        "ply",
        "format ascii 1.0",
        f"comment {HEADER.format(v=program_version())}",
        f"comment faces: {', '.join(f.id for f in scene.faces)}",
        f"element vertex {len(verts)}",
        "property float x",
        "property float y",
        "property float z",
        "property uchar red",
        "property uchar green",
        "property uchar blue",
        f"element face {len(faces)}",
        "property list uchar int vertex_indices",
        "end_header",
    ]
    return "\n".join(head + verts + faces) + "\n"


def ply_files(scene: ExportScene, path: str | os.PathLike[str]) -> list[tuple[Path, bytes]]:
    return [(Path(path), ply_text(scene).encode("utf-8"))]


def write_ply(scene: ExportScene, path: str | os.PathLike[str]) -> list[Path]:
    return write_files(ply_files(scene, path))
