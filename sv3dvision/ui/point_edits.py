"""Deleting and renaming points from the canvas (a mixin of
:class:`~sv3dvision.ui.measure_tools.MeasureTools`): each one undo step; deleting a point
that other points, measurements, references or faces use first names what goes with it
(``prompts.confirm_delete``), a new name is asked through ``prompts.new_name``."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import Qt
from PySide6.QtGui import QKeySequence
from PySide6.QtWidgets import QMenu, QWidget

from ..app.translate import translate
from ..model import commands
from ..model.commands import Edit, removal_of
from ..model.controller import Controller
from .placing import through_names
from .prompts import Prompts


class PointEditsMixin:
    """Delete, rename and the context menu of a point (see the module doc)."""

    # of MeasureTools
    controller: Controller
    prompts: Prompts
    selected_point: str | None
    placement_on: str | None
    placement_through: str | tuple[str, str] | None
    message: Any  # Signal(str)
    pointSelected: Any  # Signal(str)
    constraintEditRequested: Any  # Signal(str)
    _apply: Callable[[Edit], bool]
    cancel: Callable[[], None]
    select_point: Callable[[str | None], None]
    set_placement: Callable[..., None]
    _update: Callable[[], None]

    # --- deleting and renaming ------------------------------------------------------------------
    def removal_text(self, name: str) -> str:
        """What deleting point ``name`` removes besides it, in words ("" when nothing)."""
        project = self.controller.project
        plan = removal_of(project, name)
        parts = []
        if len(plan.points) > 1:
            parts.append(
                translate("MeasureTools", "the points built on it: {names}").format(
                    names=", ".join(plan.points[1:])
                )
            )
        if plan.measurements:
            labels = {m.id: m.label or m.id for m in project.measurements}
            parts.append(
                translate("MeasureTools", "the measurements {names}").format(
                    names=", ".join(labels[m] for m in plan.measurements)
                )
            )
        if plan.references:
            refs = [
                translate("MeasureTools", "{a}\u2013{b} ({length} m)").format(
                    a=project.references[i].points[0],
                    b=project.references[i].points[1],
                    length=f"{project.references[i].length:g}",
                )
                for i in plan.references
            ]
            parts.append(
                translate("MeasureTools", "the references {names}").format(names=", ".join(refs))
            )
        if plan.faces:
            parts.append(
                translate("MeasureTools", "the faces {names}").format(names=", ".join(plan.faces))
            )
        return "; ".join(parts)

    def delete_point(self, name: str | None = None) -> bool:
        """Delete point ``name`` (the selected one by default) as one undo step; when other
        points, measurements, references or faces use it, the user is asked first, told
        what else goes (:meth:`Prompts.confirm_delete`)."""
        name = name or self.selected_point
        if name is None or name not in self.controller.project.points:
            self.message.emit(translate("MeasureTools", "select a point to delete it"))
            return False
        others = self.removal_text(name)
        if others:
            question = translate(
                "MeasureTools", "Delete point {name}? This also deletes {others}."
            ).format(name=name, others=others)
            if not self.prompts.confirm_delete(question):
                self.message.emit(translate("MeasureTools", "nothing deleted"))
                return False
        if not self._apply(commands.remove_point_with_dependents(name)):
            return False
        self.cancel()
        self.select_point(None)
        self.message.emit(
            translate("MeasureTools", "point {name} deleted (Undo brings it back)").format(
                name=name
            )
        )
        return True

    def rename_point(self, name: str | None = None, new: str | None = None) -> bool:
        """Rename point ``name`` (the selected one) to ``new`` (asked when None): one undo
        step; every measurement, reference, face and constraint follows."""
        name = name or self.selected_point
        points = self.controller.project.points
        if name is None or name not in points:
            self.message.emit(translate("MeasureTools", "select a point to rename it"))
            return False
        if new is None:
            new = self.prompts.new_name(
                translate("MeasureTools", "Name of point {name}:").format(name=name),
                name,
                set(points) - {name},
            )
        new = (new or "").strip()
        if not new or new == name:
            return False
        if new in points:
            self.message.emit(
                translate("MeasureTools", 'there is already a point "{name}"').format(name=new)
            )
            return False
        if not self._apply(commands.rename_point(name, new)):
            return False
        if self.selected_point == name:
            self.selected_point = new
        if self.placement_through is not None:  # the placement follows its point
            ids = through_names(self.placement_through)
            ids = tuple(new if q == name else q for q in ids)
            self.set_placement(self.placement_on, ids[0] if len(ids) == 1 else ids)
        self.pointSelected.emit(new)
        self._update()
        return True

    def point_menu(self, name: str, parent: QWidget | None = None) -> QMenu:
        """The context menu of point ``name`` on the canvas."""
        menu = QMenu(parent)
        menu.addSection(name)
        rename = menu.addAction(
            translate("MeasureTools", "Rename…"), lambda: self.rename_point(name)
        )
        rename.setShortcut(QKeySequence(Qt.Key.Key_F2))  # shown; the canvas handles the key
        menu.addAction(
            translate("MeasureTools", "Change constraint…"),
            lambda: self._edit_constraint(name),
        )
        menu.addAction(
            translate("MeasureTools", "Place new points on the plane through it"),
            lambda: self.set_placement("horizontal", name),
        )
        menu.addSeparator()
        delete = menu.addAction(
            translate("MeasureTools", "Delete…"), lambda: self.delete_point(name)
        )
        delete.setShortcut(QKeySequence(QKeySequence.StandardKey.Delete))
        return menu

    def _edit_constraint(self, name: str) -> None:
        self.select_point(name)
        self.constraintEditRequested.emit(name)
