"""The main window: canvas in the middle, dockable panels round it, menus, status bar.

Every edit goes through the :class:`~sv3dvision.model.controller.Controller` as an
undoable command; the controller notifies the window (plain callbacks), the window asks the
:class:`~.background.BackgroundSolver` for a new solution and shows it when it arrives.
Lines marked as outliers leave the solve and are kept in ``project.outlier_lines`` (saved
with the project), so they stay visible in grey and can be given a direction again.

The measuring tools, the measurement table, the constraint editor and the 3-D view
(issue 5) follow the controller of the open document; File > Export and File > Report
(issue 6) write what ``sv3dvision export`` / ``sv3dvision report`` write.
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
from PySide6.QtCore import QByteArray, QSettings, Qt, QTimer
from PySide6.QtGui import QAction, QGuiApplication, QImage, QKeySequence
from PySide6.QtWidgets import (QApplication, QDockWidget, QFileDialog, QLabel, QMainWindow,
                               QMessageBox, QSplitter, QVBoxLayout, QWidget)

from ..core import AXES
from ..core.frames import undistort_pixels
from ..io.image import ImageError
from ..io.project import ProjectError, load_project, new_project, save_project
from ..model import commands
from ..model import line_edits
from ..model.autolines import missing_axes
from ..model.commands import ModelError
from ..model.project import camera_prior
from ..resources import ResourceError
from .auto_extract import AutoExtractor, AutoExtractPanel
from .background import BackgroundSolver
from .camera_panel import CameraPanel
from .canvas import OUTLIER, ImageCanvas
from .evidence_panel import EvidencePanel
from . import exports
from .geometry_view import GeometryItem, GeometryPanel
from .inspector import LineInspector

APP_NAME = "sv3dvision"
MAX_RECENT = 10
IMAGE_FILTER = "Photos (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp)"
PROJECT_FILTER = "Projects (*.json)"


def qimage_from_bgr(bgr: np.ndarray) -> QImage:
    """A QImage owning a copy of an (H, W, 3) uint8 BGR array."""
    h, w = bgr.shape[:2]
    bgr = np.ascontiguousarray(bgr)
    return QImage(bgr.data, w, h, 3 * w, QImage.Format_BGR888).copy()


def floor_point(camera, u: float, v: float) -> np.ndarray | None:
    """World point (m) on the floor Z = 0 seen at distorted pixel (u, v), or None when the
    camera position is unknown or the ray does not reach the floor (above the horizon)."""
    if camera is None or camera.C is None:
        return None
    und = undistort_pixels(np.array([[u, v]], float), camera.f, camera.cx, camera.cy,
                           camera.k1, camera.k2)[0]
    ray = camera.R.T @ np.linalg.solve(camera.K, np.array([und[0], und[1], 1.0]))
    C = np.asarray(camera.C, float)
    if abs(ray[2]) < 1e-12:
        return None
    t = -C[2] / ray[2]
    if not (t > 0 and math.isfinite(t)):
        return None
    return C + t * ray


class MainWindow(QMainWindow):
    """sv3dvision's window. ``settings`` defaults to the user's QSettings (tests pass one)."""

    def __init__(self, settings: QSettings | None = None, *, auto_extract_on_open: bool = True):
        super().__init__()
        self.settings = settings if settings is not None else QSettings(APP_NAME, APP_NAME)
        self.auto_extract_on_open = auto_extract_on_open
        self.controller = None  # model.controller.Controller once a file is open
        self._unsubscribe = None
        self.project_path: Path | None = None
        self.image_file = None
        self.load_warnings: list = []
        self._line_cache: dict = {}
        # issue 5: made on the first document (they need a controller), then re-pointed
        self.measure_tools = None
        self.table = None
        self.constraint_editor = None
        self.view3d = None
        self._export_job = None
        self.report_fields = ("", "", "")
        # tests and headless runs replace these: a path (or None = cancelled)
        self.ask_save_path = self._save_path_dialog
        self.ask_report_fields = self._report_fields_dialog
        self.ask = self._ask_dialog  # tests replace it: returns "save", "discard" or "cancel"
        self.show_error = self._error_dialog  # headless runs replace it (no modal dialog)
        # before replacing existing files: the list of paths -> True to replace (tests fake it)
        self.confirm_replace = lambda paths: exports.confirm_replace_dialog(self, paths)
        self.setWindowTitle(APP_NAME)
        self.resize(1500, 920)  # before the docks: a tab bar laid out at 640x480 lingers
        self.setAcceptDrops(True)
        self.setDockOptions(QMainWindow.AllowTabbedDocks | QMainWindow.AllowNestedDocks)

        self.canvas = ImageCanvas()
        self.geometry_item = GeometryItem()
        self.canvas.scene().addItem(self.geometry_item)
        self.banner = QLabel()
        self.banner.setWordWrap(True)
        self.banner.setStyleSheet("background: #7a2a1a; color: white; padding: 6px;")
        self.banner.hide()
        self.hint = QLabel("Open a photo or a project (Ctrl+O), or drop a file here.")
        self.hint.setAlignment(Qt.AlignCenter)
        self.hint.setStyleSheet("color: #bbb; font-size: 15px; background: #2d2d30;")
        central = QWidget()
        lay = QVBoxLayout(central)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(0)
        lay.addWidget(self.banner)
        lay.addWidget(self.hint, 1)
        lay.addWidget(self.canvas, 1)
        self.canvas.hide()
        self.setCentralWidget(central)

        self.inspector = LineInspector()
        self.camera_panel = CameraPanel()
        self.auto_panel = AutoExtractPanel()
        self.geometry_panel = GeometryPanel()
        self.evidence = EvidencePanel()
        self.docks = {}
        for key, title, widget, area in (
                ("lines", "Vanishing lines", self.inspector, Qt.RightDockWidgetArea),
                ("auto", "Auto-extract", self.auto_panel, Qt.RightDockWidgetArea),
                ("geometry", "Geometry", self.geometry_panel, Qt.RightDockWidgetArea),
                ("camera", "Camera", self.camera_panel, Qt.LeftDockWidgetArea),
                ("evidence", "Evidence", self.evidence, Qt.LeftDockWidgetArea)):
            dock = QDockWidget(title, self)
            dock.setObjectName(f"dock_{key}")  # saveState needs names
            # opaque: Qt's dock layout can leave a stale tab bar behind a transparent panel
            widget.setAutoFillBackground(True)
            dock.setWidget(widget)
            self.addDockWidget(area, dock)
            self.docks[key] = dock
        self.tabifyDockWidget(self.docks["lines"], self.docks["auto"])
        self.tabifyDockWidget(self.docks["auto"], self.docks["geometry"])
        self.tabifyDockWidget(self.docks["camera"], self.docks["evidence"])
        self._build_measure_docks()
        self.docks["lines"].raise_()
        self.docks["camera"].raise_()
        self._docks_sized = False

        self.solver = BackgroundSolver(self)
        self.solver.busy_changed.connect(self._solver_busy)
        self.extractor = AutoExtractor(self)
        self.auto_panel.follow(self.extractor)  # the determinate progress bar of the stages
        # proposed faces follow accepted solves, merged, never each move of a drag
        self._scene_timer = QTimer(self)
        self._scene_timer.setSingleShot(True)
        self._scene_timer.setInterval(150)
        self._scene_timer.timeout.connect(self._scene_idle)
        self._saved_state = None
        self._build_actions()
        self._build_status_bar()
        self._connect()
        self._restore_settings()
        self._update_title()
        self._update_actions()

    # --- construction --------------------------------------------------------------------
        # autosave, crash recovery and the locate-a-moved-photo prompt (issue 7)
        from .recovery import SessionGuard
        self.guard = SessionGuard(self)
        if QGuiApplication.platformName() == "offscreen":  # nobody to answer a dialog
            self.guard.ask_locate = lambda missing: False
            self.guard.ask_recovery = lambda rec: "later"

    def _build_measure_docks(self) -> None:
        """The docks of issue 5, made now (empty) so the View menu lists them and a saved
        layout places them; their widgets arrive with the first document."""
        self.faces_panel = exports.FacesPanel()
        self.view3d_holder = QWidget()
        QVBoxLayout(self.view3d_holder).setContentsMargins(0, 0, 0, 0)
        self.view3d_split = QSplitter(Qt.Horizontal)
        self.view3d_split.addWidget(self.view3d_holder)
        self.view3d_split.addWidget(self.faces_panel)
        self.view3d_split.setStretchFactor(0, 1)
        self.view3d_split.setStretchFactor(1, 0)
        self.view3d_split.setSizes([700, 230])
        for key, title, widget, area in (
                ("measurements", "Measurements", self._placeholder("Open a photo or a project to measure."),
                 Qt.BottomDockWidgetArea),
                ("view3d", "3-D view", self.view3d_split, Qt.BottomDockWidgetArea),
                ("constraint", "Point constraint", self._placeholder("Open a photo or a project."),
                 Qt.LeftDockWidgetArea)):
            dock = QDockWidget(title, self)
            dock.setObjectName(f"dock_{key}")
            widget.setAutoFillBackground(True)
            dock.setWidget(widget)
            self.addDockWidget(area, dock)
            self.docks[key] = dock
        self.splitDockWidget(self.docks["measurements"], self.docks["view3d"], Qt.Horizontal)
        self.tabifyDockWidget(self.docks["evidence"], self.docks["constraint"])
        self._set_view3d_widget(self._placeholder("The 3-D view appears with the first solved document."))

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
        from .measure_tools import ConstraintEditor, MeasureTools
        from .measurement_table import MeasurementTable
        c = self.controller
        rgb = None if image_file is None else np.ascontiguousarray(image_file.bgr()[..., ::-1])
        if self.measure_tools is not None:
            self.measure_tools.set_controller(c)
            self.measure_tools.sigma_box.setValue(c.project.point_sigma_px)
            self.table.set_controller(c)
            if self.view3d is not None:
                self.view3d.set_controller(c, rgb)
            self._schedule_scene()
            return
        self.measure_tools = tools = MeasureTools(c, self.canvas, self)
        self.measure_toolbar = tools.toolbar(self)
        self.addToolBarBreak()  # a row of its own: beside the main toolbar its tools are cut off
        self.addToolBar(self.measure_toolbar)
        self.table = MeasurementTable(c)
        self.table.setAutoFillBackground(True)
        self.constraint_editor = ConstraintEditor(tools)
        self.constraint_editor.setAutoFillBackground(True)
        self._replace_dock_widget("measurements", self.table)
        self._replace_dock_widget("constraint", self.constraint_editor)
        if QGuiApplication.platformName() != "offscreen":
            from .view3d import View3D
            self.view3d = View3D(c, rgb)
            self.view3d.hold = self._interaction_busy
            self.view3d.faces = self.faces_panel.confirmed()
            self._set_view3d_widget(self.view3d)
        else:
            self._set_view3d_widget(self._placeholder(
                "The 3-D view needs a display: it cannot render on Qt's offscreen platform."))
        tools.liveValues.connect(self.table.model.set_live_values)
        tools.liveValues.connect(self.canvas.set_live_values)
        tools.message.connect(lambda text: self.statusBar().showMessage(text, 8000))
        self.table.measurementsSelected.connect(tools.set_highlighted)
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

    def _replace_dock_widget(self, key: str, widget: QWidget) -> None:
        dock = self.docks[key]
        old = dock.widget()
        dock.setWidget(widget)
        if old is not None:
            old.deleteLater()

    def _interaction_busy(self) -> bool:
        """True while the 3-D scene must not be rebuilt: a drag on the canvas, or a solve
        in flight (its result, not each move, is what the 3-D view shows)."""
        dragging_point = self.measure_tools is not None and self.measure_tools._drag is not None
        return self.canvas._drag is not None or dragging_point or self.solver.busy

    def _schedule_scene(self) -> None:
        self._scene_timer.start()

    def _scene_idle(self) -> None:
        """After an accepted solve (merged over a burst): the proposed faces, then the 3-D
        view (which waits the same way on its own timer)."""
        if self._interaction_busy():
            self._scene_timer.start()
            return
        proposals, why = self._proposed_faces()
        self.faces_panel.set_faces(proposals, why, recorded=self._recorded_faces(proposals))

    def _recorded_faces(self, proposals: list | None = None) -> list:
        """The project's own faces as core Faces (empty without a metric solution);
        ``proposals``: today's, when already computed."""
        c = self.controller
        sol = c.solution if c is not None else None
        if sol is None or not sol.ok or not c.project.faces:
            return []
        from ..io.export_scene import project_faces
        return project_faces(c.project, sol, proposals)

    def _face_specs(self, faces: list) -> list:
        """FaceSpecs recording core Faces of the Faces panel: a recorded face as it is, a
        polygon of points as its points, the floor or a wall as a proposal kept by its id."""
        from ..model.project import FaceSpec
        old = {f.id: f for f in self.controller.project.faces}
        return [old.get(f.id) or (FaceSpec(f.id, tuple(f.points)) if f.points
                                  else FaceSpec(f.id, (), proposal=True)) for f in faces]

    def _record_faces(self, faces: list) -> None:
        """Record the faces the user ticked in the project (one undoable edit)."""
        from ..model.commands import ModelError, confirm_faces
        c = self.controller
        specs = self._face_specs(faces)
        label = "Confirm faces" if specs else "Clear recorded faces"
        try:
            c.apply(confirm_faces(specs, label))
        except ModelError as err:
            self.show_error(f"Cannot record the faces: {err}")
        self._schedule_scene()

    def _proposed_faces(self) -> tuple[list, str]:
        c = self.controller
        sol = c.solution if c is not None else None
        if sol is None or not sol.ok:
            return [], "no solution yet" if sol is None else "the project does not solve"
        if sol.camera is None or sol.camera.C is None:
            return [], "no camera position yet: add a reference distance"
        from ..core.problems import GeometryError
        from ..io.export_scene import default_faces
        try:
            return default_faces(c.project, sol), ""
        except (GeometryError, ValueError, np.linalg.LinAlgError) as err:
            return [], f"no face can be proposed: {err}"

    def _faces_changed(self) -> None:
        if self.view3d is not None:
            self.view3d.faces = self.faces_panel.confirmed()
            self.view3d.request_rebuild()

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
        self.act_redo = A("&Redo", self.redo, [QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")])
        self.act_zoom_in = A("Zoom &in", lambda: self.canvas.zoom_by(1.25), [QKeySequence.ZoomIn, QKeySequence("Ctrl+=")])
        self.act_zoom_out = A("Zoom &out", lambda: self.canvas.zoom_by(0.8), QKeySequence.ZoomOut)
        # no plain "F": it is the floor-point tool's key (measure_tools.TOOLS)
        self.act_fit = A("&Fit to window", self.canvas.fit, QKeySequence("Ctrl+0"))
        self.act_1to1 = A("&Actual pixels (1:1)", self.canvas.zoom_1to1, QKeySequence("Ctrl+1"))
        self.act_loupe = A("&Loupe", self._toggle_loupe, QKeySequence("M"), checkable=True,
                           tip="A magnifier for sub-pixel placement")
        self.act_draw = A("&Draw line", self._set_draw_mode, QKeySequence("L"), checkable=True,
                          tip="Drag on the photo to draw a new line of the chosen direction")
        self.act_auto = A("&Auto-extract lines", self._auto_run_from_menu, QKeySequence("Ctrl+E"))
        self.act_geometry = A("Show the &geometry", self._show_geometry, QKeySequence("Ctrl+G"), checkable=True)
        self.act_show_points = A("Points and &measurements", lambda on: self._overlay("show_points", on), checkable=True)
        self.act_show_vps = A("&Vanishing points", lambda on: self._overlay("show_vps", on), checkable=True)
        self.act_show_horizon = A("&Horizon", lambda on: self._overlay("show_horizon", on), checkable=True)
        self.act_report = A("&Report (PDF)…", self.report_dialog, QKeySequence("Ctrl+P"),
                            tip="The court report: camera, references, measurements with σ")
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
        for a in (self.act_show_points, self.act_show_vps, self.act_show_horizon, self.act_geometry):
            menu.addAction(a)
        menu.addSeparator()
        for dock in self.docks.values():
            menu.addAction(dock.toggleViewAction())
        menu = self.menuBar().addMenu("&Lines")
        menu.addAction(self.act_draw)
        menu.addAction(self.act_auto)
        tb = self.addToolBar("Main")
        tb.setObjectName("toolbar_main")
        for a in (self.act_open, self.act_save, None, self.act_undo, self.act_redo, None,
                  self.act_fit, self.act_1to1, self.act_loupe, None, self.act_draw, self.act_auto,
                  self.act_geometry):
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
        self.auto_panel.run_requested.connect(self.run_auto_extract)
        self.auto_panel.cancel_requested.connect(self.extractor.cancel)
        self.extractor.finished.connect(self._auto_finished)
        self.extractor.cancelled.connect(self.auto_panel.show_cancelled)
        self.geometry_panel.shown_changed.connect(self.act_geometry.setChecked)
        self.geometry_panel.step_changed.connect(self.geometry_item.set_step)
        self.docks["geometry"].visibilityChanged.connect(lambda v: v and self._update_sphere())

    # --- settings ------------------------------------------------------------------------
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

    # --- files ---------------------------------------------------------------------------
    def open_dialog(self) -> None:
        path, _ = QFileDialog.getOpenFileName(self, "Open a photo or a project", self.last_folder(),
                                              f"{IMAGE_FILTER};;{PROJECT_FILTER};;All files (*)")
        if path:
            self.open_path(path)

    def open_path(self, path) -> bool:
        """Open a project (.json) or a photo. Asks before discarding unsaved changes."""
        path = Path(path)
        if not self.maybe_discard():
            return False
        image_file, warnings = None, []
        try:
            if path.suffix.lower() == ".json":
                loaded = load_project(path)
                project, image_file, warnings = loaded.project, loaded.image, list(loaded.warnings)
                project_path = path.resolve()
            else:
                project, image_file = new_project(path)
                project_path = None
        except (ProjectError, ImageError, ResourceError, OSError) as err:
            self.show_error(f"Cannot open {path.name}: {err}")
            return False
        self._set_document(project, image_file, project_path, warnings)
        self._add_recent(path)
        self.guard.document_opened()  # a missing photo: ask to locate it (SHA-256 checked)
        if (self.auto_extract_on_open and image_file is not None and missing_axes(project)):
            self.run_auto_extract(self.auto_panel.params(), missing_axes(project))
        return True

    def _set_document(self, project, image_file, project_path, warnings) -> None:
        # imported here, not at start-up: the solver pulls in scipy.stats (~0.7 s), which
        # need not delay the window from appearing
        from ..model.controller import Controller
        if self._unsubscribe is not None:
            self._unsubscribe()
        self.extractor.cancel()
        self.controller = Controller(project, auto_solve=False)
        self._unsubscribe = self.controller.subscribe(self._on_change)
        self.project_path = project_path
        self.image_file = image_file
        self.load_warnings = warnings
        self._line_cache = {}
        self.canvas.set_image(qimage_from_bgr(image_file.bgr()) if image_file is not None else None)
        self.hint.setVisible(image_file is None)
        self.canvas.setVisible(image_file is not None)
        if image_file is None:
            self.hint.setText("The photo of this project cannot be shown (see the warning above).")
        self.banner.setText("\n".join("⚠ " + w.message for w in warnings))
        self.banner.setVisible(bool(warnings))
        self.evidence.show_image(image_file, project_path, warnings)
        self.camera_panel.set_exif(image_file.exif if image_file else None, project.image.width or 0)
        self._refresh_lines()
        self._refresh_solution()
        self._attach_measuring(image_file)
        self.solver.set_controller(self.controller)
        self._update_title()
        self._update_actions()

    def set_image_file(self, image_file) -> None:
        """Show a photo located after the project was opened (the re-link is already an
        undoable edit of the project; this only puts the pixels on screen)."""
        self.image_file = image_file
        self.load_warnings = [w for w in self.load_warnings if w.code != "image_missing"]
        self.canvas.set_image(qimage_from_bgr(image_file.bgr()))
        self.hint.setVisible(False)
        self.canvas.setVisible(True)
        self.banner.setText("\n".join("⚠ " + w.message for w in self.load_warnings))
        self.banner.setVisible(bool(self.load_warnings))
        self.evidence.show_image(image_file, self.project_path, self.load_warnings)
        self._line_cache = {}
        self._refresh_lines()
        self._refresh_solution()
        self._attach_measuring(image_file)

    @property
    def session_outliers(self) -> list[tuple]:
        """The outlier lines of the open project (saved with it)."""
        return self.controller.project.outlier_lines if self.controller is not None else []

    def save(self) -> bool:
        if self.controller is None:
            return False
        if self.project_path is None:
            return self.save_as()
        return self.save_to(self.project_path)

    def save_as(self) -> bool:
        if self.controller is None:
            return False
        image = Path(self.controller.project.image.path)
        suggestion = (self.project_path or image.with_name(image.stem + ".project.json"))
        # the replacement is confirmed below, naming the file (also when ".json" was added)
        path, _ = QFileDialog.getSaveFileName(self, "Save the project", str(suggestion),
                                              PROJECT_FILTER,
                                              options=QFileDialog.DontConfirmOverwrite)
        if not path:
            return False
        if not path.lower().endswith(".json"):
            path += ".json"
        own = (self.project_path is not None
               and Path(path).resolve() == Path(self.project_path).resolve())
        if not own and exports.existing_files([path]) and not self.confirm_replace([Path(path)]):
            return False
        return self.save_to(Path(path))

    def save_to(self, path: Path) -> bool:
        """Write the project atomically to ``path`` (never over the photo)."""
        path = Path(path)
        image = Path(self.controller.project.image.path)
        if image.exists() and path.exists() and path.resolve() == image.resolve():
            self.show_error("Refusing to write the project over the photo.")
            return False
        try:
            save_project(self.controller.project, path)
        except (OSError, ValueError, ProjectError) as err:
            self.show_error(f"Cannot save {path}: {err}")
            return False
        self.project_path = path.resolve()
        self.controller.mark_saved()
        self.evidence.show_image(self.image_file, self.project_path, self.load_warnings)
        self._add_recent(path)
        self._update_title()
        self.statusBar().showMessage(f"Saved {path}", 4000)
        return True

    def _error_dialog(self, message: str) -> None:
        QMessageBox.critical(self, APP_NAME, message)

    def _ask_dialog(self) -> str:
        box = QMessageBox(QMessageBox.Warning, APP_NAME, "The project has unsaved changes.",
                          QMessageBox.Save | QMessageBox.Discard | QMessageBox.Cancel, self)
        box.setInformativeText("Save them before closing it?")
        answer = box.exec()
        return {QMessageBox.Save: "save", QMessageBox.Discard: "discard"}.get(answer, "cancel")

    def maybe_discard(self) -> bool:
        """True when the current project may be closed (saved, discarded or clean)."""
        if self.controller is None or not self.controller.dirty:
            return True
        answer = self.ask()
        if answer == "save":
            return self.save()
        return answer == "discard"

    def closeEvent(self, event) -> None:
        if not self.maybe_discard():
            event.ignore()
            return
        self._save_settings()
        self.shutdown()
        event.accept()

    def shutdown(self) -> None:
        """Stop the worker threads (the window is closing)."""
        self.guard.close()  # a normal exit: no recovery offered next time
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
        self.extractor.shutdown()
        self.solver.shutdown()
        self._scene_timer.stop()
        if self.measure_tools is not None:
            # a Python event filter still installed, or a Python-made item still in the
            # scene, while Qt tears the canvas down crashes the interpreter
            tools = self.measure_tools
            self.canvas.viewport().removeEventFilter(tools)
            self.canvas.removeEventFilter(tools)
            if tools.overlay.scene() is not None:
                tools.overlay.scene().removeItem(tools.overlay)
            tools._unsubscribe()
            self.table.model.detach()
            if self.view3d is not None:
                self.view3d._timer.stop()
                self.view3d._unsubscribe()
        if self._export_job is not None:
            self._export_job.wait(60.0)  # a half-written export must finish (atomic writes)

    def showEvent(self, event) -> None:
        super().showEvent(event)
        if not self._docks_sized and self.settings.value("window/state") is None:
            # first start: panels wide enough for their numbers, the rest to the photo
            self.resizeDocks([self.docks["camera"], self.docks["lines"]], [340, 380], Qt.Horizontal)
            # the table's numbers need the width more than the 3-D view does
            w = max(600, self.width())
            self.resizeDocks([self.docks["measurements"], self.docks["view3d"]],
                             [int(0.5 * w), int(0.5 * w)], Qt.Horizontal)
            self.resizeDocks([self.docks["measurements"]], [250], Qt.Vertical)
            self.view3d_split.setSizes([int(0.36 * w), int(0.14 * w)])
        self._docks_sized = True

    def dragEnterEvent(self, event) -> None:
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        paths = [u.toLocalFile() for u in event.mimeData().urls() if u.isLocalFile()]
        if paths:
            self.open_path(paths[0])

    # --- model notifications -------------------------------------------------------------
    def _on_change(self, controller, change) -> None:
        if change.kind in ("project", "edit", "undo", "redo"):
            self._refresh_lines()
            self.canvas.set_solution(controller.solution, controller.project)
            self.solver.request()
            self._update_actions()
            if change.kind in ("undo", "redo"):
                self.statusBar().showMessage(f"{change.kind.capitalize()}: {change.label}", 3000)
        elif change.kind == "solved":
            self._refresh_solution()
            self._schedule_scene()
        self._update_title()

    def current_lines(self) -> dict[str, list]:
        p = self.controller.project
        return {a: list(p.vanishing_lines.get(a, [])) for a in AXES}

    def line_arrays(self) -> dict[str, np.ndarray]:
        """(N, 4) array of the lines of each axis; converted again only when they changed
        (comparing tuples is ~20x cheaper than converting 700 of them on every mouse move)."""
        out = {}
        for a, segs in self.current_lines().items():
            cached = self._line_cache.get(a)
            if cached is None or cached[0] != segs:
                cached = (segs, np.asarray(segs, float).reshape(-1, 4))
                self._line_cache[a] = cached
            out[a] = cached[1]
        return out

    def shown_outliers(self) -> list[tuple]:
        """Session outliers not back in the project (an undo may have restored them)."""
        if not self.session_outliers:
            return []
        present = {tuple(s) for segs in self.current_lines().values() for s in segs}
        seen, out = set(), []
        for s in self.session_outliers:
            if s not in present and s not in seen:
                seen.add(s)
                out.append(s)
        return out

    def _rejected(self) -> tuple[dict, dict]:
        """Residuals and rejected flags per axis from the current solution (when they match
        the lines shown)."""
        sol = self.controller.solution if self.controller else None
        residuals, rejected = {}, {}
        if sol is not None:
            lines = self.controller.project.vanishing_lines
            for a, vp in sol.vanishing_points.items():
                if len(vp.residuals_px) == len(lines.get(a, ())):
                    residuals[a] = np.asarray(vp.residuals_px, float)
                    rejected[a] = ~np.asarray(vp.inliers, bool)
        return residuals, rejected

    def _refresh_lines(self) -> None:
        if self.controller is None:
            return
        lines = self.line_arrays()
        outliers = self.shown_outliers()
        residuals, rejected = self._rejected()
        self.canvas.set_lines(lines, outliers, rejected)
        group_lines = dict(lines)
        group_lines[OUTLIER] = outliers
        self.inspector.model.set_lines(group_lines)
        self.inspector.model.set_residuals(residuals, rejected)
        if self.inspector.selected_refs() != sorted(self.canvas.selected):
            self.inspector.select(self.canvas.selected)

    def _refresh_solution(self) -> None:
        c = self.controller
        if c is None:
            return
        sol = c.solution
        residuals, rejected = self._rejected()
        self.canvas.set_lines(self.line_arrays(), self.shown_outliers(), rejected)
        self.inspector.model.set_residuals(residuals, rejected)
        self.canvas.set_solution(sol, c.project)
        self.camera_panel.update_from(c.project, sol, c.input_problems)
        self.geometry_item.set_content(sol, self.current_lines(), self.canvas.image_rect)
        self.geometry_panel.set_caption(sol)
        if self.docks["geometry"].isVisible():
            self._update_sphere()

    def _update_sphere(self) -> None:
        c = self.controller
        if c is None:
            return
        img = c.project.image
        self.geometry_panel.sphere.set_content(c.solution, self.current_lines(), self.shown_outliers(),
                                               img.width or 0, img.height or 0)

    def _update_title(self) -> None:
        if self.controller is None:
            self.setWindowTitle(APP_NAME)
            self.setWindowModified(False)
            return
        name = self.project_path.name if self.project_path else Path(self.controller.project.image.path).name
        self.setWindowTitle(f"{name}[*] — {APP_NAME}")
        self.setWindowModified(self.controller.dirty)

    def _update_actions(self) -> None:
        c = self.controller
        has = c is not None
        for a in (self.act_save, self.act_save_as, self.act_auto, self.act_draw, self.act_report,
                  *self.export_actions):
            a.setEnabled(has)
        self.act_undo.setEnabled(has and c.stack.can_undo())
        self.act_redo.setEnabled(has and c.stack.can_redo())
        # the label goes in the tooltip: a toolbar button must not change width with it
        self.act_undo.setToolTip(f"Undo {c.stack.undo_label()} (Ctrl+Z)" if has and c.stack.can_undo() else "Undo")
        self.act_redo.setToolTip(f"Redo {c.stack.redo_label()} (Ctrl+Shift+Z)" if has and c.stack.can_redo() else "Redo")

    def _solver_busy(self, busy: bool) -> None:
        if busy:
            self.solve_label.setText("solving…")
        else:
            d = self.solver.last_duration_s
            self.solve_label.setText(f"solved in {1000 * d:.0f} ms" if d is not None else "")

    # --- edits ---------------------------------------------------------------------------
    def apply(self, command) -> bool:
        """Push ``command``; a refused edit is shown in the status bar, nothing changes."""
        if self.controller is None:
            return False
        try:
            self.controller.apply(command)
        except ModelError as err:
            self.statusBar().showMessage(f"Not done: {err}", 6000)
            return False
        return True

    def undo(self) -> None:
        if self.controller is not None:
            self.controller.undo()

    def redo(self) -> None:
        if self.controller is not None:
            self.controller.redo()

    def _split(self, refs):
        in_project = [(g, i) for g, i in refs if g in AXES]
        outliers = [self.canvas.segment(g, i) for g, i in refs if g == OUTLIER]
        return in_project, [tuple(float(x) for x in s) for s in outliers]

    def reassign(self, refs, axis: str) -> None:
        in_project, outliers = self._split(refs)
        n_before = len(self.controller.project.vanishing_lines.get(axis, []))
        moving = [r for r in in_project if r[0] != axis]
        if moving:
            self.apply(line_edits.reassign_lines(moving, axis))
        if outliers:
            self.apply(line_edits.use_outliers(axis, outliers, f"Use {len(outliers)} outlier line(s) as {axis}"))
        n_after = len(self.controller.project.vanishing_lines.get(axis, []))
        keep = [r for r in in_project if r[0] == axis]
        self.select(keep + [(axis, i) for i in range(n_before, n_after)])

    def mark_outliers(self, refs) -> None:
        in_project, _ = self._split(refs)
        if not in_project:
            return
        n = len(in_project)
        self.apply(line_edits.mark_outliers(in_project, f"Mark {n} line{'s' if n > 1 else ''} as outlier"))
        self.select([])

    def delete_lines(self, refs) -> None:
        in_project, outliers = self._split(refs)
        edits = []
        if outliers:
            edits.append(line_edits.forget_outliers(outliers))
        if in_project:
            edits.append(line_edits.remove_lines(in_project))
        if len(edits) == 1:
            self.apply(edits[0])
        elif edits:
            self.apply(commands.compound(f"Delete {len(in_project) + len(outliers)} lines", edits))
        self.select([])

    def select(self, refs) -> None:
        self.canvas.select(refs)
        self.inspector.select(self.canvas.selected)

    def _canvas_clicked(self, group: str, index: int) -> None:
        self.select([(group, index)] if group else [])

    def _endpoint_dragged(self, axis, index, segment, gesture) -> None:
        self.apply(commands.move_line(axis, index, segment, gesture=gesture))

    def _drag_finished(self) -> None:
        if self.controller is not None:
            self.controller.end_gesture()

    def _line_drawn(self, axis: str, segment) -> None:
        if self.apply(commands.add_line(axis, segment)):
            self.select([(axis, len(self.controller.project.vanishing_lines[axis]) - 1)])

    def _camera_change(self, changes: dict) -> None:
        self.apply(commands.set_camera(**changes))

    def _cursor_moved(self, u: float, v: float) -> None:
        self.pos_label.setText(f"u {u:.1f}  v {v:.1f} px")
        sol = self.controller.solution if self.controller else None
        X = floor_point(sol.camera if sol is not None else None, u, v)
        self.floor_label.setText("" if X is None else f"floor X {X[0]:.3f}  Y {X[1]:.3f} m")

    def _overlay(self, attribute: str, on: bool) -> None:
        setattr(self.canvas.annotations, attribute, on)
        self.canvas.annotations.update_all()

    def _toggle_loupe(self, on: bool) -> None:
        self.canvas.loupe.setVisible(on)

    def _set_draw_mode(self, on: bool) -> None:
        if on and self.measure_tools is not None and self.measure_tools.tool != "select":
            self.measure_tools.set_tool("select")
        self.canvas.draw_mode = on
        self.canvas.draw_axis = self.inspector.draw_axis.currentText()
        self.inspector.draw_button.blockSignals(True)
        self.inspector.draw_button.setChecked(on)
        self.inspector.draw_button.blockSignals(False)
        self.canvas.viewport().setCursor(Qt.CrossCursor if on else Qt.ArrowCursor)

    def _inspector_draw(self, on: bool, axis: str) -> None:
        self.canvas.draw_axis = axis
        if self.act_draw.isChecked() != on:
            self.act_draw.setChecked(on)

    def _show_geometry(self, on: bool) -> None:
        self.geometry_item.setVisible(on)
        self.geometry_panel.show_box.blockSignals(True)
        self.geometry_panel.show_box.setChecked(on)
        self.geometry_panel.show_box.blockSignals(False)
        # the construction needs the room the point labels take
        self.canvas.annotations.show_points = self.act_show_points.isChecked() and not on
        self.canvas.annotations.show_vps = self.act_show_vps.isChecked() and not on
        self.canvas.annotations.update_all()
        if on:
            self.docks["geometry"].show()
            self.docks["geometry"].raise_()
            self.canvas.fit_rect(self.geometry_item.construction_rect(self.canvas.image_rect))
        else:
            self.canvas.fit()

    # --- automatic lines -----------------------------------------------------------------
    def _auto_run_from_menu(self) -> None:
        self.docks["auto"].show()
        self.docks["auto"].raise_()
        self.auto_panel._run()

    def run_auto_extract(self, params, axes) -> None:
        if self.controller is None or self.image_file is None:
            return
        self._auto_axes = list(axes)
        self.auto_panel.set_running(True)
        self.extractor.start(self.image_file, camera_prior(self.controller.project), params)

    def _auto_finished(self, result) -> None:
        self.auto_panel.show_result(result)
        if isinstance(result, Exception) or self.controller is None or not result.ok:
            return
        labels = np.asarray(result.labels, dtype=object)
        segs = np.asarray(result.segments, float).reshape(-1, 4)
        mini = np.asarray(result.is_mini, bool) if len(result.is_mini) == len(segs) else np.zeros(len(segs), bool)
        use = line_edits.use_auto_lines(result, self._auto_axes)
        rejected = segs[(labels == "outlier") & ~mini]
        if len(rejected):  # one undo step: the lines and the outliers the extraction found
            use = commands.compound(use.label, [use, line_edits.add_outliers(rejected)])
        if self.apply(use):
            self._refresh_lines()

    # --- exports and the report (issue 6) ------------------------------------------------
    def _save_path_dialog(self, caption: str, suggestion: str, file_filter: str) -> str | None:
        path, _ = QFileDialog.getSaveFileName(self, caption, suggestion, file_filter,
                                              options=QFileDialog.DontConfirmOverwrite)
        return path or None  # an existing file is confirmed by export_to / report_to

    def _report_fields_dialog(self) -> tuple[str, str, str] | None:
        dialog = exports.ReportDialog(*self.report_fields, parent=self)
        return dialog.fields() if dialog.exec() else None

    def _suggest(self, suffix: str) -> str:
        if self.project_path is not None:
            base = self.project_path
            stem = base.name.removesuffix(".json").removesuffix(".project")
        else:
            base = Path(self.controller.project.image.path)
            stem = base.stem
        return str(Path(self.settings.value("export_folder", str(base.parent))) / f"{stem}{suffix}")

    def _refuse_path(self, out: Path) -> str | None:
        """Why ``out`` must not be written (the photo, the project file, a folder), or None."""
        return exports.refusal(out, self._protected())

    def _protected(self) -> dict:
        return exports.protected_inputs(self.controller.project, self.project_path)

    def _busy_exporting(self) -> bool:
        if self._export_job is not None and self._export_job.running:
            self.statusBar().showMessage("An export is still being written; wait for it.", 6000)
            return True
        return False

    def export_dialog(self, fmt: str, level: str | None, file_filter: str) -> bool:
        """File > Export > …: ask where, then :meth:`export_to`."""
        if self.controller is None or self._busy_exporting():
            return False
        suffix = f".{level}.wrl" if fmt == "wrl" and level != "textured" else f".{fmt}"
        path = self.ask_save_path(f"Export ({fmt})", self._suggest(suffix), file_filter)
        if not path:
            return False
        out = Path(path)
        if not out.suffix:
            out = out.with_suffix("." + fmt)
        return self.export_to(out, fmt, level)

    def export_to(self, out: Path, fmt: str, level: str | None = None) -> bool:
        """Write the export in a worker thread; the status bar says when it is done (or why
        not). Returns False when refused at once."""
        c = self.controller
        out = Path(out)
        why = self._refuse_path(out)
        if why is None:
            try:
                exports.check_solution(c.solution, fmt)
            except exports.ExportRefused as err:
                why = str(err)
        if why is not None:
            self.show_error(f"Cannot export: {why}")
            return False
        if exports.existing_files([out]) and not self.confirm_replace([out]):
            return False
        project, solution = c.project.copy(), c.solution
        rgb = None
        if self.image_file is not None and fmt not in ("csv", "json") and level != "wireframe":
            rgb = np.ascontiguousarray(self.image_file.bgr()[..., ::-1])
        info = {"project": None if self.project_path is None else str(self.project_path),
                "image": project.image.path, "image_sha256_recorded": project.image.sha256,
                "image_sha256_found": None if self.image_file is None else self.image_file.sha256,
                "image_verified": self.image_file is not None and self.image_file.sha256 == project.image.sha256,
                "unsaved_changes": c.dirty}

        def work():
            # faces None: the project's recorded faces, else the proposals -- exactly what the
            # command line exports (the faces panel records every tick in the project)
            faces = None
            return exports.export_files(project, solution, rgb, fmt, level, out, faces, info,
                                        title=Path(project.image.path).name)
        self.settings.setValue("export_folder", str(out.parent))
        self._start_job(work, lambda result: self._export_done(out, fmt, result, confirmed=[out]))
        self.statusBar().showMessage(f"Exporting {out.name}…")
        return True

    def _start_job(self, work, done) -> None:
        job = exports.Job(work, self)
        job.done.connect(done)
        self._export_job = job
        QApplication.setOverrideCursor(Qt.BusyCursor)
        job.start()

    def _job_finished(self) -> None:
        QApplication.restoreOverrideCursor()

    def _export_done(self, out: Path, fmt: str, result, confirmed=()) -> None:
        self._job_finished()
        if not isinstance(result, BaseException):
            contents, warnings = result
            try:  # the whole set by the output rule; side files that exist are confirmed
                files = exports.write_confirmed(contents, self._protected(), self.confirm_replace,
                                                confirmed)
            except Exception as err:  # noqa: BLE001 - every failure is one message
                result = err
            else:
                if files is None:
                    self.statusBar().showMessage(
                        f"Export of {out.name} cancelled: nothing written", 6000)
                    return
        if isinstance(result, BaseException):
            self.statusBar().clearMessage()
            self.show_error(f"Cannot export {out.name}: {exports.user_message(result)}")
            return
        self._audit("export", files, format=fmt)
        tail = f" ({len(warnings)} warning(s): {warnings[0]})" if warnings else ""
        self.statusBar().showMessage(f"Exported {len(files)} file(s): {out}{tail}", 10000)
        self.last_export = (files, warnings)

    def report_dialog(self) -> bool:
        """File > Report: the case fields, then where to write the PDF."""
        if self.controller is None or self._busy_exporting():
            return False
        fields = self.ask_report_fields()
        if fields is None:
            return False
        self.report_fields = fields
        path = self.ask_save_path("Write the report", self._suggest(".report.pdf"), "PDF (*.pdf)")
        if not path:
            return False
        out = Path(path)
        if out.suffix.lower() != ".pdf":
            out = out.with_name(out.name + ".pdf")
        return self.report_to(out, *fields)

    def report_to(self, out: Path, case: str = "", title: str = "", examiner: str = "") -> bool:
        """The content is built in a worker thread (solving each repeated take again); the
        PDF is laid out on the GUI thread (QTextDocument), well under a second."""
        c = self.controller
        out = Path(out)
        why = self._refuse_path(out)
        if why is None and c.solution is None:
            why = "there is no solution yet (wait for the solve to finish)"
        if why is not None:
            self.show_error(f"Cannot write the report: {why}")
            return False
        if exports.existing_files([out]) and not self.confirm_replace([out]):
            return False
        from .report_pdf import printable_width_px
        project, solution, image_file = c.project.copy(), c.solution, self.image_file
        width = printable_width_px()
        self.settings.setValue("export_folder", str(out.parent))
        self._start_job(lambda: exports.report_content(project, solution, image_file, case, title,
                                                       examiner, width),
                        lambda result: self._report_done(out, case, result))
        self.statusBar().showMessage(f"Writing the report {out.name}…")
        return True

    def _report_done(self, out: Path, case: str, result) -> None:
        from .report_pdf import write_pdf
        try:
            if isinstance(result, BaseException):
                raise result
            write_pdf(result, out, footer=case or Path(self.controller.project.image.path).name)
        except Exception as err:  # noqa: BLE001 - every failure is one message, not a crash
            self._job_finished()
            self.statusBar().clearMessage()
            self.show_error(f"Cannot write the report {out.name}: {exports.user_message(err)}")
            return
        self._job_finished()
        self._audit("report", [out], case=case)
        self.statusBar().showMessage(f"Report written: {out}", 10000)

    def _audit(self, event: str, outputs, **extra) -> None:
        """What left the program, as the command line records it (never fails the export)."""
        from ..io import audit_log
        c = self.controller
        problem = audit_log.record(
            event, source="gui", outputs=[str(Path(f).resolve()) for f in outputs],
            project_file=None if self.project_path is None else str(self.project_path),
            unsaved_changes=c.dirty, inputs=audit_log.inputs_summary(c.project),
            results=None if c.solution is None else audit_log.results_summary(c.solution.as_dict()),
            **extra)
        if problem:
            self.statusBar().showMessage(f"⚠ {problem}", 8000)
