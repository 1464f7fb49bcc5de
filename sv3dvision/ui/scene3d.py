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
render); every other item is a mesh (``plotter.add_mesh``).

The overview (:func:`view_overview`) frames the model (:func:`model_points`: the points,
measurements and faces), not the floor grid or the camera, with room kept beside it for
the values; the camera's own view shows where the photo was taken from.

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

MODES = ("wireframe", "shaded", "textured")
AXIS_COLORS = {a: axis_hex(a) for a in AXIS_RGB}
POINT_COLOR = "#ffcc00"
POINT_LABEL_COLOR = "#505050"  # the names, quieter than the values
MEASURE_COLOR = "#ff7f0e"
HIGHLIGHT_COLOR = "#e020e0"
FRUSTUM_COLOR = "#303030"
GRID_COLOR = "#9a9a9a"
MAX_TEXTURE_SIDE = 1600  # texels; the photo is reduced for the GPU, never on disk
# the overview's eye: behind the solved camera (in units of the model's size), a little aside
OVERVIEW_BACK, OVERVIEW_SIDE = 1.1, 0.35
# the overview keeps room beside the model for the values unless that makes it this much smaller
MAX_SHRINK_FOR_LABELS = 1.6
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


def solved_points(solution: Solution | None) -> dict[str, np.ndarray]:
    """``{id: (3,) world}`` of the points the solution placed in 3-D."""
    if solution is None:
        return {}
    return {
        pid: np.asarray(p.xyz, float) for pid, p in solution.points.items() if p.xyz is not None
    }


