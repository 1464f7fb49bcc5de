"""VRML 2.0 (VRML97, ISO/IEC 14772) export of the solved scene, as in the original method.

Levels
    wireframe : the outline of every face (IndexedLineSet), the measured points (PointSet)
        and the measurement / reference segments.
    shaded : adds the faces as IndexedFaceSets with a Material (diffuseColor = the face's
        mean colour in the photo, or its own colour; transparency).
    textured : faces with a rectified texture get an ImageTexture (a PNG file written beside
        the ``.wrl``, referenced by a relative URL) and TextureCoordinates.

Frames
    Coordinates in the file are the project's world frame (metres, Z up). VRML browsers
    take +Y as up, so everything sits inside one ``Transform { rotation 1 0 0 -pi/2 }``,
    which maps world (x, y, z) to VRML (x, z, -y). The Viewpoint is inside that Transform
    too, so its position is the solved camera centre C in world coordinates and its
    orientation the rotation taking VRML's default view (looking down -Z, +Y up) to the
    solved camera: ``R^T diag(1, -1, -1)`` as an axis-angle (R world-to-camera, OpenCV).
    ``fieldOfView`` is the angle of the image's shorter side (VRML's convention). VRML cannot
    express a principal point away from the image centre or lens distortion: the view
    matches the photo exactly only for a centred principal point (the undistorted photo).
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable, Iterable
from pathlib import Path

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from ..version import program_version
from .atomic import write_files
from .export_scene import ExportError, ExportScene

POINT_COLOR = (1.0, 0.85, 0.0)
LINE_COLOR = (1.0, 0.1, 0.1)
OUTLINE_COLOR = (0.1, 0.3, 1.0)


def vrml_name(text: str) -> str:
    """A valid VRML node name (DEF) from an id: letters, digits and underscores, not
    starting with a digit."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", text)
    return name if name and not name[0].isdigit() else f"_{name}"


def unique_names(ids: Iterable[str], make: Callable[[str], str] = vrml_name) -> list[str]:
    """``make(id)`` for each id, made unique (``_2``, ``_3``... appended in order) and unique
    without regard to case too (a case-insensitive file system): ids ``face-A`` and
    ``face_A`` must not become one texture file or one DEF name."""
    out, taken = [], set()
    for i in ids:
        base = make(i)
        name, k = base, 1
        while name.casefold() in taken:
            k += 1
            name = f"{base}_{k}"
        taken.add(name.casefold())
        out.append(name)
    return out


def texture_file_name(wrl_path: Path, face_id: str) -> str:
    """The texture file of one face when no other face's id gives the same name (see
    :func:`texture_file_names` for a whole scene)."""
    return f"{Path(wrl_path).stem}_{vrml_name(face_id)}.png"


def texture_file_names(out_path: Path, face_ids: Iterable[str]) -> list[str]:
    """The texture file names beside ``out_path`` of faces with ``face_ids``, unique:
    ``<stem>_<name>.png``."""
    stem = Path(out_path).stem
    return [f"{stem}_{n}.png" for n in unique_names(face_ids)]


def viewpoint_orientation(R: np.ndarray) -> tuple[np.ndarray, float]:
    """VRML Viewpoint ``orientation`` (unit axis, angle in radians) of a camera with
    world-to-camera rotation ``R`` (OpenCV frame)."""
    rv = Rotation.from_matrix(R.T @ np.diag([1.0, -1.0, -1.0])).as_rotvec()
    angle = float(np.linalg.norm(rv))
    axis = rv / angle if angle > 1e-12 else np.array([0.0, 0.0, 1.0])
    return axis, angle


def _f(x: float) -> str:
    return f"{x:.6f}".rstrip("0").rstrip(".") if abs(x) >= 1e-7 else "0"


def _vec(v: Iterable[float]) -> str:
    return " ".join(_f(float(x)) for x in v)


def _points(X: Iterable[Iterable[float]]) -> str:
    return ", ".join(_vec(x) for x in X)


def _string(s: str) -> str:
    return '"' + str(s).replace("\\", "\\\\").replace('"', '\\"') + '"'


