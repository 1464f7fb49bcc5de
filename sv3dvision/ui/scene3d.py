"""The 3-D scene of a solved project as pyvista objects (no Qt: renders off screen too).

:func:`build_scene` turns a project and its :class:`~sv3dvision.core.solve.Solution` into a
list of ``(name, dataset, render_kwargs)``: world axes, a floor grid, the camera as a frustum
at its solved centre with the photo on its image plane, every 3-D point, the measured
segments and polygons with their labels, and planar faces (:mod:`sv3dvision.core.faces`).
:func:`show_scene` adds such a list to any pyvista plotter (``pyvista.Plotter`` off screen
in tests, ``pyvistaqt.QtInteractor`` in the GUI).

An item whose kwargs contain ``"labels"`` is a set of text labels at the dataset's points
(``plotter.add_point_labels``), or with ``"callout"`` too (the measurements' values) labels
beside the model with a leader each (:class:`Callouts`, laid out again before every
render; :mod:`sv3dvision.ui.callouts`); every other item is a mesh (``plotter.add_mesh``).

The overview (:func:`view_overview`) frames the model (:func:`model_points`: the points,
measurements and faces), not the floor grid or the camera, with room kept beside it for
the values; the camera's own view shows where the photo was taken from (both in
:mod:`sv3dvision.ui.scene_views`, re-exported here with the callouts' names).

Frames: world metres, Z up (see :mod:`sv3dvision.core`). The image plane of the frustum is
at ``depth`` metres in front of the centre along the optical axis; its corners are the rays
of the photo's corners, ``X = C + depth · R^T K^-1 (u, v, 1)`` (undistorted pixels), and the
photo is undistorted (cv2.undistort with the solved K, k1, k2) before it is put there, so
every ray from the centre through a 3-D point crosses the image plane where that point is
seen in the photo.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
import pyvista as pv

from ..app.presentation import AXIS_RGB, UNIT_SYMBOLS, axis_hex, shown
from ..core import faces as core_faces
from ..core.problems import GeometryError
from ..core.rays import image_corners_at_depth
from ..core.solve import Solution
from ..model.project import Project
from .callouts import CALLOUT_GAP_PX, Callouts, callout_boxes, leader_end, to_display
from .scene_views import (
    fit_view,
    model_points,
    scene_extent,
    scene_points,
    solved_points,
    view_along_axis,
    view_from_camera,
    view_overview,
)

MODES = ("wireframe", "shaded", "textured")
AXIS_COLORS = {a: axis_hex(a) for a in AXIS_RGB}
POINT_COLOR = "#ffcc00"
POINT_LABEL_COLOR = "#505050"  # the names, quieter than the values
MEASURE_COLOR = "#ff7f0e"
HIGHLIGHT_COLOR = "#e020e0"
FRUSTUM_COLOR = "#303030"
GRID_COLOR = "#9a9a9a"
MAX_TEXTURE_SIDE = 1600  # texels; the photo is reduced for the GPU, never on disk
UNIT_TEXT = UNIT_SYMBOLS


class SceneItem(NamedTuple):
    """One object of the scene; unpacks as ``(name, dataset, kwargs)``."""

    name: str
    dataset: pv.DataSet
    kwargs: dict


def _polyline(points: np.ndarray, closed: bool = False) -> pv.PolyData:
    points = np.asarray(points, float)
    n = len(points)
    ids = list(range(n)) + ([0] if closed else [])
    return pv.PolyData(points, lines=np.array([len(ids)] + ids))


def _segments(pairs: np.ndarray) -> pv.PolyData:
    """Line segments ``(N, 2, 3)`` as one PolyData."""
    pairs = np.asarray(pairs, float).reshape(-1, 2, 3)
    pts = pairs.reshape(-1, 3)
    n = len(pairs)
    lines = np.column_stack([np.full(n, 2), 2 * np.arange(n), 2 * np.arange(n) + 1]).ravel()
    return pv.PolyData(pts, lines=lines)


def format_value(value: float | None, sigma: float | None, unit: str) -> str:
    """``1.864 ± 0.027 m``: the one formatter (:func:`sv3dvision.app.presentation.with_sigma`)."""
    return shown(value, sigma, unit)  # in the display unit (a setting)


def _grid(lo: np.ndarray, hi: np.ndarray, step: float) -> pv.PolyData:
    x0, y0 = np.floor(lo[:2] / step) * step
    x1, y1 = np.ceil(hi[:2] / step) * step
    xs = np.arange(x0, x1 + step / 2, step)
    ys = np.arange(y0, y1 + step / 2, step)
    pairs = [[[x, y0, 0.0], [x, y1, 0.0]] for x in xs] + [[[x0, y, 0.0], [x1, y, 0.0]] for y in ys]
    return _segments(np.array(pairs))


def _nice_step(span: float) -> float:
    """Grid spacing: 0.1, 0.2, 0.5, 1, 2, 5 ... m giving about 10 cells over ``span``."""
    raw = max(span, 1e-3) / 10.0
    mag = 10.0 ** np.floor(np.log10(raw))
    for m in (1.0, 2.0, 5.0, 10.0):
        if raw <= m * mag:
            return float(m * mag)
    return float(10 * mag)


def undistorted_photo(image: np.ndarray, solution: Solution) -> np.ndarray:
    """The photo as the ideal pinhole camera of the solution would have taken it (same K),
    reduced to at most :data:`MAX_TEXTURE_SIDE` pixels; ``(h, w, 3)`` uint8, RGB in, RGB out."""
    import cv2

    cam = solution.camera
    img = np.ascontiguousarray(image[..., :3])
    if cam.k1 or cam.k2:
        img = cv2.undistort(img, cam.K, np.array([cam.k1, cam.k2, 0.0, 0.0, 0.0]))
    scale = MAX_TEXTURE_SIDE / max(img.shape[:2])
    if scale < 1.0:
        img = cv2.resize(
            img,
            (round(img.shape[1] * scale), round(img.shape[0] * scale)),
            interpolation=cv2.INTER_AREA,
        )
    return img


_TEXTURE_CACHE: dict = {}


def _cached(key, make):
    """Textures are costly (undistortion, rectification: ~0.3 s each) and do not change
    while points are dragged: keep the most recent few."""
    if key not in _TEXTURE_CACHE:
        if len(_TEXTURE_CACHE) > 16:
            _TEXTURE_CACHE.pop(next(iter(_TEXTURE_CACHE)))
        _TEXTURE_CACHE[key] = make()
    return _TEXTURE_CACHE[key]


def _camera_key(image, solution: Solution) -> tuple:
    cam = solution.camera
    return (
        id(image),
        np.shape(image),
        cam.f,
        cam.cx,
        cam.cy,
        cam.k1,
        cam.k2,
        np.asarray(cam.R).tobytes(),
    )


def frustum_corners(solution: Solution, depth: float) -> np.ndarray:
    """World corners ``(4, 3)`` of the photo on the image plane at ``depth`` m: top-left,
    top-right, bottom-right, bottom-left (as the photo is displayed)."""
    return image_corners_at_depth(solution.camera, solution.width, solution.height, depth)


def _camera_items(solution: Solution, image, mode: str, depth: float) -> list[SceneItem]:
    C = np.asarray(solution.camera.C, float)
    corners = frustum_corners(solution, depth)
    edges = np.array(
        [[C, c] for c in corners] + [[corners[i], corners[(i + 1) % 4]] for i in range(4)]
    )
    items = [
        SceneItem(
            "camera_frustum",
            _segments(edges),
            dict(color=FRUSTUM_COLOR, line_width=2, pickable=False),
        )
    ]
    # "up" tick on the top edge, so the frustum's orientation reads at a glance
    top_mid = 0.5 * (corners[0] + corners[1])
    up = top_mid + 0.15 * (top_mid - 0.5 * (corners[2] + corners[3]))
    items.append(
        SceneItem(
            "camera_up",
            _polyline(np.array([corners[0], up, corners[1]])),
            dict(color=FRUSTUM_COLOR, line_width=2, pickable=False),
        )
    )
    plane = pv.PolyData(corners, faces=np.array([4, 0, 1, 2, 3]))
    # texture coordinates: (0, 0) bottom-left of the photo as displayed (OpenGL convention)
    plane.active_texture_coordinates = np.array([[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]])
    if mode == "textured" and image is not None:
        tex = _cached(
            ("photo",) + _camera_key(image, solution),
            lambda: pv.Texture(undistorted_photo(np.asarray(image), solution)),
        )
        items.append(
            SceneItem("camera_image", plane, dict(texture=tex, lighting=False, pickable=False))
        )
    elif mode == "shaded":
        items.append(
            SceneItem("camera_image", plane, dict(color="#dddddd", opacity=0.5, pickable=False))
        )
    items.append(
        SceneItem(
            "camera_center",
            pv.PolyData(C[None, :]),
            dict(color=FRUSTUM_COLOR, point_size=10, render_points_as_spheres=True, pickable=False),
        )
    )
    items.append(
        SceneItem(
            "labels:camera",
            pv.PolyData(C[None, :]),
            dict(
                labels=["camera"],
                font_size=12,
                text_color="black",
                shape_opacity=0.3,
                show_points=False,
                always_visible=True,
            ),
        )
    )
    return items


def _face_items(
    faces, project: Project, solution: Solution, image, mode: str, X: dict[str, np.ndarray]
) -> list[SceneItem]:
    cam = solution.camera
    items = []
    for face in faces:
        try:
            poly = core_faces.face_polygon(face, X)
        except GeometryError:
            continue
        if len(poly) < 3:
            continue
        name = f"face:{face.id}"
        if mode == "wireframe":
            items.append(
                SceneItem(
                    name,
                    _polyline(poly, closed=True),
                    dict(color=GRID_COLOR, line_width=1, pickable=False),
                )
            )
            continue
        try:
            frame = core_faces.plane_frame(poly, cam.C, check=False, name=face.id)
        except GeometryError:
            continue
        tri = core_faces.triangulate_polygon(frame.to_plane(poly))
        mesh = pv.PolyData(poly, faces=np.column_stack([np.full(len(tri), 3), tri]).ravel())
        kwargs = dict(pickable=False, opacity=1.0 - face.transparency)
        if mode == "textured" and face.texture and image is not None:

            def make(poly=poly, face=face):
                try:
                    rect = core_faces.rectify_face(
                        np.asarray(image)[..., :3],
                        poly,
                        cam.K,
                        cam.R,
                        cam.C,
                        cam.k1,
                        cam.k2,
                        max_side=1024,
                        name=face.id,
                    )
                except (GeometryError, ValueError):
                    return None
                return rect.uv, pv.Texture(rect.texture)

            key = (
                "face",
                face.id,
                np.round(poly, 6).tobytes(),
                np.asarray(cam.C).tobytes(),
            ) + _camera_key(image, solution)
            rect = _cached(key, make)
            if rect is not None:
                mesh.active_texture_coordinates = rect[0]
                kwargs.update(texture=rect[1], lighting=False)
                items.append(SceneItem(name, mesh, kwargs))
                continue
        kwargs.update(color=face.color, smooth_shading=False)
        items.append(SceneItem(name, mesh, kwargs))
    return items


def _faces_for(faces, project: Project, solution: Solution, X) -> list:
    if faces != "propose":
        return list(faces or [])
    from ..model.project import scene_inputs

    cam = solution.camera
    specs = scene_inputs(project).points
    polygons = {m.id: list(m.points) for m in project.measurements if m.kind == "area"}
    return core_faces.propose_faces(
        X, specs, cam.K, cam.R, cam.C, solution.width, solution.height, cam.k1, cam.k2, polygons
    )


def build_scene(
    project: Project,
    solution: Solution | None,
    image: np.ndarray | None = None,
    mode: str = "textured",
    *,
    highlight: Iterable[str] = (),
    selected_point: str | None = None,
    faces=None,
    values: dict[str, float | None] | None = None,
    points_xyz: dict[str, np.ndarray] | None = None,
) -> list[SceneItem]:
    """The scene of ``project`` as solved in ``solution``.

    image : the photo ``(H, W, 3)`` uint8 RGB as displayed (distorted), or None (no texture).
    mode : "wireframe" (lines only), "shaded" (lit surfaces) or "textured" (the photo on the
        image plane and on the faces).
    highlight : measurement ids drawn in the highlight colour (the table's selection).
    selected_point : a point id drawn larger in the highlight colour.
    faces : a list of :class:`sv3dvision.core.faces.Face`, or "propose" for the floor, walls
        and area polygons :func:`sv3dvision.core.faces.propose_faces` finds, or None.
    values, points_xyz : live values and positions while a point is dragged
        (:class:`sv3dvision.model.live.LiveEvaluator`) instead of the solution's.

    Without a camera position (no scale) only the axes are returned.
    """
    if mode not in MODES:
        raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    highlight = set(highlight)
    lo, hi = scene_extent(solution)
    span = float(np.max(hi - lo)) if solution is not None else 2.0
    axis_len = max(0.5, 0.25 * span)
    items: list[SceneItem] = []
    for k, axis in enumerate("XYZ"):
        e = np.zeros(3)
        e[k] = 1.0
        arrow = pv.Arrow(
            start=(0, 0, 0),
            direction=e,
            scale=axis_len,
            tip_length=0.12,
            tip_radius=0.04,
            shaft_radius=0.012,
        )
        items.append(
            SceneItem(f"axis_{axis}", arrow, dict(color=AXIS_COLORS[axis], pickable=False))
        )
    tips = np.eye(3) * axis_len * 1.08
    items.append(
        SceneItem(
            "labels:axes",
            pv.PolyData(tips),
            dict(
                labels=["X", "Y", "Z"],
                font_size=14,
                text_color="black",
                shape_opacity=0.0,
                show_points=False,
                always_visible=True,
            ),
        )
    )
    cam = solution.camera if solution is not None else None
    if cam is None or cam.C is None:
        return items

    step = _nice_step(float(np.max(hi[:2] - lo[:2])))
    items.insert(
        0,
        SceneItem(
            "floor_grid",
            _grid(lo, hi, step),
            dict(color=GRID_COLOR, line_width=1, opacity=0.6, pickable=False),
        ),
    )
    X = points_xyz if points_xyz is not None else solved_points(solution)
    # the photo's plane at a tenth of the model's size: it shows where the photo was taken
    # from without hiding the model in front of which it stands
    P = np.array(list(X.values())) if X else np.vstack([lo, hi])
    depth = 0.1 * float(np.linalg.norm(np.ptp(P, axis=0))) or 0.5
    items += _camera_items(solution, image, mode, depth)
    try:
        face_list = _faces_for(faces, project, solution, X)
    except (GeometryError, ValueError):
        face_list = []
    items += _face_items(face_list, project, solution, image, mode, X)

    if X:
        names = list(X)
        cloud = pv.PolyData(np.array([X[n] for n in names]))
        cloud.point_data["point_index"] = np.arange(len(names))
        items.append(
            SceneItem(
                "points",
                cloud,
                dict(
                    color=POINT_COLOR, point_size=11, render_points_as_spheres=True, pickable=True
                ),
            )
        )
        items.append(
            SceneItem(
                "labels:points",
                pv.PolyData(np.array([X[n] for n in names])),
                dict(
                    labels=names,
                    font_size=9,
                    text_color=POINT_LABEL_COLOR,
                    shape_opacity=0.0,
                    show_points=False,
                ),
            )
        )
        if selected_point in X:
            items.append(
                SceneItem(
                    "selected_point",
                    pv.PolyData(X[selected_point][None, :]),
                    dict(
                        color=HIGHLIGHT_COLOR,
                        point_size=20,
                        render_points_as_spheres=True,
                        pickable=False,
                    ),
                )
            )

    from .reference_scene import reference_items

    items += reference_items(project, X)  # the scale references, their own colour
    results = {m.id: m for m in solution.measurements}
    label_pos, label_text, label_ids = [], [], []
    for m in project.measurements:
        if not all(q in X for q in m.points):
            continue
        P = np.array([X[q] for q in m.points])
        hot = m.id in highlight
        color = HIGHLIGHT_COLOR if hot else MEASURE_COLOR
        width = 6 if hot else 3
        name = f"measurement:{m.id}"
        if m.kind == "area":
            items.append(
                SceneItem(
                    name,
                    _polyline(P, closed=True),
                    dict(color=color, line_width=width, pickable=False),
                )
            )
            if mode != "wireframe":
                fill = pv.PolyData(P, faces=np.array([len(P)] + list(range(len(P))))).triangulate()
                items.append(
                    SceneItem(name + ":fill", fill, dict(color=color, opacity=0.35, pickable=False))
                )
        elif m.kind == "angle" and len(P) == 4:
            items.append(
                SceneItem(
                    name,
                    _segments(np.array([[P[0], P[1]], [P[2], P[3]]])),
                    dict(color=color, line_width=width, pickable=False),
                )
            )
        else:
            items.append(
                SceneItem(name, _polyline(P), dict(color=color, line_width=width, pickable=False))
            )
        r = results.get(m.id)
        value = values.get(m.id) if values is not None else (r.value if r else None)
        sigma = r.sigma if r else None
        unit = r.unit if r else ""
        label_pos.append(P.mean(axis=0) if m.kind != "height" else 0.5 * (P[0] + P[1]))
        label_text.append(f"{m.label or m.id}: {format_value(value, sigma, unit)}")
        label_ids.append(m.id)
    # the values are callouts beside the model (:class:`Callouts`); the highlighted ones are
    # a layer of their own, placed first and drawn in the highlight colour
    for layer, hot in (("labels:measurements", False), ("labels:highlight", True)):
        keep = [k for k, mid in enumerate(label_ids) if (mid in highlight) == hot]
        if keep:
            items.append(
                SceneItem(
                    layer,
                    pv.PolyData(np.array([label_pos[k] for k in keep])),
                    dict(labels=[label_text[k] for k in keep], callout=True, highlight=hot),
                )
            )
    return items


def show_scene(plotter, items: list[SceneItem], mode: str = "textured") -> dict[str, object]:
    """Add ``items`` to ``plotter`` (pyvista Plotter or QtInteractor); returns {name: actor}.

    ``mode`` is that of :func:`build_scene`, which already drew what a mode needs (only
    lines in wireframe mode). Labels are added as 2-D text anchored at their points; the
    measurements' values (items with ``callout``) as :class:`Callouts` beside the model.
    """
    actors = {}
    callouts = []
    for name, data, kwargs in items:
        kw = dict(kwargs)
        if kw.get("callout"):
            callouts.append((name, data, kw))
            continue
        if "labels" in kw:
            labels = kw.pop("labels")
            actors[name] = plotter.add_point_labels(
                data, labels, name=name, reset_camera=False, render=False, **kw
            )
            continue
        actors[name] = plotter.add_mesh(data, name=name, reset_camera=False, render=False, **kw)
    # highlighted first: placed first, they get the best places
    callouts.sort(key=lambda c: not c[2].get("highlight"))
    anchors = [np.asarray(d.points, float).reshape(-1, 3) for _, d, _ in callouts]
    texts = [t for _, _, kw in callouts for t in kw["labels"]]
    hot = [bool(kw.get("highlight")) for _, d, kw in callouts for _ in range(d.n_points)]
    points = [d.points for n, d, _ in items if n == "points"]
    layer = Callouts(
        plotter,
        np.vstack(anchors) if anchors else np.zeros((0, 3)),
        texts,
        hot,
        model_points(items),
        np.asarray(points[0]) if points else None,
    )
    for name, _, _ in callouts:
        actors[name] = layer
    return actors


__all__ = [
    "CALLOUT_GAP_PX",
    "Callouts",
    "SceneItem",
    "build_scene",
    "callout_boxes",
    "fit_view",
    "format_value",
    "leader_end",
    "model_points",
    "scene_extent",
    "scene_points",
    "show_scene",
    "solved_points",
    "to_display",
    "view_along_axis",
    "view_from_camera",
    "view_overview",
]