def scene_extent(solution: Solution | None) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper world corners (m) of the points and the camera centre."""
    pts = list(solved_points(solution).values())
    if solution is not None and solution.camera is not None and solution.camera.C is not None:
        pts.append(np.asarray(solution.camera.C, float))
    if not pts:
        return np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 1.0])
    P = np.array(pts)
    return P.min(axis=0), P.max(axis=0)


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


CALLOUT_FONT_SIZE = 11  # points at the render window's DPI, as the 2-D canvas's 9 pt labels
CALLOUT_BACKGROUND = (0.0, 0.0, 0.0, 0.67)  # the 2-D canvas's label box: black, alpha 170
# text colour; highlighted: HIGHLIGHT_COLOR made lighter, to read on the dark box
CALLOUT_TEXT = {False: (1.0, 1.0, 1.0), True: (1.0, 0.62, 1.0)}
CALLOUT_GAP_PX = 14.0  # between the model's outline on screen and a column of callouts
MARKER_PX = 6.0  # half-size of the box a label keeps off round a point's sphere


def _spread(y0: np.ndarray, h: np.ndarray, lo: float, hi: float, pad: float) -> np.ndarray:
    """Tops ``y0`` of boxes of heights ``h`` stacked in one column (in the order given),
    each as near its wish as can be without overlapping the others, inside ``[lo, hi]``
    when they fit."""
    y = np.array(y0, float)
    for k in range(1, len(y)):  # down: no box above its predecessor's bottom
        y[k] = max(y[k], y[k - 1] + h[k - 1] + pad)
    if len(y):
        y[-1] = min(y[-1], hi - h[-1])
    for k in range(len(y) - 2, -1, -1):  # up from the bottom edge
        y[k] = min(y[k], y[k + 1] - h[k] - pad)
    if len(y) and y[0] < lo:  # too many to fit: from the top, overflowing at the bottom
        y[0] = lo
        for k in range(1, len(y)):
            y[k] = max(y[k], y[k - 1] + h[k - 1] + pad)
    return y


def _balance(
    first: np.ndarray,
    offset: np.ndarray,
    length: np.ndarray,
    room_first: float,
    room_second: float | None = None,
) -> np.ndarray:
    """Move labels between the two sides (``first``: on the first side) while one side's
    total ``length`` exceeds its room and the other has room to spare: the labels whose
    anchors are nearest the middle (smallest ``|offset|``) move first."""
    first = np.array(first, bool)
    room = (room_first, room_first if room_second is None else room_second)
    for _ in range(len(first)):
        load = (length[first].sum(), length[~first].sum())
        for side, other in ((0, 1), (1, 0)):
            on = first if side == 0 else ~first
            if load[side] > room[side] and on.any():
                k = np.flatnonzero(on)[np.argmin(np.abs(offset[on]))]
                if load[other] + length[k] <= room[other]:
                    first[k] = not first[k]
                    break
        else:
            return first
    return first


def callout_boxes(
    anchors,
    sizes,
    viewport,
    model_box,
    gap: float = CALLOUT_GAP_PX,
    pad: float = 2.0,
    obstacles=None,
) -> np.ndarray:
    """Boxes ``(N, 4)`` ``(x0, y0, x1, y1)`` for labels of ``sizes`` (N, 2) naming the
    screen points ``anchors`` (N, 2), outside ``model_box`` (the model's outline on screen)
    so they do not hide it. Device pixels, x right, y down (as :mod:`.label_layout`).

    When the window is wider than the model (the short wide dock) the labels are two
    columns, left and right of the model, each label on the side of its anchor unless only
    the other side has room, in the vertical order of their anchors; else two rows of
    stacked labels above and below it. A side without room for a label leaves it over the
    edge of the model, inside the viewport. When the model fills the view there is no room
    outside it: the labels are placed near their anchors by
    :func:`sv3dvision.ui.label_layout.place_labels` (as on the 2-D canvas), off one another
    and off ``obstacles`` (M, 4) (the point markers). Draw a leader from each anchor to its
    box."""
    anchors = np.asarray(anchors, float).reshape(-1, 2)
    sizes = np.asarray(sizes, float).reshape(-1, 2)
    vx0, vy0, vx1, vy1 = (float(v) for v in viewport)
    mx0, my0, mx1, my1 = (float(v) for v in model_box)
    n = len(anchors)
    boxes = np.zeros((n, 4))
    if not n:
        return boxes
    w, h = sizes[:, 0], sizes[:, 1]
    room = {
        "left": mx0 - gap - vx0,
        "right": vx1 - mx1 - gap,
        "top": my0 - gap - vy0,
        "bottom": vy1 - my1 - gap,
    }
    side_room = max(room["left"], room["right"])
    wide = side_room >= np.median(w) or side_room >= max(room["top"], room["bottom"])
    if side_room < 0.5 * np.median(w) and max(room["top"], room["bottom"]) < 2.0 * np.median(h):
        # the model fills the view (seen from the camera, zoomed in): the 2-D canvas's
        # placement, each label near what it names, none over another or over a point
        from .label_layout import place_labels

        return place_labels(anchors, sizes, viewport, obstacles)[0]
    if wide:
        mid = 0.5 * (mx0 + mx1)
        left = anchors[:, 0] < mid
        left = np.where(left & (room["left"] < w) & (room["right"] >= w), False, left)
        left = np.where(~left & (room["right"] < w) & (room["left"] >= w), True, left)
        left = _balance(left, anchors[:, 0] - mid, h + pad, vy1 - vy0)
        for side in (True, False):
            idx = np.flatnonzero(left == side)
            idx = idx[np.argsort(anchors[idx, 1], kind="stable")]
            x0 = (mx0 - gap - w[idx]) if side else np.full(len(idx), mx1 + gap)
            x0 = np.clip(x0, vx0, np.maximum(vx1 - w[idx], vx0))
            y0 = _spread(anchors[idx, 1] - 0.5 * h[idx], h[idx], vy0, vy1, pad)
            boxes[idx] = np.column_stack([x0, y0, x0 + w[idx], y0 + h[idx]])
    else:
        mid = 0.5 * (my0 + my1)
        above = anchors[:, 1] < mid
        above = np.where(above & (room["top"] < h) & (room["bottom"] >= h), False, above)
        above = np.where(~above & (room["bottom"] < h) & (room["top"] >= h), True, above)
        above = _balance(
            above, anchors[:, 1] - mid, h + pad, max(room["top"], 0.0), max(room["bottom"], 0.0)
        )
        for side in (True, False):
            idx = np.flatnonzero(above == side)
            # one label a line, the nearest to the model for the anchor nearest its edge
            order = np.argsort(anchors[idx, 1], kind="stable")
            idx = idx[order[::-1]] if side else idx[order]
            x0 = np.clip(anchors[idx, 0] - 0.5 * w[idx], vx0, np.maximum(vx1 - w[idx], vx0))
            step = np.concatenate([[0.0], np.cumsum(h[idx] + pad)[:-1]])
            y0 = (my0 - gap - h[idx] - step) if side else (my1 + gap + step)
            y0 = np.clip(y0, vy0, np.maximum(vy1 - h[idx], vy0))
            boxes[idx] = np.column_stack([x0, y0, x0 + w[idx], y0 + h[idx]])
    return boxes


def leader_end(anchor: np.ndarray, box: np.ndarray) -> np.ndarray:
    """The point of ``box`` (x0, y0, x1, y1) nearest ``anchor`` (x, y): where its leader ends."""
    return np.array([np.clip(anchor[0], box[0], box[2]), np.clip(anchor[1], box[1], box[3])])


def to_display(renderer, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Display coordinates ``(N, 2)`` (VTK: pixels from the bottom-left) of world points
    ``P`` (N, 3) through ``renderer``'s camera, and ``(N,)`` whether each is in front of it."""
    P = np.asarray(P, float).reshape(-1, 3)
    w, h = renderer.GetSize()
    x0, y0 = renderer.GetOrigin()
    aspect = w / h if h else 1.0
    M = renderer.GetActiveCamera().GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0)
    M = np.array([[M.GetElement(i, j) for j in range(4)] for i in range(4)])
    Q = np.column_stack([P, np.ones(len(P))]) @ M.T
    front = Q[:, 3] > 1e-12
    ndc = Q[:, :2] / np.where(front, Q[:, 3], 1.0)[:, None]
    xy = np.column_stack([x0 + 0.5 * (ndc[:, 0] + 1.0) * w, y0 + 0.5 * (ndc[:, 1] + 1.0) * h])
    return xy, front


