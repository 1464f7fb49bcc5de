"""What every 3-D export writes: the solved scene as faces, points, lines and the camera.

Built once from the project, its solution and the photo, then handed to the writers
(:mod:`.export_vrml`, :mod:`.export_gltf`, :mod:`.export_mesh`). Coordinates are the
project's world frame (metres, Z up, floor Z = 0; see :mod:`sv3dvision.core`); a writer
whose format has another convention (glTF is Y-up) converts and says so.

Faces come from the caller (a list of :class:`~sv3dvision.core.faces.Face`) or, when none
are given, from the project file's ``faces`` (the ones the user confirmed) when it has any,
else from :func:`sv3dvision.core.faces.propose_faces` (floor, main walls, the area
measurements' polygons).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Set
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np

from ..core.faces import (
    Face,
    RectifiedFace,
    classify_normal,
    face_polygon,
    fit_plane,
    plane_frame,
    propose_faces,
    rectify_face,
    triangulate_polygon,
)
from ..core.problems import GeometryError, Problem
from ..core.solve import CameraResult, Solution
from ..model.project import Project, scene_inputs

LEVELS = ("wireframe", "shaded", "textured")


class ExportError(Exception):
    """The scene cannot be exported (no camera, no scale); the message is one line."""


@dataclass
class ExportFace:
    """One face ready to write.

    vertices : (N, 3) world. triangles : (M, 3) indices into vertices (counter-clockwise
    seen from ``normal``'s side). normal : (3,) unit, towards the camera. uv : (N, 2)
    texture coordinates (origin bottom-left) or None. texture : (h, w, 3) uint8 **RGB** or
    None. color : (3,) mean colour of the face in the photo (or the face's own colour).
    """

    id: str
    kind: str
    vertices: np.ndarray
    triangles: np.ndarray
    normal: np.ndarray
    uv: np.ndarray | None = None
    texture: np.ndarray | None = None
    color: tuple[float, float, float] = (0.8, 0.8, 0.8)
    transparency: float = 0.0
    px_per_m: float | None = None


@dataclass
class ExportCamera:
    """The solved camera: R world-to-camera (OpenCV frame), C centre (m), f, cx, cy pixels."""

    R: np.ndarray
    C: np.ndarray
    f: float
    cx: float
    cy: float
    width: int
    height: int

    @property
    def yfov(self) -> float:
        """Vertical field of view (radians) of the full image height: ``2 atan(H / 2f)``."""
        return float(2.0 * np.arctan(self.height / (2.0 * self.f)))

    @property
    def min_fov(self) -> float:
        """Field of view of the image's shorter side (VRML Viewpoint.fieldOfView)."""
        return float(2.0 * np.arctan(min(self.width, self.height) / (2.0 * self.f)))

    def cam_to_world_gl(self) -> np.ndarray:
        """3x3 rotation whose columns are the world directions of a camera looking down -Z
        with +Y up (VRML, glTF): ``R^T diag(1, -1, -1)``."""
        return self.R.T @ np.diag([1.0, -1.0, -1.0])


@dataclass
class ExportScene:
    faces: list[ExportFace] = field(default_factory=list)
    points: dict[str, np.ndarray] = field(default_factory=dict)
    lines: list[tuple[str, np.ndarray, np.ndarray]] = field(default_factory=list)
    camera: ExportCamera | None = None
    level: str = "textured"
    problems: list[Problem] = field(default_factory=list)


def measurement_segments(
    project: Project, points: dict[str, np.ndarray]
) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """The 3-D segments that show the measurements and references: (label, a, b)."""
    out: list[tuple[str, np.ndarray, np.ndarray]] = []

    def seg(label: str, p: str, q: str) -> None:
        if p in points and q in points:
            out.append((label, points[p], points[q]))

    for i, r in enumerate(project.references):
        seg(f"reference{i + 1}", *r.points)
    for m in project.measurements:
        ids = list(m.points)
        if m.kind in ("distance", "height"):
            seg(m.id, ids[0], ids[1])
        elif m.kind == "area":
            for k in range(len(ids)):
                seg(m.id, ids[k], ids[(k + 1) % len(ids)])
        elif m.kind == "angle":
            if len(ids) == 3:
                seg(m.id, ids[0], ids[1])
                seg(m.id, ids[1], ids[2])
            else:
                seg(m.id, ids[0], ids[1])
                seg(m.id, ids[2], ids[3])
    return out


def default_faces(project: Project, solution: Solution) -> list[Face]:
    """Proposed faces (see :func:`sv3dvision.core.faces.propose_faces`). Raises ValueError
    when the solution has no camera position."""
    cam = solution.camera
    if cam is None or cam.C is None:
        raise ValueError("no camera position: add a reference distance")
    xyz = {k: p.xyz for k, p in solution.points.items() if p.xyz is not None}
    specs = scene_inputs(project).points
    polys = {m.id: list(m.points) for m in project.measurements if m.kind == "area"}
    return propose_faces(
        xyz, specs, cam.K, cam.R, cam.C, solution.width, solution.height, cam.k1, cam.k2, polys
    )


def project_faces(
    project: Project, solution: Solution, proposals: list[Face] | None = None
) -> list[Face]:
    """The project's recorded faces as core Faces (vertices: the solved points). ``kind``
    is read from the plane of the solved points when they are all solved, else "plane"
    (the export then skips the face with a problem naming the missing point).

    A recorded proposal (``proposal``: the floor, a wall) is today's proposal of that id,
    see :func:`matching_proposal`; one with no counterpart any more is left out (its id is
    None in :func:`recorded_proposals`). ``proposals``: today's proposals when the caller
    has them already (:func:`default_faces` costs a clipping of every floor and wall)."""
    xyz = {k: p.xyz for k, p in solution.points.items() if p.xyz is not None}
    out = []
    today = recorded_proposals(project, solution, proposals)
    for f in project.faces:
        if f.proposal:
            face = today.get(f.id)
            if face is not None:
                face = dataclasses.replace(
                    face,
                    texture=bool(f.texture),
                    transparency=0.0 if f.transparency is None else float(f.transparency),
                )
                if f.color is not None:
                    face.color = _rgb(f.color)
                out.append(face)
            continue
        kind = "plane"
        if all(q in xyz for q in f.points):
            c, n, _ = fit_plane(np.array([xyz[q] for q in f.points], float))
            kind = classify_normal(n, float(n @ c) if abs(n[2]) > 0.9 else None)
        face = Face(
            f.id,
            kind,
            points=tuple(f.points),
            texture=bool(f.texture),
            transparency=0.0 if f.transparency is None else float(f.transparency),
        )
        if f.color is not None:
            face.color = _rgb(f.color)
        out.append(face)
    return out


def _rgb(color: Any) -> tuple[float, float, float]:
    """(r, g, b) as three floats."""
    return cast("tuple[float, float, float]", tuple(float(c) for c in color))


def _safe_proposals(project: Project, solution: Solution) -> list[Face]:
    try:
        return default_faces(project, solution)
    except (GeometryError, ValueError, np.linalg.LinAlgError):
        return []


def matching_proposal(
    fid: str, proposals: list[Face], taken: Set[str] = frozenset()
) -> Face | None:
    """Today's proposal for a recorded proposal id.

    The same id, else -- a wall's id carries its plane's offset ("wall_X=+3.000"), which
    moves when its points are edited -- the proposal of the same kind whose offset is
    nearest, among those not ``taken`` by another recorded face. None when there is none.
    """
    for p in proposals:
        if p.id == fid:
            return p
    kind, sep, value = fid.partition("=")
    if not sep:
        return None
    try:
        want = float(value)
    except ValueError:
        return None
    best, best_d = None, np.inf
    for p in proposals:
        k, s2, v = p.id.partition("=")
        if not s2 or k != kind or p.id in taken:
            continue
        try:
            d = abs(float(v) - want)
        except ValueError:
            continue
        if d < best_d:
            best, best_d = p, d
    return best


def recorded_proposals(
    project: Project, solution: Solution, proposals: list[Face] | None = None
) -> dict[str, Face | None]:
    """{recorded proposal id: today's proposal (:func:`matching_proposal`) or None}, in order.
    ``proposals``: today's proposals, computed here when None."""
    rec = [f.id for f in project.faces if f.proposal]
    if not rec:
        return {}
    if proposals is None:
        proposals = _safe_proposals(project, solution)
    out: dict[str, Face | None] = {}
    for fid in rec:
        out[fid] = matching_proposal(
            fid, proposals, taken={f.id for f in out.values() if f is not None}
        )
    return out


def build_export_scene(
    project: Project,
    solution: Solution,
    image_rgb: np.ndarray | None,
    faces: list[Face] | None = None,
    level: str = "textured",
    px_per_m: float | str | None = "auto",
) -> ExportScene:
    """The scene to export. ``image_rgb`` (H, W, 3) uint8 is needed for "textured" (and for
    the photo colours of "shaded"); faces that cannot be built are skipped with a problem."""
    if level not in LEVELS:
        raise ExportError(f"level {level!r}: must be one of {', '.join(LEVELS)}")
    cam = solution.camera
    if cam is None or cam.C is None:
        raise ExportError(
            "the solution has no camera position (no reference distance or "
            "control points): there is no metric scene to export"
        )
    if level == "textured" and image_rgb is None:
        raise ExportError("a textured export needs the photo, which cannot be read")
    points = {k: np.asarray(p.xyz, float) for k, p in solution.points.items() if p.xyz is not None}
    scene = ExportScene(
        points=points,
        lines=measurement_segments(project, points),
        camera=ExportCamera(
            np.asarray(cam.R, float),
            np.asarray(cam.C, float),
            cam.f,
            cam.cx,
            cam.cy,
            solution.width,
            solution.height,
        ),
        level=level,
    )
    # a colour the project file gives a face is the user's: the photo's mean must not replace it
    own_color = {f.id for f in project.faces if f.color is not None}
    if faces is None and not project.faces:
        faces = default_faces(project, solution)
    elif faces is None:  # the project's faces; today's proposals computed once for both uses
        proposals = (
            _safe_proposals(project, solution) if any(f.proposal for f in project.faces) else []
        )
        faces = project_faces(project, solution, proposals)
        for fid, today in recorded_proposals(project, solution, proposals).items():
            if today is None:
                scene.problems.append(
                    Problem(
                        "face_not_proposed",
                        f'face skipped: the recorded face "{fid}" '
                        "is no longer proposed by the solution (its points moved or "
                        "were removed)",
                        f"faces.{fid}",
                        "warning",
                    )
                )
    for face in faces:
        try:
            out = _export_face(face, points, cam, image_rgb, level, px_per_m)
            if face.id in own_color:
                out.color = _rgb(face.color)
            scene.faces.append(out)
        except GeometryError as err:
            scene.problems.append(
                Problem(err.problem.code, f"face skipped: {err}", f"faces.{face.id}", "warning")
            )
    return scene


def _export_face(
    face: Face,
    points: dict[str, np.ndarray],
    cam: CameraResult,
    image_rgb: np.ndarray | None,
    level: str,
    px_per_m: float | str | None,
) -> ExportFace:
    assert cam.C is not None  # build_export_scene refuses a camera without a position
    X = face_polygon(face, points)
    frame = plane_frame(X, cam.C, name=face.id)
    tris = triangulate_polygon(frame.to_plane(X))
    out = ExportFace(
        face.id,
        face.kind,
        X,
        tris,
        frame.n,
        color=_rgb(face.color),
        transparency=float(face.transparency),
    )
    if image_rgb is not None and (face.texture or level == "shaded"):
        rect: RectifiedFace = rectify_face(
            image_rgb, X, cam.K, cam.R, cam.C, cam.k1, cam.k2, px_per_m=px_per_m, name=face.id
        )
        inside = _polygon_mask(rect, X)
        if np.any(inside):
            out.color = _rgb(float(c) / 255.0 for c in rect.texture[inside].mean(axis=0))
        if face.texture and level == "textured":
            out.uv, out.texture, out.px_per_m = rect.uv, rect.texture, rect.px_per_m
    return out


def _polygon_mask(rect: RectifiedFace, X: np.ndarray) -> np.ndarray:
    """Texels inside the face polygon and inside the photo (for the face's mean colour)."""
    import cv2

    h, w = rect.valid.shape
    px = np.column_stack([rect.uv[:, 0] * w - 0.5, (1.0 - rect.uv[:, 1]) * h - 0.5])
    mask = np.zeros((h, w), np.uint8)
    cv2.fillPoly(mask, [np.round(px * 16).astype(np.int32)], 1, shift=4)
    inside: np.ndarray = (mask > 0) & rect.valid
    return inside
