"""Values of the 3-D view as labels beside the model, each with a leader to its point.

The measurements' values would hide the model if drawn at their points: :class:`Callouts`
places them in columns (or rows) outside the model's outline on screen
(:func:`callout_boxes`, laid out again before every render) and draws a thin leader from
each point to its label (:func:`leader_end`). Screen positions come from the renderer's
camera (:func:`to_display`). Device pixels, x right, y down, as
:mod:`sv3dvision.ui.label_layout`; VTK's display coordinates (y up) only at the edges.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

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
    anchors: ArrayLike,
    sizes: ArrayLike,
    viewport: ArrayLike,
    model_box: ArrayLike,
    gap: float = CALLOUT_GAP_PX,
    pad: float = 2.0,
    obstacles: np.ndarray | None = None,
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
    vx0, vy0, vx1, vy1 = (float(v) for v in np.asarray(viewport, float).ravel())
    mx0, my0, mx1, my1 = (float(v) for v in np.asarray(model_box, float).ravel())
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


def to_display(renderer: Any, P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
        plotter: Any,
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
        self.texts: list[Any] = []
        self._sizes: tuple[float | None, np.ndarray] = (None, np.zeros((0, 2)))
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
        if self._sizes[0] == dpi:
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

    def layout(self, renderer: Any) -> None:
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

        def flip(xy: np.ndarray) -> np.ndarray:
            return np.column_stack([xy[:, 0], H - xy[:, 1]])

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


def _layout_callouts(renderer: Any) -> None:
    callouts = getattr(renderer, "_sv3d_callouts", None)
    if callouts is not None:
        callouts.layout(renderer)