class Callouts:
    """Text labels of 3-D points (the measurements' values) drawn beside the model, each
    with a thin leader to the point it names, so they never hide the model: laid out again
    (:func:`callout_boxes`) before every render, as the view moves or the window is
    resized. Boxes as the 2-D canvas's labels: white text on translucent black; the
    highlighted ones' text in the highlight colour.

    The actors are the plotter's (``name`` ``callout:<k>`` and ``callout_leaders``), so
    ``clear_actors`` removes them; the layout is run by one observer of the renderer's
    start event, which lays out the plotter's latest Callouts."""

    def __init__(
        self,
        plotter,
        anchors: np.ndarray,
        labels: list[str],
        hot: list[bool],
        model: np.ndarray,
        markers: np.ndarray | None = None,
    ):
        import vtk

        self.plotter = plotter
        self.markers = (
            np.zeros((0, 3)) if markers is None else np.asarray(markers, float).reshape(-1, 3)
        )
        self.anchors = np.asarray(anchors, float).reshape(-1, 3)
        self.labels = list(labels)
        self.model = np.asarray(model, float).reshape(-1, 3)
        self.texts = []
        for k, (text, h) in enumerate(zip(self.labels, hot)):
            actor = vtk.vtkTextActor()
            # name above value: narrow boxes leave the short wide dock's width to the model
            actor.SetInput(text.replace(": ", "\n", 1))
            prop = actor.GetTextProperty()
            prop.SetFontSize(CALLOUT_FONT_SIZE)
            prop.SetColor(*CALLOUT_TEXT[bool(h)])
            prop.SetBold(bool(h))
            prop.SetBackgroundColor(*CALLOUT_BACKGROUND[:3])
            prop.SetBackgroundOpacity(CALLOUT_BACKGROUND[3])
            prop.SetJustificationToLeft()
            prop.SetVerticalJustificationToBottom()
            actor.SetPickable(False)
            plotter.add_actor(actor, name=f"callout:{k}", reset_camera=False, render=False)
            self.texts.append(actor)
        self.leader_data = vtk.vtkPolyData()
        mapper = vtk.vtkPolyDataMapper2D()
        mapper.SetInputData(self.leader_data)
        self.leaders = vtk.vtkActor2D()
        self.leaders.SetMapper(mapper)
        self.leaders.GetProperty().SetColor(0.25, 0.25, 0.25)
        self.leaders.GetProperty().SetLineWidth(1.0)
        self.leaders.SetPickable(False)
        plotter.add_actor(self.leaders, name="callout_leaders", reset_camera=False, render=False)
        self.boxes = np.zeros((len(self.labels), 4))
        renderer = plotter.renderer
        if not getattr(renderer, "_sv3d_callout_observer", False):
            renderer.AddObserver("StartEvent", lambda ren, _event: _layout_callouts(ren))
            renderer._sv3d_callout_observer = True
        renderer._sv3d_callouts = self

    def sizes(self) -> np.ndarray:
        """``(N, 2)`` device pixels of each label's box (kept while the DPI is the same)."""
        import vtk

        window = self.plotter.render_window  # None once the plotter is closed
        dpi = window.GetDPI() if window is not None else 72
        if getattr(self, "_sizes", (None, None))[0] == dpi:
            return self._sizes[1]
        out = []
        for actor in self.texts:
            bb = [0, 0, 0, 0]
            vtk.vtkTextRenderer.GetInstance().GetBoundingBox(
                actor.GetTextProperty(), actor.GetInput(), bb, dpi
            )
            out.append((bb[1] - bb[0] + 1, bb[3] - bb[2] + 1))
            # the box (with its background's margin) from the text's origin
            actor._sv3d_origin = (-bb[0], -bb[2])
        self._sizes = (dpi, np.array(out, float).reshape(-1, 2))
        return self._sizes[1]

    def layout(self, renderer) -> None:
        """Place the labels for the renderer's camera and size (display pixels)."""
        import vtk

        if not self.texts:
            return
        W, H = renderer.GetSize()
        a, front = to_display(renderer, self.anchors)
        m, mfront = to_display(renderer, self.model)
        m = m[mfront] if mfront.any() else a[front] if front.any() else np.zeros((1, 2))
        m = np.clip(m, [0.0, 0.0], [W, H])
        # y down for the layout, as label_layout (and Qt)
        flip = lambda xy: np.column_stack([xy[:, 0], H - xy[:, 1]])  # noqa: E731
        a_dn, m_dn = flip(a), flip(m)
        box = (m_dn[:, 0].min(), m_dn[:, 1].min(), m_dn[:, 0].max(), m_dn[:, 1].max())
        markers = (
            flip(to_display(renderer, self.markers)[0]) if len(self.markers) else np.zeros((0, 2))
        )
        self.boxes = callout_boxes(
            a_dn,
            self.sizes(),
            (2.0, 2.0, W - 2.0, H - 2.0),
            box,
            obstacles=np.hstack([markers - MARKER_PX, markers + MARKER_PX]),
        )
        pts, lines = vtk.vtkPoints(), vtk.vtkCellArray()
        for k, actor in enumerate(self.texts):
            x0, y0, x1, y1 = self.boxes[k]
            actor.SetVisibility(bool(front[k]))
            dx, dy = getattr(actor, "_sv3d_origin", (0, 0))
            actor.SetDisplayPosition(int(round(x0 + dx)), int(round(H - y1 + dy)))
            if not front[k]:
                continue
            end = leader_end(a_dn[k], self.boxes[k])
            i = pts.InsertNextPoint(a[k, 0], a[k, 1], 0.0)
            pts.InsertNextPoint(end[0], H - end[1], 0.0)
            lines.InsertNextCell(2)
            lines.InsertCellPoint(i)
            lines.InsertCellPoint(i + 1)
        self.leader_data.SetPoints(pts)
        self.leader_data.SetLines(lines)
        self.leader_data.Modified()