def vrml_text(
    scene: ExportScene, texture_urls: dict[str, str] | list[str | None], title: str = ""
) -> str:
    """The ``.wrl`` text. ``texture_urls`` : the relative URL of each face's written
    texture (a list parallel to ``scene.faces``, None for none; or {face id: URL})."""
    if isinstance(texture_urls, dict):
        texture_urls = [texture_urls.get(f.id) for f in scene.faces]
    cam = scene.camera
    if cam is None:
        raise ExportError("the scene has no camera")
    axis, angle = viewpoint_orientation(cam.R)
    out = [
        "#VRML V2.0 utf8",
        f"# sv3dvision {program_version()}: scene reconstructed from a single photograph",
        "# coordinates: metres, world Z up (the top Transform turns Z up into VRML's Y up)",
        f"WorldInfo {{ title {_string(title or 'sv3dvision scene')} "
        f"info [ {_string('level: ' + scene.level)} {_string('sv3dvision ' + program_version())} ] }}",
        'NavigationInfo { type [ "EXAMINE", "ANY" ] headlight TRUE }',
        "Transform {",
        f"  rotation 1 0 0 {_f(-math.pi / 2)}",
        "  children [",
        f"    DEF photo_camera Viewpoint {{ position {_vec(cam.C)} orientation {_vec(axis)} {_f(angle)}"
        f' fieldOfView {_f(cam.min_fov)} description "solved camera (photo viewpoint)" }}',
    ]
    for face, name, url in zip(scene.faces, unique_names(f.id for f in scene.faces), texture_urls):
        if scene.level != "wireframe":
            mat = (
                f"material Material {{ diffuseColor {_vec(face.color)} "
                f"transparency {_f(face.transparency)} }}"
            )
            tex = ""
            if url is not None and face.uv is not None:
                tex = f" texture ImageTexture {{ url {_string(url)} repeatS FALSE repeatT FALSE }}"
                mat = "material Material { diffuseColor 1 1 1 }"
            idx = " ".join(f"{a} {b} {c} -1" for a, b, c in face.triangles)
            geo = [
                "      geometry IndexedFaceSet { solid FALSE ccw TRUE",
                f"        coord Coordinate {{ point [ {_points(face.vertices)} ] }}",
                f"        coordIndex [ {idx} ]",
            ]
            if tex and face.uv is not None:  # (tex implies uv; spelt out for mypy)
                geo.append(f"        texCoord TextureCoordinate {{ point [ {_points(face.uv)} ] }}")
                geo.append(f"        texCoordIndex [ {idx} ]")
            geo.append("      }")
            out += (
                [f"    DEF face_{name} Shape {{", f"      appearance Appearance {{ {mat}{tex} }}"]
                + geo
                + ["    }"]
            )
        ring = " ".join(str(i) for i in range(len(face.vertices)))
        out.append(
            f"    DEF outline_{name} Shape {{ appearance Appearance {{ material Material "
            f"{{ emissiveColor {_vec(OUTLINE_COLOR)} diffuseColor 0 0 0 }} }} "
            f"geometry IndexedLineSet {{ coord Coordinate {{ point [ {_points(face.vertices)} ] }} "
            f"coordIndex [ {ring} 0 -1 ] }} }}"
        )
    if scene.points:
        ids = list(scene.points)
        out.append(f"    # points: {', '.join(ids)}")
        out.append(
            f"    DEF measured_points Shape {{ appearance Appearance {{ material Material "
            f"{{ emissiveColor {_vec(POINT_COLOR)} }} }} geometry PointSet {{ coord Coordinate "
            f"{{ point [ {_points([scene.points[i] for i in ids])} ] }} }} }}"
        )
    if scene.lines:
        pts = [p for _, a, b in scene.lines for p in (a, b)]
        idx = " ".join(f"{2 * k} {2 * k + 1} -1" for k in range(len(scene.lines)))
        out.append(f"    # lines: {', '.join(label for label, _, _ in scene.lines)}")
        out.append(
            f"    DEF measurement_lines Shape {{ appearance Appearance {{ material Material "
            f"{{ emissiveColor {_vec(LINE_COLOR)} }} }} geometry IndexedLineSet {{ coord "
            f"Coordinate {{ point [ {_points(pts)} ] }} coordIndex [ {idx} ] }} }}"
        )
    out += ["  ]", "}", ""]
    return "\n".join(out)


def png_bytes(rgb: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - encoding an in-memory uint8 array does not fail
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def vrml_files(
    scene: ExportScene, path: str | os.PathLike[str], title: str = ""
) -> list[tuple[Path, bytes]]:
    """The files of a VRML export, (path, bytes) each: at the textured level one PNG per
    textured face beside ``path`` (unique names, :func:`texture_file_names`), then the
    ``.wrl`` itself, last."""
    path = Path(path)
    files: list[tuple[Path, bytes]] = []
    urls: list[str | None] = [None] * len(scene.faces)
    if scene.level == "textured":
        names = texture_file_names(path, [f.id for f in scene.faces])
        for k, (face, name) in enumerate(zip(scene.faces, names)):
            if face.texture is not None:
                files.append((path.parent / name, png_bytes(face.texture)))
                urls[k] = name
    files.append((path, vrml_text(scene, urls, title).encode("utf-8", "surrogateescape")))
    return files


def write_vrml(scene: ExportScene, path: str | os.PathLike[str], title: str = "") -> list[Path]:
    """Write :func:`vrml_files` as one set (:func:`sv3dvision.io.atomic.write_files`: all
    or nothing, the .wrl last). Returns the files written."""
    return write_files(vrml_files(scene, path, title))
