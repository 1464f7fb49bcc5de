"""Tools to place constrained points and measurements on the image canvas.

Integration API
---------------
``tools = MeasureTools(controller, view)`` with ``view`` the canvas (a QGraphicsView whose
scene units are image pixels, the centre of the top-left pixel at (0, 0), y down — as
:class:`sv3dvision.ui.canvas.ImageCanvas`). It filters the view's mouse and key events only
while a tool other than "select" is active, or while a point is dragged, so the canvas keeps
its own zoom, pan and line editing otherwise. ``tools.toolbar()`` is a QToolBar with one
checkable action per tool (shortcuts in :data:`TOOLS`), the point-σ box and the reference
dialog. Signals:

* ``pointSelected(str)``: a point was clicked or dragged (select it in 3-D / inspector).
* ``liveValues(dict)``: ``{measurement id: value}`` while a point is dragged
  (connect to ``MeasurementTable.model.set_live_values``); ``livePoints(dict)`` the 3-D
  positions, for the 3-D view.
* ``message(str)``: what the tool expects next (for the status bar).

Where a new point goes
----------------------
Distance, Area, Angle, Height and Reference make a new point where the click meets no
point; it lies on the constraint chosen in the toolbar's "New points on" box
(:class:`~sv3dvision.ui.placement.PlacementBox`; ``set_placement(on, through)``). Nothing
chosen: the click is refused and the status line says what to choose -- there is no
default plane. A click within ``PICK_RADIUS_PX`` of a point uses it. A point is deleted
(Delete/Backspace on the canvas, its context menu, the Point panel; what else goes is named
through ``prompts.confirm_delete``) or renamed (F2, the menu, the Point panel;
``prompts.new_name``) as one undo step. ``pointAdded`` / ``measurementAdded`` say what
was just made, so the window lets the user name it.

The same actions are available without a mouse (``click``, ``drag_*``, ``finish``) in image
pixels; the tests drive them directly and through real mouse events.

Tools
-----
========== =================================================================================
select     drag a point: every dependent value updates live; released, the scene re-solves
floor      a point on the floor (Z = 0)
height     click the top (a head), then the foot: it snaps straight below the top along the
           vertical vanishing point; gives a foot on the chosen placement (below), the top
           on the vertical line through it and a height measurement. Clicking an existing
           point first uses it as the foot.
vertical   a point on the vertical line through a point (click the point, then the top)
wall       a point on the wall through two floor points (click both, then the point)
horizontal a point on the horizontal plane through a point (a table top)
X, Y, Z    a point on the plane X, Y or Z = const through a point
distance   two points (existing, or new points on the chosen placement)
area       a polygon: click its corners, close on the first corner, press Enter or double-click
angle      three points P, Q, R: the angle at Q
reference  two points, then the known length and its σ
face       a planar face of the scene (exported, shown in 3-D): click existing points in order,
           close as an area, then name it (default ``face_N``); one undoable edit. While the
           project records no face the exports write the proposed ones (floor, walls, area
           polygons): the first face drawn is recorded together with those the Faces panel
           ticks (``ticked_faces``), so none of them disappears. The status bar says when
           the solved points of the new face are not on one plane (the export warns too).
========== =================================================================================

The main window sets ``tools.ticked_faces`` (a callable returning the FaceSpecs the exports
write now) and ``tools.face_ids`` (the ids in use, recorded or proposed). The reference and
the name of a face are asked through ``prompts`` (:class:`~sv3dvision.ui.prompts.Prompts`;
Qt dialogs by default, tests pass a :class:`~sv3dvision.ui.prompts.ScriptedPrompts`).
``tools.detach()`` lets go of the view and the controller (the window is closing).

The tools never solve: a drag is one gesture of the controller (``begin_gesture`` ..
``end_gesture``); the controller's owner decides when to solve (the window's scheduler).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from PySide6.QtCore import QEvent, QObject, Qt, Signal
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QDoubleSpinBox, QLabel, QToolBar, QWidget

from ..app.presentation import fixed
from ..app.translate import translate
from ..core import image_geometry
from ..core.faces import planarity
from ..model import commands
from ..model.commands import ModelError
from ..model.controller import Controller
from ..model.live import LiveEvaluator
from ..model.project import FaceSpec, Measurement, Point
from .measure_widgets import ConstraintEditor, MeasureOverlay, ReferenceDialog  # noqa: F401
from .placement import PlacementBox, constraint_text
from .placing import PLACING_TOOLS, TOOLS, PlacingMixin
from .point_edits import PointEditsMixin
from .prompts import Prompts, QtPrompts
from .quantity_entry import DecimalSpinBox

# the tools that make a measurement (the rest place or select points)
MEASURING_TOOLS = ("height", "distance", "area", "angle", "reference", "face")

PICK_RADIUS_PX = 8.0  # screen pixels within which a click picks an existing point


def vertical_snap(anchor_xy, cursor_xy, solution) -> tuple[float, float]:
    """:func:`sv3dvision.core.image_geometry.vertical_snap` with the camera and the Z
    vanishing point of ``solution`` (the cursor unchanged without them)."""
    cam = solution.camera if solution is not None else None
    vp = solution.vanishing_points.get("Z") if solution is not None else None
    return image_geometry.vertical_snap(anchor_xy, cursor_xy, cam, None if vp is None else vp.h)


def face_planarity(solution, face_id: str, names) -> str | None:
    """What is wrong with the plane of a face's solved points, in one line, or None.

    The points must be solved (a solution with their 3-D positions), not collinear, and
    within ``core.faces.PLANARITY_TOL`` of the size of the face from their best plane, the
    test the export applies (it skips such a face with a warning)."""
    pts = solution.points if solution is not None else {}
    X = [pts[n].xyz for n in names if n in pts and pts[n].xyz is not None]
    if len(X) < len(names):
        return translate(
            "MeasureTools",
            "face {face}: not all its points are solved yet; its plane is checked at export",
        ).format(face=face_id)
    shape, dev = planarity(X)
    if shape == "collinear":
        return translate(
            "MeasureTools",
            "face {face}: its points are on one line, not a face; the export will skip it",
        ).format(face=face_id)
    if shape == "not_planar":
        return translate(
            "MeasureTools",
            "face {face}: its points are not on one plane (one is {mm} mm off the best plane); "
            "the export will warn and skip it",
        ).format(face=face_id, mm=fixed(dev * 1000, 1))
    return None


def unique_name(taken, prefix: str) -> str:
    k = 1
    while f"{prefix}{k}" in taken:
        k += 1
    return f"{prefix}{k}"


@dataclass
class _Pending:
    """What a multi-click tool has collected so far: existing point names or new
    (name, Point) to create, in click order."""

    picks: list = field(default_factory=list)  # str (existing) or (name, Point)

    def names(self) -> list[str]:
        return [p if isinstance(p, str) else p[0] for p in self.picks]


class MeasureTools(PlacingMixin, PointEditsMixin, QObject):
    """The measuring tools on a canvas (see the module doc for the integration API)."""

    pointSelected = Signal(str)
    liveValues = Signal(dict)
    livePoints = Signal(dict)
    message = Signal(str)
    toolChanged = Signal(str)
    pointAdded = Signal(str)  # a new point was placed (name it: the constraint editor)
    measurementAdded = Signal(str)  # a new measurement (name it: the table)
    constraintEditRequested = Signal(str)  # "Change constraint…" of a point's context menu
    projectChanged = Signal(str)  # the controller's change kind: "undo", "redo", "project", ...

    def __init__(
        self,
        controller: Controller,
        view=None,
        parent: QObject | None = None,
        *,
        prompts: Prompts | None = None,
    ):
        super().__init__(parent)
        self.controller = controller
        self.view = view
        self.prompts: Prompts = prompts if prompts is not None else QtPrompts(view)
        self.tool = "select"
        self.pending = _Pending()
        self.preview: list[tuple[float, float]] = []
        self.highlighted: set[str] = set()
        self.selected_point: str | None = None
        self.ticked_faces = None  # callable -> [FaceSpec] the exports write now (main window)
        self.face_ids = None  # callable -> ids of the faces recorded or proposed
        self._drag: str | None = None
        self._gesture = 0
        self._evaluator: LiveEvaluator | None = None
        self.sigma_box: QDoubleSpinBox | None = None  # made by toolbar()
        self.placement_box: PlacementBox | None = None  # made by toolbar()
        self.measurement_bar: QToolBar | None = None  # made by toolbar()
        self._over_point = False  # the cursor is over an existing point (hover)
        # the constraint of a new point (the "New points on" box): None until chosen
        self.placement_on: str | None = None
        self.placement_through: str | tuple[str, str] | None = None
        self._unsubscribe = controller.subscribe(self._forward)
        self.overlay = MeasureOverlay(self)
        self.actions = QActionGroup(self)
        self.actions.setExclusive(True)
        self._action = {}
        for tool, (label, key, _, _) in TOOLS.items():
            label = translate("MeasureTools", label)
            act = QAction(label, self)
            act.setCheckable(True)
            act.setShortcut(QKeySequence(key))
            act.setToolTip(
                translate("MeasureTools", "{tool} ({key}): {what}").format(
                    tool=label, key=key, what=self._first_hint(tool)
                )
            )
            act.triggered.connect(lambda _=False, t=tool: self.set_tool(t))
            self.actions.addAction(act)
            self._action[tool] = act
        self._action["select"].setChecked(True)
        if view is not None:
            view.scene().addItem(self.overlay)
            view.viewport().installEventFilter(self)
            view.installEventFilter(self)

    def _forward(self, controller, change) -> None:
        if change.kind != "clean":
            if change.kind != "solved" and self.placement_box is not None and not self._drag:
                self.placement_box.set_point_names(list(controller.project.points))
            if self.selected_point not in controller.project.points:
                self.selected_point = None
            self.projectChanged.emit(change.kind)
            if change.kind in ("undo", "redo", "project"):
                self._update()

    def set_controller(self, controller: Controller) -> None:
        """Work on another controller (the main window makes one per opened document)."""
        if self._drag is not None:
            self.drag_end()
        self._unsubscribe()
        self.controller = controller
        self._unsubscribe = controller.subscribe(self._forward)
        self.selected_point = None
        self.highlighted = set()
        self.cancel()
        if self.sigma_box is not None:
            self.sigma_box.setValue(controller.project.point_sigma_px)
        if self.placement_box is not None:
            self.placement_box.set_point_names(list(controller.project.points))
        if self.placement_through is not None:
            self.set_placement(None)  # its point was in the other project
        self.projectChanged.emit("project")

    @property
    def dragging(self) -> bool:
        """True while a point is being dragged."""
        return self._drag is not None

    def detach(self) -> None:
        """Let go of the view (event filters, the overlay) and of the controller; the tools
        do nothing afterwards. Needed before the view is destroyed: a Python event filter
        still installed, or a Python-made item still in the scene, while Qt tears the view
        down crashes the interpreter."""
        if self.view is not None:
            self.view.viewport().removeEventFilter(self)
            self.view.removeEventFilter(self)
        if self.overlay.scene() is not None:
            self.overlay.scene().removeItem(self.overlay)
        self._unsubscribe()

    # --- tool state -----------------------------------------------------------------------
    def set_tool(self, tool: str) -> None:
        if tool not in TOOLS:
            raise ValueError(f"unknown tool {tool!r}")
        self.tool = tool
        self.cancel()
        self._action[tool].setChecked(True)
        self._update_cursor()
        self.toolChanged.emit(tool)
        self.message.emit(self._hint())

    def cancel(self) -> None:
        """Forget the clicks of the tool in progress."""
        self.pending = _Pending()
        self.preview = []
        self._update()

    def set_highlighted(self, measurement_ids) -> None:
        """Measurements to highlight (the table's selection)."""
        self.highlighted = set(measurement_ids)
        self._update()

    def select_point(self, name: str | None) -> None:
        self.selected_point = name
        self._update()

    def _placed(self, name: str) -> None:
        """A point tool placed ``name``: select it, and let the user name it."""
        self.select_point(name)
        self.pointSelected.emit(name)
        self.pointAdded.emit(name)
        p = self.controller.project.points[name]
        self.message.emit(
            translate(
                "MeasureTools",
                "{name} placed on {where}; rename it in the Point panel or with F2",
            ).format(name=name, where=constraint_text(p.on, p.through))
        )

    def _update(self) -> None:
        self.overlay.update()

    # --- geometry helpers -----------------------------------------------------------------
    def _pick_radius(self) -> float:
        """PICK_RADIUS_PX screen pixels in image pixels."""
        if self.view is None:
            return PICK_RADIUS_PX
        s = self.view.transform().m11() or 1.0
        return PICK_RADIUS_PX / s

    def hit_point(self, xy) -> str | None:
        """The existing point nearest to ``xy`` within the pick radius, or None."""
        best, best_d = None, self._pick_radius()
        for name, p in self.controller.project.points.items():
            d = float(np.hypot(p.xy[0] - xy[0], p.xy[1] - xy[1]))
            if d <= best_d:
                best, best_d = name, d
        return best

    def _new_name(self, extra=()) -> str:
        return unique_name(set(self.controller.project.points) | set(extra), "P")

    def _new_measurement_id(self, kind: str) -> str:
        prefix = {"distance": "d", "height": "h", "area": "area", "angle": "angle"}[kind]
        return unique_name({m.id for m in self.controller.project.measurements}, prefix)

    def _apply(self, edit) -> bool:
        try:
            self.controller.apply(edit)
        except ModelError as err:
            self.message.emit(str(err))
            return False
        return True

    # --- clicks -----------------------------------------------------------------------------
    def click(self, xy) -> None:
        """A click of the current tool at image position ``xy`` (distorted px)."""
        xy = (float(xy[0]), float(xy[1]))
        tool = self.tool
        hit = self.hit_point(xy)
        if tool == "select":
            self.select_point(hit)
            if hit:
                self.pointSelected.emit(hit)
            return
        if tool == "floor":
            name = self._new_name()
            if self._apply(commands.add_point(name, Point(xy=xy, on="floor"))):
                self._placed(name)
            return
        if tool == "height":
            return self._height_click(xy, hit)
        on, needed = TOOLS[tool][2], TOOLS[tool][3]
        if on is not None:  # constrained point tools
            if len(self.pending.picks) < needed:
                if hit is None:
                    self.message.emit(translate("MeasureTools", "click an existing point first"))
                    return
                self.pending.picks.append(hit)
                self.message.emit(self._hint())
                return
            base = self.pending.names()
            name = self._new_name()
            through = base[0] if needed == 1 else tuple(base)
            ok = self._apply(commands.add_point(name, Point(xy=xy, on=on, through=through)))
            self.cancel()
            if ok:
                self._placed(name)
            return
        # measurement tools: existing points, or new points on the chosen placement (a face:
        # existing only)
        names = self.pending.names()
        if (
            tool in ("area", "face")
            and hit is not None
            and names
            and hit == names[0]
            and len(names) >= 3
        ):
            return self.finish()
        if hit is not None and hit in names:
            self.message.emit(
                translate("MeasureTools", "{name} is already part of this {tool}").format(
                    name=hit, tool=translate("MeasureTools", TOOLS[tool][0])
                )
            )
            return
        if tool == "face" and hit is None:
            self.message.emit(
                translate(
                    "MeasureTools",
                    "a face's corners are points of the project: click one (place a "
                    "point first with a point tool)",
                )
            )
            return
        if hit is None:
            new = self._new_point(xy, names)
            if new is None:
                return  # refused: the message says what to choose
        self.pending.picks.append(hit if hit is not None else new)
        n = len(self.pending.picks)
        if (tool in ("distance", "reference") and n == 2) or (tool == "angle" and n == 3):
            return self.finish()
        self.preview = [self._xy_of(p) for p in self.pending.picks]
        self._update()
        self.message.emit(self._hint())

    def _xy_of(self, pick) -> tuple[float, float]:
        return (
            tuple(self.controller.project.points[pick].xy) if isinstance(pick, str) else pick[1].xy
        )

    def _height_click(self, xy, hit) -> None:
        if not self.pending.picks:
            if hit is not None:  # an existing point: it is the foot, next click the top
                self.pending.picks.append(("foot", hit))
            else:
                why = self._placement_refusal()  # the foot will be new: say so now
                if why is not None:
                    self.message.emit(why)
                    return
                self.pending.picks.append(("top", xy))
            self.message.emit(
                translate("MeasureTools", "Height: click the top: it snaps above the foot")
                if hit is not None
                else self._hint()
            )
            return
        kind, first = self.pending.picks[0]
        project = self.controller.project
        solution = self.controller.solution
        edits = []
        if kind == "foot":
            foot = first
            top_xy = vertical_snap(project.points[foot].xy, xy, solution)
        else:
            new = self._new_point(vertical_snap(first, xy, solution))
            if new is None:
                return
            foot = new[0]
            edits.append(commands.add_point(*new))
            top_xy = first
        top = self._new_name([foot])
        edits.append(commands.add_point(top, Point(xy=top_xy, on="vertical_line", through=foot)))
        mid = self._new_measurement_id("height")
        edits.append(commands.add_measurement(Measurement(mid, "height", (foot, top))))
        self.cancel()
        if self._apply(commands.compound(f"Measure height {mid}", edits)):
            self.measurementAdded.emit(mid)

    def hover(self, xy) -> None:
        """The cursor moved to ``xy`` (preview of the tool in progress; over an existing
        point, the cursor says it will be used)."""
        if self.tool in PLACING_TOOLS and self.view is not None:
            hit = self.hit_point(xy)
            over = hit is not None
            if over != self._over_point:
                self._over_point = over
                if over:
                    self.view.viewport().setCursor(Qt.PointingHandCursor)
                    self.message.emit(
                        translate("MeasureTools", "{tool}: a click uses the point {name}").format(
                            tool=translate("MeasureTools", TOOLS[self.tool][0]), name=hit
                        )
                    )
                else:
                    self._update_cursor()
                    self.message.emit(self._hint())
        if not self.pending.picks:
            if self.preview:
                self.preview = []
                self._update()
            return
        if self.tool == "height":
            kind, first = self.pending.picks[0]
            anchor = self.controller.project.points[first].xy if kind == "foot" else first
            self.preview = [tuple(anchor), vertical_snap(anchor, xy, self.controller.solution)]
        elif TOOLS[self.tool][2] is not None:
            self.preview = [
                tuple(self.controller.project.points[self.pending.names()[-1]].xy),
                tuple(xy),
            ]
        else:
            self.preview = [self._xy_of(p) for p in self.pending.picks] + [tuple(xy)]
        self._update()

    def finish(self) -> None:
        """Complete the measurement in progress (Enter; closes an area)."""
        tool, picks = self.tool, list(self.pending.picks)
        names = self.pending.names()
        need = {"distance": 2, "reference": 2, "angle": 3, "area": 3, "face": 3}.get(tool)
        if need is None or len(picks) < need:
            return
        if tool == "face":
            self.cancel()
            return self._record_face(names)
        edits = [commands.add_point(p[0], p[1]) for p in picks if not isinstance(p, str)]
        self.cancel()
        if tool == "reference":
            reference = self.prompts.reference(
                list(self.controller.project.points)
                + [p[0] for p in picks if not isinstance(p, str)],
                names[0],
                names[1],
            )
            if reference is None:
                return
            edits.append(commands.add_reference(reference))
            self._apply(commands.compound(f"Add reference {'-'.join(names)}", edits))
            return
        mid = self._new_measurement_id(tool)
        edits.append(commands.add_measurement(Measurement(mid, tool, tuple(names))))
        if self._apply(commands.compound(f"Measure {tool} {mid}", edits)):
            self.measurementAdded.emit(mid)

    # --- faces ---------------------------------------------------------------------------------
    def _taken_face_ids(self) -> set[str]:
        taken = {f.id for f in self.controller.project.faces}
        if self.face_ids is not None:
            taken |= set(self.face_ids())
        return taken

    def _record_face(self, names: list[str]) -> bool:
        """Name the polygon ``names`` and record it as a face (one undoable edit)."""
        taken = self._taken_face_ids()
        name = self.prompts.face_name(unique_name(taken, "face_"), taken)
        if not name:
            self.message.emit(translate("MeasureTools", "no face recorded"))
            return False
        if name in taken:
            self.message.emit(
                translate(
                    "MeasureTools", 'there is already a face "{name}": choose another name'
                ).format(name=name)
            )
            return False
        face = FaceSpec(name, tuple(names))
        if not self.controller.project.faces and self.ticked_faces is not None:
            # the first recorded face replaces the proposals in the exports: record the
            # ones the user sees ticked with it
            edit = commands.confirm_faces([*self.ticked_faces(), face], f"Add face {name}")
        else:
            edit = commands.add_face(face)
        if not self._apply(edit):
            return False
        note = face_planarity(self.controller.solution, name, names)
        self.message.emit(
            note
            if note
            else translate(
                "MeasureTools", "face {name} recorded (%n corners)", None, len(names)
            ).format(name=name)
        )
        return True

    # --- dragging a point (live update) --------------------------------------------------------
    def drag_start(self, name: str) -> None:
        """Start moving point ``name``: the camera of the last solve is kept; every value
        is re-evaluated on each move (see :mod:`sv3dvision.model.live`)."""
        self._drag = name
        self._gesture += 1
        self.controller.begin_gesture()
        self._evaluator = LiveEvaluator(self.controller.solution)
        self.select_point(name)
        self.pointSelected.emit(name)

    def drag_move(self, xy) -> dict:
        """Move the dragged point to ``xy``; returns (and emits) the live values."""
        if self._drag is None:
            return {}
        p = self.controller.project.points[self._drag]
        if p.on == "vertical_line" and p.through in self.controller.project.points:
            xy = vertical_snap(
                self.controller.project.points[p.through].xy, xy, self.controller.solution
            )
        self.controller.apply(commands.move_point(self._drag, xy, gesture=self._gesture))
        result = self._evaluator.evaluate(self.controller.project)
        self.liveValues.emit(result.values)
        self.livePoints.emit(result.points)
        self._update()
        return result.values

    def drag_end(self) -> None:
        """Release: one undo step for the whole drag; the controller's owner solves it
        (σ included)."""
        if self._drag is None:
            return
        self._drag = None
        self.controller.end_gesture()

    # --- settings -----------------------------------------------------------------------------
    def set_point_sigma(self, sigma_px: float) -> bool:
        """σ of a clicked point, pixels (default 1 px), as an undoable setting."""
        if sigma_px == self.controller.project.point_sigma_px:
            return False
        return self._apply(commands.set_settings(point_sigma_px=float(sigma_px)))

    def set_constraint(self, name: str, on: str, through=None) -> bool:
        """Change the constraint of point ``name`` (undoable; refused if inconsistent)."""
        return self._apply(commands.set_constraint(name, on, through))

    def open_reference_dialog(self, first: str | None = None, second: str | None = None) -> bool:
        reference = self.prompts.reference(list(self.controller.project.points), first, second)
        if reference is None:
            return False
        return self._apply(commands.add_reference(reference))

    def toolbar(self, parent: QWidget | None = None) -> QToolBar:
        """A toolbar with the tools, the clicked-point σ and the reference dialog."""
        bar = QToolBar(translate("MeasureTools", "Measure"), parent)
        bar.setObjectName("measure_toolbar")
        # first, so a narrow window never hides it: where a new point goes
        box = PlacementBox(bar)
        box.set_point_names(list(self.controller.project.points))
        box.set_choice(self.placement_on, self.placement_through)
        box.changed.connect(lambda on, through: self.set_placement(on or None, through))
        self.placement_box = box
        bar.addWidget(box)
        bar.addSeparator()
        # the measuring tools on a bar of their own (``measurement_bar``), which the window
        # puts beside its main toolbar: one row of every tool is cut off at 1366 px
        measuring = QToolBar(translate("MeasureTools", "Measurements"), parent)
        measuring.setObjectName("measurement_toolbar")
        for tool, act in self._action.items():
            (measuring if tool in MEASURING_TOOLS else bar).addAction(act)
        self.measurement_bar = measuring
        bar.addSeparator()
        bar.addWidget(QLabel(" " + translate("MeasureTools", "point σ") + " ", bar))
        spin = DecimalSpinBox(bar)  # . or , whatever the locale
        spin.setRange(0.05, 50.0)
        spin.setDecimals(2)
        spin.setSingleStep(0.1)
        spin.setSuffix(" px")
        spin.setValue(self.controller.project.point_sigma_px)
        spin.setToolTip(
            translate(
                "MeasureTools",
                "σ of a clicked point, pixels (each coordinate); use the loupe to "
                "place to sub-pixel and lower it",
            )
        )
        spin.editingFinished.connect(lambda: self.set_point_sigma(spin.value()))
        self.sigma_box = spin
        bar.addWidget(spin)
        return bar

    # --- Qt events of the canvas -----------------------------------------------------------------
    def _view_claims(self, event) -> bool:
        """With the select tool, the canvas's own gestures win over dragging a point: the
        endpoint handle of the line the user selected (room corners are often both), and
        drawing a new line (ImageCanvas.hit_handle / draw_mode; absent on a plain view)."""
        if getattr(self.view, "draw_mode", False):
            return True
        hit_handle = getattr(self.view, "hit_handle", None)
        return hit_handle is not None and hit_handle(event.position()) is not None

    _FILTERED = (
        QEvent.KeyPress,
        QEvent.ContextMenu,
        QEvent.MouseButtonPress,
        QEvent.MouseMove,
        QEvent.MouseButtonRelease,
        QEvent.MouseButtonDblClick,
    )

    def eventFilter(self, obj, event) -> bool:
        # the event type first, before touching the view: a view being destroyed sends its
        # filters events from its destructor, when self.view.viewport() would raise (and a
        # Python error raised there crashes the process)
        et = event.type()
        if self.view is None or et not in self._FILTERED:
            return False
        if obj is self.view and et == QEvent.KeyPress:
            if event.key() in (Qt.Key_Return, Qt.Key_Enter) and self.pending.picks:
                self.finish()
                return True
            if event.key() == Qt.Key_Escape and self.pending.picks:
                self.cancel()
                return True
            if not self.pending.picks and self.selected_point is not None:
                if event.key() in (Qt.Key_Delete, Qt.Key_Backspace):
                    self.delete_point(self.selected_point)
                    return True
                if event.key() == Qt.Key_F2:
                    self.rename_point(self.selected_point)
                    return True
            return False
        if obj is not self.view.viewport():
            return False
        if et == QEvent.ContextMenu:
            pos = self.view.mapToScene(event.pos())
            hit = self.hit_point((pos.x(), pos.y()))
            if hit is None or self.pending.picks:
                return False
            self.select_point(hit)
            self.pointSelected.emit(hit)
            self._menu = self.point_menu(hit, self.view)  # kept alive while it shows
            self._menu.popup(event.globalPos())
            return True
        if et == QEvent.MouseButtonDblClick:
            if self.tool == "select":
                return False
            # a double-click closes a polygon on the corner under it (placed by the press
            # before it, or now when that press did not come through)
            if self.tool in ("area", "face") and event.button() == Qt.LeftButton:
                pos = self.view.mapToScene(event.position().toPoint())
                hit = self.hit_point((pos.x(), pos.y()))
                if hit is not None and hit not in self.pending.names():
                    self.click((pos.x(), pos.y()))
                self.finish()
            return True
        pos = self.view.mapToScene(event.position().toPoint())
        xy = (pos.x(), pos.y())
        if et == QEvent.MouseButtonPress and event.button() == Qt.LeftButton:
            if self.tool == "select":
                if self._view_claims(event):
                    return False  # the canvas's own gesture (a line endpoint, draw mode)
                hit = self.hit_point(xy)
                if hit is None:
                    return False  # the canvas pans / picks lines
                self.drag_start(hit)
                return True
            self.click(xy)
            return True
        if et == QEvent.MouseMove:
            if self._drag is not None:
                self.drag_move(xy)
                return True
            if self.tool != "select":
                self.hover(xy)
            return False  # the canvas still tracks the cursor (status bar, loupe)
        if et == QEvent.MouseButtonRelease and self._drag is not None:
            self.drag_end()
            return True
        return self.tool != "select" and et == QEvent.MouseButtonRelease