def _layout_callouts(renderer) -> None:
    callouts = getattr(renderer, "_sv3d_callouts", None)
    if callouts is not None:
        callouts.layout(renderer)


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


def view_from_camera(plotter, solution: Solution) -> None:
    """Put the plotter's camera at the solved camera: same centre, optical axis, image up
    and vertical field of view, so the 3-D scene lines up with the photo."""
    cam = solution.camera
    C = np.asarray(cam.C, float)
    forward = cam.R.T @ np.array([0.0, 0.0, 1.0])
    up = -(cam.R.T @ np.array([0.0, 1.0, 0.0]))  # image y is down
    plotter.camera.parallel_projection = False
    plotter.camera.position = tuple(C)
    plotter.camera.focal_point = tuple(C + forward)
    plotter.camera.up = tuple(up)
    plotter.camera.view_angle = float(np.degrees(2 * np.arctan(0.5 * solution.height / cam.f)))
    plotter.camera.clipping_range = (0.01, 1000.0)


def view_along_axis(plotter, axis: str, solution: Solution | None) -> None:
    """Look along world ``axis`` ("X", "Y", "Z" from above, or "-X" ... from the other side)
    at the whole scene, in parallel projection (true proportions, verticals stay vertical)."""
    sign = -1.0 if axis.startswith("-") else 1.0
    k = "XYZ".index(axis[-1])
    lo, hi = scene_extent(solution)
    centre = 0.5 * (lo + hi)
    dist = 3.0 * max(float(np.max(hi - lo)), 1.0)
    d = np.zeros(3)
    d[k] = sign
    plotter.camera.focal_point = tuple(centre)
    plotter.camera.position = tuple(centre - dist * d) if k != 2 else tuple(centre + dist * d)
    plotter.camera.up = (0.0, 1.0, 0.0) if k == 2 else (0.0, 0.0, 1.0)
    plotter.camera.parallel_projection = True
    plotter.reset_camera(bounds=(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]))


