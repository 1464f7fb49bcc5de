"""The window's actions, menus, toolbar and status bar, the signal wiring of its panels,
the view toggles and the settings it keeps (layout, recent files, last folder).

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`: it reads the window's
``canvas``, ``inspector``, ``geometry_panel``, ``geometry_item``, ``docks``,
``measure_tools``, ``settings`` and ``controller``.
"""

from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import QByteArray, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QLabel

from ...core.rays import floor_point
from .. import exports
from ..camera_profile_use import use_calibration

MAX_RECENT = 10


class ActionsMixin:
    """Actions, menus, status bar, wiring, view toggles, settings."""

    def _action(self, text, slot, shortcut=None, checkable=False, tip=None) -> QAction:
        a = QAction(text, self)
        if shortcut is not None:
            a.setShortcuts(shortcut if isinstance(shortcut, list) else [QKeySequence(shortcut)])
        a.setCheckable(checkable)
        if tip:
            a.setStatusTip(tip)
        (a.toggled if checkable else a.triggered).connect(slot)
        self.addAction(a)
        return a

    def _build_actions(self) -> None:
        A = self._action
        self.act_open = A("&Open…", self.open_dialog, QKeySequence.Open)
        self.act_save = A("&Save", self.save, QKeySequence.Save)
        self.act_save_as = A("Save &As…", self.save_as, QKeySequence("Ctrl+Shift+S"))
        self.act_quit = A("&Quit", self.close, QKeySequence.Quit)
        self.act_undo = A("&Undo", self.undo, QKeySequence("Ctrl+Z"))
        self.act_redo = A(
            "&Redo", self.redo, [QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")]
        )
        self.act_zoom_in = A(
            "Zoom &in",
            lambda: self.canvas.zoom_by(1.25),
            [QKeySequence.ZoomIn, QKeySequence("Ctrl+=")],
        )
        self.act_zoom_out = A("Zoom &out", lambda: self.canvas.zoom_by(0.8), QKeySequence.ZoomOut)
        # no plain "F": it is the floor-point tool's key (measure_tools.TOOLS)
        self.act_fit = A("&Fit to window", self.canvas.fit, QKeySequence("Ctrl+0"))
        self.act_1to1 = A("&Actual pixels (1:1)", self.canvas.zoom_1to1, QKeySequence("Ctrl+1"))
        self.act_loupe = A(
            "&Loupe",
            self._toggle_loupe,
            QKeySequence("M"),
            checkable=True,
            tip="A magnifier for sub-pixel placement",
        )
        self.act_draw = A(
            "&Draw line",
            self._set_draw_mode,
            QKeySequence("L"),
            checkable=True,
            tip="Drag on the photo to draw a new line of the chosen direction",
        )
        self.act_auto = A("&Auto-extract lines", self._auto_run_from_menu, QKeySequence("Ctrl+E"))
        self.act_geometry = A(
            "Show the &geometry", self._show_geometry, QKeySequence("Ctrl+G"), checkable=True
        )
        self.act_show_points = A(
            "Points and &measurements", lambda on: self._overlay("show_points", on), checkable=True
        )
        self.act_show_vps = A(
            "&Vanishing points", lambda on: self._overlay("show_vps", on), checkable=True
        )
        self.act_show_horizon = A(
            "&Horizon", lambda on: self._overlay("show_horizon", on), checkable=True
        )
        self.act_report = A(
            "&Report (PDF)…",
            self.report_dialog,
            QKeySequence("Ctrl+P"),
            tip="The court report: camera, references, measurements with σ",
        )
        self.export_actions = []
        for label, fmt, level, filt in exports.EXPORTS:
            a = A(label, lambda _=False, f=fmt, lv=level, fl=filt: self.export_dialog(f, lv, fl))
            self.export_actions.append(a)
        for a in (self.act_show_points, self.act_show_vps, self.act_show_horizon):
            a.setChecked(True)
        menu = self.menuBar().addMenu("&File")
        menu.addAction(self.act_open)
        self.recent_menu = menu.addMenu("Open &Recent")
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        menu.addSeparator()
        menu.addAction(self.act_save)
        menu.addAction(self.act_save_as)
        menu.addSeparator()
        self.export_menu = menu.addMenu("&Export")
        for a in self.export_actions:
            self.export_menu.addAction(a)
        menu.addAction(self.act_report)
        menu.addSeparator()
        menu.addAction(self.act_quit)
        menu = self.menuBar().addMenu("&Edit")
        menu.addAction(self.act_undo)
        menu.addAction(self.act_redo)
        menu = self.menuBar().addMenu("&View")
        for a in (self.act_zoom_in, self.act_zoom_out, self.act_fit, self.act_1to1, self.act_loupe):
            menu.addAction(a)
        menu.addSeparator()
        for a in (
            self.act_show_points,
            self.act_show_vps,
            self.act_show_horizon,
            self.act_geometry,
        ):
            menu.addAction(a)
        menu.addSeparator()
        for dock in self.docks.values():
            menu.addAction(dock.toggleViewAction())
        menu = self.menuBar().addMenu("&Lines")
        menu.addAction(self.act_draw)
        menu.addAction(self.act_auto)
        tb = self.addToolBar("Main")
        tb.setObjectName("toolbar_main")
        for a in (
            self.act_open,
            self.act_save,
            None,
            self.act_undo,
            self.act_redo,
            None,
            self.act_fit,
            self.act_1to1,
            self.act_loupe,
            None,
            self.act_draw,
            self.act_auto,
            self.act_geometry,
        ):
            tb.addSeparator() if a is None else tb.addAction(a)

    def _build_status_bar(self) -> None:
        self.pos_label = QLabel("")
        self.floor_label = QLabel("")
        self.zoom_label = QLabel("")
        self.solve_label = QLabel("")
        for w in (self.pos_label, self.floor_label, self.zoom_label, self.solve_label):
            self.statusBar().addPermanentWidget(w)

    def _connect(self) -> None:
        c = self.canvas
        c.line_clicked.connect(self._canvas_clicked)
        c.endpoint_dragged.connect(self._endpoint_dragged)
        c.drag_finished.connect(self._drag_finished)
        c.line_drawn.connect(self._line_drawn)
        c.cursor_moved.connect(self._cursor_moved)
        c.files_dropped.connect(lambda paths: self.open_path(paths[0]))
        c.zoom_changed.connect(lambda s: self.zoom_label.setText(f"zoom {100 * s:.0f} %"))
        i = self.inspector
        i.selection_changed.connect(self.canvas.select)
        i.reassign_requested.connect(self.reassign)
        i.outlier_requested.connect(self.mark_outliers)
        i.delete_requested.connect(self.delete_lines)
        i.draw_toggled.connect(self._inspector_draw)
        self.camera_panel.camera_change_requested.connect(self._camera_change)
        self.camera_panel.use_calibration_requested.connect(lambda: use_calibration(self))
        self.auto_panel.run_requested.connect(self.run_auto_extract)
        self.auto_panel.cancel_requested.connect(self.extractor.cancel)
        self.extractor.finished.connect(self._auto_finished)
        self.extractor.cancelled.connect(self.auto_panel.show_cancelled)
        self.geometry_panel.shown_changed.connect(self.act_geometry.setChecked)
        self.geometry_panel.step_changed.connect(self.geometry_item.set_step)
        self.docks["geometry"].visibilityChanged.connect(lambda v: v and self._update_sphere())

    def _restore_settings(self) -> None:
        geometry = self.settings.value("window/geometry")
        if isinstance(geometry, QByteArray) and not geometry.isEmpty():
            self.restoreGeometry(geometry)
        else:
            self.resize(1500, 920)
        state = self.settings.value("window/state")
        if isinstance(state, QByteArray) and not state.isEmpty():
            self._saved_state = state
            self.restoreState(state)

    def _save_settings(self) -> None:
        self.settings.setValue("window/geometry", self.saveGeometry())
        self.settings.setValue("window/state", self.saveState())
        self.settings.sync()

    def recent_files(self) -> list[str]:
        value = self.settings.value("recent", [])
        if isinstance(value, str):
            value = [value]
        return [str(v) for v in (value or [])]

    def _add_recent(self, path: Path) -> None:
        p = str(Path(path).resolve())
        recent = [p] + [r for r in self.recent_files() if r != p]
        self.settings.setValue("recent", recent[:MAX_RECENT])
        self.settings.setValue("last_folder", str(Path(p).parent))

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        recent = self.recent_files()
        for r in recent:
            a = self.recent_menu.addAction(r)
            a.setEnabled(os.path.exists(r))
            a.triggered.connect(lambda _=False, r=r: self.open_path(r))
        if not recent:
            self.recent_menu.addAction("(none)").setEnabled(False)

    def last_folder(self) -> str:
        return str(self.settings.value("last_folder", str(Path.home())))

    def _cursor_moved(self, u: float, v: float) -> None:
        self.pos_label.setText(f"u {u:.1f}  v {v:.1f} px")
        sol = self.controller.solution if self.controller else None
        X = floor_point(sol.camera if sol is not None else None, u, v)
        self.floor_label.setText("" if X is None else f"floor X {X[0]:.3f}  Y {X[1]:.3f} m")

    def _overlay(self, attribute: str, on: bool) -> None:
        self.canvas.show_annotations(**{attribute: on})

    def _toggle_loupe(self, on: bool) -> None:
        self.canvas.set_loupe_visible(on)

    def _set_draw_mode(self, on: bool) -> None:
        if on and self.measure_tools is not None and self.measure_tools.tool != "select":
            self.measure_tools.set_tool("select")
        self.canvas.draw_mode = on
        self.canvas.draw_axis = self.inspector.drawing_axis
        self.inspector.set_drawing(on)
        self.canvas.viewport().setCursor(Qt.CrossCursor if on else Qt.ArrowCursor)

    def _inspector_draw(self, on: bool, axis: str) -> None:
        self.canvas.draw_axis = axis
        if self.act_draw.isChecked() != on:
            self.act_draw.setChecked(on)

    def _show_geometry(self, on: bool) -> None:
        self.geometry_item.setVisible(on)
        self.geometry_panel.set_shown(on)
        # the construction needs the room the point labels take
        self.canvas.show_annotations(
            show_points=self.act_show_points.isChecked() and not on,
            show_vps=self.act_show_vps.isChecked() and not on,
        )
        if on:
            self.docks["geometry"].show()
            self.docks["geometry"].raise_()
            self.canvas.fit_rect(self.geometry_item.construction_rect(self.canvas.image_rect))
        else:
            self.canvas.fit()
