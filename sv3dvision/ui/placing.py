"""Where the measuring tools put a new point, and what the status line says before each
click (a mixin of :class:`~sv3dvision.ui.measure_tools.MeasureTools`).

A click of Distance, Area, Angle, Height or Reference where there is no point makes a new
point on the constraint chosen in the "New points on" box (:mod:`.placement`); with
nothing chosen the click is refused and the message says what to choose. The cursor shows
the choice (:func:`~.placement.placement_cursor`), a hand over a point a click would use.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

from PySide6.QtCore import Qt

from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..model.controller import Controller
from ..model.project import Point
from .placement import PlacementBox, constraint_text, placement_cursor, through_count

# tool -> (label, shortcut, constraint of the point it creates, points to pick first)
TOOLS = {
    "select": (QT_TRANSLATE_NOOP("MeasureTools", "Select / drag"), "Esc", None, 0),
    "floor": (QT_TRANSLATE_NOOP("MeasureTools", "Floor point"), "F", "floor", 0),
    "height": (QT_TRANSLATE_NOOP("MeasureTools", "Height"), "H", None, 0),
    "vertical_line": (
        QT_TRANSLATE_NOOP("MeasureTools", "On vertical line"),
        "V",
        "vertical_line",
        1,
    ),
    "vertical": (QT_TRANSLATE_NOOP("MeasureTools", "On wall"), "W", "vertical", 2),
    "horizontal": (
        QT_TRANSLATE_NOOP("MeasureTools", "On horizontal plane"),
        "T",
        "horizontal",
        1,
    ),
    "X": (QT_TRANSLATE_NOOP("MeasureTools", "On X = const"), "Shift+X", "X", 1),
    "Y": (QT_TRANSLATE_NOOP("MeasureTools", "On Y = const"), "Shift+Y", "Y", 1),
    "Z": (QT_TRANSLATE_NOOP("MeasureTools", "On Z = const"), "Shift+Z", "Z", 1),
    "distance": (QT_TRANSLATE_NOOP("MeasureTools", "Distance"), "D", None, 0),
    "area": (QT_TRANSLATE_NOOP("MeasureTools", "Area"), "A", None, 0),
    "angle": (QT_TRANSLATE_NOOP("MeasureTools", "Angle"), "G", None, 0),
    "reference": (QT_TRANSLATE_NOOP("MeasureTools", "Reference distance"), "R", None, 0),
    "face": (QT_TRANSLATE_NOOP("MeasureTools", "Face"), "P", None, 0),
}
# the tools whose click where there is no point makes a point on the chosen placement
PLACING_TOOLS = ("height", "distance", "area", "angle", "reference")


def through_names(through: str | Sequence[str] | None) -> tuple[str, ...]:
    """The point names of a ``through`` (none, one or a pair)."""
    if through is None:
        return ()
    return (through,) if isinstance(through, str) else tuple(through)


class PlacingMixin:
    """The placement of new points and the tools' hints (see the module doc)."""

    # of MeasureTools
    controller: Controller
    view: Any
    tool: str
    pending: Any
    message: Any  # Signal(str)
    placement_box: PlacementBox | None
    placement_on: str | None
    placement_through: str | tuple[str, str] | None
    _over_point: bool
    _new_name: Callable[..., str]

    # --- where new points go ----------------------------------------------------------------
    def set_placement(self, on: str | None, through: Any = None) -> None:
        """The constraint of the next new point (the "New points on" box): ``on`` one of
        :data:`~sv3dvision.ui.placement.PLACEMENTS` (None: nothing chosen, new points are
        refused), ``through`` the point (or two, for a wall) it goes through."""
        self.placement_on = on or None
        self.placement_through = through if self.placement_on is not None else None
        if self.placement_box is not None:
            self.placement_box.set_choice(self.placement_on, self.placement_through)
        self._update_cursor()
        self.message.emit(self._hint())

    def placement_words(self) -> str:
        """The chosen constraint in words."""
        return constraint_text(self.placement_on, self.placement_through)

    def _placement_refusal(self) -> str | None:
        """Why no new point can be placed now (one line), or None."""
        tool = translate("MeasureTools", TOOLS[self.tool][0])
        if self.placement_on is None:
            return translate(
                "MeasureTools",
                "{tool}: there is no point here, and nothing is chosen for a new one: choose "
                "under \u201cNew points on\u201d what it lies on (the floor, a plane, a line), "
                "or click an existing point",
            ).format(tool=tool)
        n = through_count(self.placement_on)
        ids = through_names(self.placement_through)
        if len(ids) < n:
            return translate(
                "MeasureTools",
                "{tool}: choose the point that {where} goes through "
                "(\u201cNew points on\u201d), then click",
            ).format(tool=tool, where=self.placement_words())
        missing = [q for q in ids if q not in self.controller.project.points]
        if missing:
            return translate(
                "MeasureTools", "{tool}: there is no point {name} for the new point to hang off"
            ).format(tool=tool, name=missing[0])
        return None

    def _new_point(
        self, xy: Sequence[float], taken: Iterable[str] = ()
    ) -> tuple[str, Point] | None:
        """A new point at ``xy`` on the chosen constraint, named, or None (refused: the
        message says what to choose)."""
        why = self._placement_refusal()
        if why is not None or self.placement_on is None:
            self.message.emit(why)
            return None
        return (
            self._new_name(taken),
            Point(
                xy=(float(xy[0]), float(xy[1])),
                on=self.placement_on,
                through=self.placement_through,
            ),
        )

    def _update_cursor(self) -> None:
        self._over_point = False
        if self.view is None:
            return
        vp = self.view.viewport()
        if self.tool in PLACING_TOOLS:
            vp.setCursor(placement_cursor(self.placement_on))
        elif self.tool == "select":
            vp.unsetCursor()
        else:
            vp.setCursor(Qt.CursorShape.CrossCursor)

    def _first_hint(self, tool: str) -> str:
        """What tool ``tool`` does (its tooltip)."""
        return {
            "select": translate("MeasureTools", "click a point to select it, drag it to move it"),
            "floor": translate("MeasureTools", "click: a new point on the floor"),
            "height": translate(
                "MeasureTools", "click the top, then the foot (or an existing foot, then the top)"
            ),
            "vertical_line": translate(
                "MeasureTools", "click a point, then a new point on the vertical line through it"
            ),
            "vertical": translate(
                "MeasureTools", "click two points, then a new point on the wall through them"
            ),
            "horizontal": translate(
                "MeasureTools",
                "click a point, then a new point on the horizontal plane through it",
            ),
            "X": translate("MeasureTools", "click a point, then a new point on X = const"),
            "Y": translate("MeasureTools", "click a point, then a new point on Y = const"),
            "Z": translate("MeasureTools", "click a point, then a new point on Z = const"),
            "distance": translate("MeasureTools", "click two points"),
            "area": translate("MeasureTools", "click the corners, close on the first"),
            "angle": translate("MeasureTools", "click P, Q (the vertex), R"),
            "reference": translate("MeasureTools", "click the two ends of a known length"),
            "face": translate("MeasureTools", "click existing points in order, close on the first"),
        }[tool]

    def _hint(self) -> str:
        """The status line: what the tool expects next, and where a new point goes."""
        n = len(self.pending.picks)
        t = self.tool
        tool = translate("MeasureTools", TOOLS[t][0])
        if t in PLACING_TOOLS:
            which = self._which_point(t, n)
            why = self._placement_refusal()
            if why is not None:
                if self.placement_on is None:
                    return translate(
                        "MeasureTools",
                        "{tool}: choose what {which} lies on (\u201cNew points on\u201d), "
                        "then click it; or click an existing point",
                    ).format(tool=tool, which=which)
                return why
            return translate(
                "MeasureTools",
                "{tool}: click {which}; a new point goes on {where} (an existing point is "
                "used as it is)",
            ).format(tool=tool, which=which, where=self.placement_words())
        needed = TOOLS[t][3]
        if needed:
            if n < needed:
                return translate(
                    "MeasureTools", "{tool}: click the point(s) the new point hangs off ({n}/{k})"
                ).format(tool=tool, n=n, k=needed)
            return translate("MeasureTools", "{tool}: click the new point").format(tool=tool)
        if t == "face":
            return translate(
                "MeasureTools",
                "Face: click the face's corners (existing points) in order; click the first "
                "again, press Enter or double-click to close",
            )
        if t == "select":
            return translate(
                "MeasureTools",
                "Select: click a point to select it (Delete removes it, right-click for more); "
                "drag it to move it",
            )
        return translate("MeasureTools", "{tool}: {what}").format(
            tool=tool, what=self._first_hint(t)
        )

    @staticmethod
    def _which_point(tool: str, n: int) -> str:
        """The point the next click gives, in words."""
        if tool == "height":
            return (
                translate("MeasureTools", "the top (e.g. the head), then the foot")
                if n == 0
                else translate("MeasureTools", "the foot (it snaps straight below the top)")
            )
        if tool == "angle":
            return [
                translate("MeasureTools", "P, the end of the first arm"),
                translate("MeasureTools", "Q, the vertex"),
                translate("MeasureTools", "R, the end of the second arm"),
            ][min(n, 2)]
        if tool == "area":
            return (
                translate("MeasureTools", "the first corner")
                if n == 0
                else translate(
                    "MeasureTools",
                    "corner {k} (the first again, Enter or a double-click closes it)",
                ).format(k=n + 1)
            )
        return (
            translate("MeasureTools", "the first point")
            if n == 0
            else translate("MeasureTools", "the second point")
        )