MODEL_ITEMS = ("points", "measurement:", "face:")  # what the photo shows, reconstructed


def model_points(items: list[SceneItem]) -> np.ndarray:
    """Every point of the reconstructed model ``(N, 3)``: the solved points, the measured
    segments and polygons, the faces. Not the floor grid, the axes or the camera: the
    overview frames the model so it fills the view (the camera is shown by its own view).
    All of :func:`scene_points` when the scene has no model."""
    pts = [
        np.asarray(data.points, float).reshape(-1, 3)
        for name, data, _ in items
        if name.startswith(MODEL_ITEMS) and data is not None and data.n_points
    ]
    return np.vstack(pts) if pts else scene_points(items)


def scene_points(items: list[SceneItem]) -> np.ndarray:
    """Every point of the scene's objects ``(N, 3)`` (vertices of the meshes and lines, the
    anchors of the labels): what a view of the whole scene must show."""
    pts = [
        np.asarray(data.points, float).reshape(-1, 3)
        for _, data, _ in items
        if data is not None and data.n_points
    ]
    return np.vstack(pts) if pts else np.zeros((0, 3))


def fit_view(
    plotter, points: np.ndarray, margin: float = 0.08, reserve_px: tuple[float, float] = (0.0, 0.0)
) -> float:
    """Move the plotter's (perspective) camera along and across its viewing direction, the
    direction and the up vector kept, so that every one of ``points`` (N, 3) is seen inside
    the render window with ``margin`` (a fraction of the half-width and half-height) to
    spare, whatever the window's aspect ratio, and the scene is centred.

    VTK's reset_camera fits a bounding sphere, which leaves a short wide window (the dock)
    cropped or mostly empty; this fits the points themselves. The distance is solved in
    closed form for a given centre (each point must satisfy |x| <= (D + z) tan(half-angle)),
    the centre is moved so the extreme points are symmetric on screen, and the distance is
    solved again, so the last step always leaves every point inside. Returns the distance
    from the camera to the new focal point (the smaller, the larger the scene on screen).
    ``reserve_px`` (x, y): pixels kept free besides the margin at the left and right, and at
    the top and bottom (room for :class:`Callouts`)."""
    P = np.asarray(points, float).reshape(-1, 3)
    P = P[np.all(np.isfinite(P), axis=1)]
    if not len(P):
        return float("nan")
    cam = plotter.camera
    pos, fp = np.asarray(cam.position, float), np.asarray(cam.focal_point, float)
    d = fp - pos
    d = d / (np.linalg.norm(d) or 1.0)
    up = np.asarray(cam.up, float)
    up = up - (up @ d) * d
    up = up / (np.linalg.norm(up) or 1.0)
    right = np.cross(d, up)
    aspect = float(plotter.renderer.GetTiledAspectRatio()) or 1.0
    W, H = plotter.renderer.GetSize()
    keep_x = max(1.0 - 2.0 * reserve_px[0] / W, 0.05) if W else 1.0
    keep_y = max(1.0 - 2.0 * reserve_px[1] / H, 0.05) if H else 1.0
    ty = np.tan(0.5 * np.radians(cam.view_angle)) * (1.0 - margin) * keep_y
    tx = np.tan(0.5 * np.radians(cam.view_angle)) * aspect * (1.0 - margin) * keep_x
    c = 0.5 * (P.min(axis=0) + P.max(axis=0))

    def distance(c):
        rel = P - c
        x, y, z = rel @ right, rel @ up, rel @ d
        return float(max(np.max(np.abs(x) / tx - z), np.max(np.abs(y) / ty - z))), x, y, z

    def centred_shift(a, depth):
        # s such that the extreme points of (a - s) / depth are symmetric about 0 (bisection:
        # max((a - s) / depth) + min((a - s) / depth) decreases with s)
        lo, hi = float(a.min()), float(a.max())
        for _ in range(40):
            s = 0.5 * (lo + hi)
            t = (a - s) / depth
            if t.max() + t.min() > 0:
                lo = s
            else:
                hi = s
        return 0.5 * (lo + hi)

    for _ in range(3):
        D, x, y, z = distance(c)
        depth = np.maximum(D + z, 1e-9)
        c = c + centred_shift(x, depth) * right + centred_shift(y, depth) * up
    D, _, _, z = distance(c)
    D = max(D, 1e-3 - float(z.min()))  # every point in front of the camera
    cam.focal_point = tuple(c)
    cam.position = tuple(c - D * d)
    cam.up = tuple(up)
    plotter.renderer.ResetCameraClippingRange()
    return D


