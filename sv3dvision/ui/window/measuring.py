"""The docks of measuring (the table, the point constraint, the 3-D view beside the Faces
panel): made empty with the window, given their widgets with the first document and
pointed at each new one after.

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import QDockWidget, QLabel, QSplitter, QVBoxLayout, QWidget

from ...app.translate import translate
from .. import exports
from .references import attach_references


class MeasuringMixin:
    """The measuring tools, table, constraint editor and 3-D view of the document."""

    def _build_measure_docks(self) -> None:
        """The docks of issue 5, made now (empty) so the View menu lists them and a saved
        layout places them; their widgets arrive with the first document."""
        self.faces_panel = exports.FacesPanel()
        self.faces_panel.list.setContextMenuPolicy(Qt.CustomContextMenu)
        self.faces_panel.list.customContextMenuRequested.connect(self._faces_context_menu)
        self.view3d_holder = QWidget()
        QVBoxLayout(self.view3d_holder).setContentsMargins(0, 0, 0, 0)
        self.view3d_split = QSplitter(Qt.Horizontal)
        self.view3d_split.addWidget(self.view3d_holder)
        self.view3d_split.addWidget(self.faces_panel)
        self.view3d_split.setStretchFactor(0, 1)
        self.view3d_split.setStretchFactor(1, 0)
        self.view3d_split.setSizes([700, 230])
        for key, title, widget, area in (
            (
                "measurements",
                translate("MainWindow", "Measurements"),
                self._placeholder(translate("MainWindow", "Open a photo or a project to measure.")),
                Qt.BottomDockWidgetArea,
            ),
            (
                "view3d",
                translate("MainWindow", "3-D view"),
                self.view3d_split,
                Qt.BottomDockWidgetArea,
            ),
            (
                "constraint",
                translate("MainWindow", "Point constraint"),
                self._placeholder(translate("MainWindow", "Open a photo or a project.")),
                Qt.LeftDockWidgetArea,
            ),
        ):
            dock = QDockWidget(title, self)
            dock.setObjectName(f"dock_{key}")
            widget.setAutoFillBackground(True)
            dock.setWidget(widget)
            self.addDockWidget(area, dock)
            self.docks[key] = dock
        self.splitDockWidget(self.docks["measurements"], self.docks["view3d"], Qt.Horizontal)
        self.tabifyDockWidget(self.docks["evidence"], self.docks["constraint"])
        self._set_view3d_widget(
            self._placeholder(
                translate("MainWindow", "The 3-D view appears with the first solved document.")
            )
        )

    @staticmethod
    def _placeholder(text: str) -> QLabel:
        label = QLabel(text)
        label.setAlignment(Qt.AlignCenter)
        label.setWordWrap(True)
        label.setStyleSheet("color: #aaa; padding: 12px;")
        return label

    def _set_view3d_widget(self, widget: QWidget) -> None:
        lay = self.view3d_holder.layout()
        while lay.count():
            old = lay.takeAt(0).widget()
            if old is not None:
                old.setParent(None)
                old.deleteLater()
        lay.addWidget(widget)

    def _attach_measuring(self, image_file) -> None:
        """Point the issue-5 tools at the new controller (made on the first document)."""
        from ..measure_tools import ConstraintEditor, MeasureTools
        from ..measurement_table import MeasurementTable

        c = self.controller
        attach_references(self)  # the References dock and their drawing on the photo
        rgb = None if image_file is None else np.ascontiguousarray(image_file.bgr()[..., ::-1])
        if self.measure_tools is not None:
            self.measure_tools.set_controller(c)
            self.table.set_controller(c)
            if self.view3d is not None:
                self.view3d.set_controller(c, rgb)
            self._schedule_scene()
            return
        self.measure_tools = tools = MeasureTools(c, self.canvas, self, prompts=self.prompts)
        self.measure_toolbar = tools.toolbar(self)
        # the measuring tools beside the main toolbar, the placement ones on a row of their
        # own: all of them on one row are cut off at 1366 px
        self.addToolBar(tools.measurement_bar)
        self.addToolBarBreak()
        self.addToolBar(self.measure_toolbar)
        self.table = MeasurementTable(c)
        self.table.setAutoFillBackground(True)
        self.constraint_editor = ConstraintEditor(tools)
        self.constraint_editor.setAutoFillBackground(True)
        self._replace_dock_widget("measurements", self.table)
        self._replace_dock_widget("constraint", self.constraint_editor)
        if QGuiApplication.platformName() != "offscreen":
            from ..view3d import View3D

            self.view3d = View3D(c, rgb, after_solve=False)  # the faces step asks
            self.view3d.hold = self._interaction_busy
            self.view3d.faces = self.faces_panel.confirmed()
            self._set_view3d_widget(self.view3d)
        else:
            self._set_view3d_widget(
                self._placeholder(
                    translate(
                        "MainWindow",
                        "The 3-D view needs a display: it cannot render on Qt's offscreen "
                        "platform.",
                    )
                )
            )
        tools.liveValues.connect(self.table.set_live_values)
        tools.liveValues.connect(self.canvas.set_live_values)
        tools.message.connect(lambda text: self.statusBar().showMessage(text, 8000))
        self.table.measurementsSelected.connect(tools.set_highlighted)
        # the user names what was just made; a point's constraint is edited in its dock
        tools.measurementAdded.connect(self.table.propose_label)
        tools.constraintEditRequested.connect(self._edit_point_constraint)
        v = self.view3d
        if v is not None:
            tools.liveValues.connect(lambda values: v.set_live(values=values))
            tools.livePoints.connect(lambda points: v.set_live(points=points))
            self.table.measurementsSelected.connect(v.set_highlight)
            v.pointPicked.connect(tools.select_point)
            v.pointPicked.connect(self.table.select_measurements_using)
            v.pointPicked.connect(self.constraint_editor.set_point)
        self.faces_panel.changed.connect(self._faces_changed)
        self.faces_panel.record.connect(self._record_faces)
        # the Face tool: the first face drawn is recorded with the faces exported until then
        tools.ticked_faces = lambda: self._face_specs(self.faces_panel.confirmed())
        tools.face_ids = lambda: {f.id for f in self.faces_panel.faces}
        # one thing at a time on the canvas: a measuring tool ends line drawing, and back
        tools.toolChanged.connect(lambda t: t != "select" and self.act_draw.setChecked(False))
        if self._saved_state is not None:
            # the toolbar did not exist when the saved layout was restored
            self.restoreState(self._saved_state)

    def _edit_point_constraint(self, name: str) -> None:
        """ "Change constraint…" of a point: its dock, shown and raised, on that point."""
        self.constraint_editor.set_point(name)
        dock = self.docks["constraint"]
        dock.show()
        dock.raise_()
        self.constraint_editor.on.setFocus()

    def _replace_dock_widget(self, key: str, widget: QWidget) -> None:
        dock = self.docks[key]
        old = dock.widget()
        dock.setWidget(widget)
        if old is not None:
            old.deleteLater()

    def _interaction_busy(self) -> bool:
        """True while the 3-D scene must not be rebuilt: a drag on the canvas, or a solve
        in flight (its result, not each move, is what the 3-D view shows)."""
        dragging_point = self.measure_tools is not None and self.measure_tools.dragging
        return self.canvas.dragging or dragging_point or self.solver.busy