def view_overview(plotter, solution: Solution | None, points: np.ndarray | None = None) -> None:
    """An oblique view from behind and above the solved camera, framing the whole scene:
    where the photo was taken from and what it shows, at a glance. ``points`` (N, 3) are
    what must be seen (:func:`scene_points` of the scene shown); by default the solved
    points and the camera centre.

    In a short wide window (the dock at the bottom) a view from high above is limited by
    the height; a lower one shows the scene larger: the highest of a few elevations that
    shows it within 10 % of the largest is taken."""
    plotter.camera.parallel_projection = False
    if points is None or not len(points):
        lo, hi = scene_extent(solution)
        points = np.array(
            [[a, b, c] for a in (lo[0], hi[0]) for b in (lo[1], hi[1]) for c in (lo[2], hi[2])]
        )
    points = np.asarray(points, float).reshape(-1, 3)
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    span = max(float(np.linalg.norm(np.ptp(points, axis=0))), 1.0)
    cam = solution.camera if solution is not None else None
    if cam is not None and cam.C is not None:
        back = np.asarray(cam.C, float) - centre
        back[2] = 0.0
        back = back / (np.linalg.norm(back) or 1.0)
        side = np.cross([0.0, 0.0, 1.0], back)
        eyes = [
            centre + span * (OVERVIEW_BACK * back + OVERVIEW_SIDE * side + np.array([0.0, 0.0, up]))
            for up in (0.9, 0.6, 0.4)
        ]
    else:
        eyes = [centre + span * np.array([-1.0, -1.0, 1.0])]

    def fits(reserve):
        out = []
        for eye in eyes:
            plotter.camera.focal_point = tuple(centre)
            plotter.camera.position = tuple(eye)
            plotter.camera.up = (0.0, 0.0, 1.0)
            out.append(fit_view(plotter, points, reserve_px=reserve))
        return out

    # room for the callouts beside the model (two columns) or above and below it (two
    # stacks), whichever leaves the model larger; none when either would shrink it too much
    reserves = [(0.0, 0.0)]
    callouts = getattr(plotter.renderer, "_sv3d_callouts", None)
    if callouts is not None and callouts.texts:
        size = callouts.sizes()
        rows = int(np.ceil(len(size) / 2))
        reserves += [
            (float(size[:, 0].max()) + CALLOUT_GAP_PX, 0.0),
            (0.0, rows * float(size[:, 1].max() + 2.0) + CALLOUT_GAP_PX),
        ]
    tried = [(reserve, fits(reserve)) for reserve in reserves]
    best_free = min(tried[0][1])
    roomy = [t for t in tried[1:] if min(t[1]) <= MAX_SHRINK_FOR_LABELS * best_free]
    reserve, D = min(roomy, key=lambda t: min(t[1])) if roomy else tried[0]
    best = min(D)
    chosen = next(k for k, d in enumerate(D) if d <= 1.1 * best)
    plotter.camera.focal_point = tuple(centre)
    plotter.camera.position = tuple(eyes[chosen])
    plotter.camera.up = (0.0, 0.0, 1.0)
    fit_view(plotter, points, reserve_px=reserve)
