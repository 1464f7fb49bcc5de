"""The main window: canvas in the middle, dockable panels round it, menus, status bar.

Every edit goes through the :class:`~sv3dvision.model.controller.Controller` as an
undoable command; the controller notifies the window (plain callbacks), and the window's
:class:`~.jobs.SolveScheduler` (the one place the GUI starts a solve) solves in the
background and hands the solution back, which the window shows when it arrives. Lines
marked as outliers leave the solve and are kept in ``project.outlier_lines`` (saved with
the project), so they stay visible in grey and can be given a direction again.

Every question to the user goes through ``prompts``
(:class:`~sv3dvision.ui.prompts.Prompts`: Qt dialogs unless one is given).

This module is the shell: construction, closing, model notifications, undo/redo. The rest
is in mixins, one per concern: :mod:`.actions` (menus, toolbar, status bar, wiring,
settings), :mod:`.document` (open and save), :mod:`.lines` (vanishing lines and the
automatic extraction), :mod:`.measuring` (the measuring docks and the 3-D view),
:mod:`.faces` (proposed and recorded faces) and :mod:`.outputs` (exports and the report).
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QSettings, Qt, QTimer
from PySide6.QtWidgets import QDockWidget, QLabel, QMainWindow, QVBoxLayout, QWidget

from ...app.translate import QT_TRANSLATE_NOOP, translate
from ...model.commands import ModelError
from ..auto_extract import AutoExtractor, AutoExtractPanel
from ..camera_panel import CameraPanel
from ..canvas import ImageCanvas
from ..evidence_panel import EvidencePanel
from ..geometry_view import GeometryItem, GeometryPanel
from ..inspector import LineInspector
from ..prompts import Prompts, QtPrompts
from .actions import ActionsMixin
from .document import DocumentMixin
from .faces import FacesMixin
from .jobs import SolveScheduler
from .layout import DEFAULT_SIZE, first_layout, scrolled
from .lines import LinesMixin
from .measuring import MeasuringMixin
from .outputs import OutputsMixin
from .references import install_references

APP_NAME = "sv3dvision"
SCROLLS_ITSELF = ("lines", "camera")  # a tree, and a panel with its own scroll area
DOCK_TITLES = {
    "lines": QT_TRANSLATE_NOOP("MainWindow", "Vanishing lines"),
    "auto": QT_TRANSLATE_NOOP("MainWindow", "Auto-extract"),
    "geometry": QT_TRANSLATE_NOOP("MainWindow", "Geometry"),
    "camera": QT_TRANSLATE_NOOP("MainWindow", "Camera"),
    "evidence": QT_TRANSLATE_NOOP("MainWindow", "Evidence"),
}


class MainWindow(
    ActionsMixin, DocumentMixin, LinesMixin, MeasuringMixin, FacesMixin, OutputsMixin, QMainWindow
):
    """sv3dvision's window. ``settings`` defaults to the user's QSettings (tests pass one);
    ``prompts`` to Qt dialogs (tests and headless runs pass a
    :class:`~sv3dvision.ui.prompts.ScriptedPrompts`). Whether opening extracts lines is a
    setting (Lines menu; :meth:`~.document.DocumentMixin.auto_extract_wanted`);
    ``auto_extract_on_open`` True or False overrides it for this window only (tests,
    benchmarks), never changing the user's setting."""

    def __init__(
        self,
        settings: QSettings | None = None,
        *,
        auto_extract_on_open: bool | None = None,
        prompts: Prompts | None = None,
    ):
        super().__init__()
        self.prompts = prompts if prompts is not None else QtPrompts(self)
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
        self.setWindowTitle(APP_NAME)
        self.resize(*DEFAULT_SIZE)  # before the docks: a tab bar laid out at 640x480 lingers
        self.layout_kind = None  # "compact" or "wide" once the first layout is chosen
        self.setAcceptDrops(True)
        self.setDockOptions(QMainWindow.AllowTabbedDocks | QMainWindow.AllowNestedDocks)

        self.canvas = ImageCanvas()
        self.geometry_item = GeometryItem()
        self.canvas.scene().addItem(self.geometry_item)
        self.banner = QLabel()
        self.banner.setWordWrap(True)
        self.banner.setStyleSheet("background: #7a2a1a; color: white; padding: 6px;")
        self.banner.hide()
        self.hint = QLabel(
            translate("MainWindow", "Open a photo or a project (Ctrl+O), or drop a file here.")
        )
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
            ("lines", DOCK_TITLES["lines"], self.inspector, Qt.RightDockWidgetArea),
            ("auto", DOCK_TITLES["auto"], self.auto_panel, Qt.RightDockWidgetArea),
            ("geometry", DOCK_TITLES["geometry"], self.geometry_panel, Qt.RightDockWidgetArea),
            ("camera", DOCK_TITLES["camera"], self.camera_panel, Qt.LeftDockWidgetArea),
            ("evidence", DOCK_TITLES["evidence"], self.evidence, Qt.LeftDockWidgetArea),
        ):
            dock = QDockWidget(translate("MainWindow", title), self)
            dock.setObjectName(f"dock_{key}")  # saveState needs names
            # opaque: Qt's dock layout can leave a stale tab bar behind a transparent panel
            widget.setAutoFillBackground(True)
            # a panel taller than a small screen's column scrolls instead of being cut
            dock.setWidget(widget if key in SCROLLS_ITSELF else scrolled(widget))
            self.addDockWidget(area, dock)
            self.docks[key] = dock
        self.tabifyDockWidget(self.docks["lines"], self.docks["auto"])
        self.tabifyDockWidget(self.docks["auto"], self.docks["geometry"])
        self.tabifyDockWidget(self.docks["camera"], self.docks["evidence"])
        self._build_measure_docks()
        self.docks["lines"].raise_()
        self.docks["camera"].raise_()
        self._docks_sized = False

        self.solver = SolveScheduler(self)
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
        install_references(self)  # the References dock and View > Length unit
        self._build_status_bar()
        self._connect()
        self._restore_settings()
        self._update_title()
        self._update_actions()
        # autosave, crash recovery and the locate-a-moved-photo prompt (issue 7)
        from ..recovery import SessionGuard

        self.guard = SessionGuard(self)

    @property
    def prompts(self) -> Prompts:
        """Where the window, its measuring tools and its session guard ask the user."""
        return self._prompts

    @prompts.setter
    def prompts(self, prompts: Prompts) -> None:
        self._prompts = prompts
        if getattr(self, "measure_tools", None) is not None:
            self.measure_tools.prompts = prompts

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
            self.measure_tools.detach()  # before Qt tears the canvas down
            self.table.detach()
            if self.view3d is not None:
                self.view3d.detach()
        if self._export_job is not None:
            self._export_job.wait(60.0)  # a half-written export must finish (atomic writes)

    def showEvent(self, event) -> None:
        super().showEvent(event)
        if not self._docks_sized and self.settings.value("window/state") is None:
            # first start: a layout for the size the window opens at (ui.window.layout)
            self.layout_kind = first_layout(self)
        self._docks_sized = True

    def dragEnterEvent(self, event) -> None:
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event) -> None:
        paths = [u.toLocalFile() for u in event.mimeData().urls() if u.isLocalFile()]
        if paths:
            self.open_path(paths[0])

    def _on_change(self, controller, change) -> None:
        if change.kind in ("project", "edit", "undo", "redo"):
            self._refresh_lines()
            self.canvas.set_solution(controller.solution, controller.project)
            self._update_actions()  # the scheduler, subscribed too, solves the change
            if change.kind in ("undo", "redo"):
                text = (
                    translate("MainWindow", "Undo: {label}")
                    if change.kind == "undo"
                    else translate("MainWindow", "Redo: {label}")
                )
                self.statusBar().showMessage(text.format(label=change.label), 3000)
        elif change.kind == "solved":
            self._refresh_solution()
            self._schedule_scene()
        self._update_title()

    def redraw_pending(self) -> bool:
        """True while the faces or the 3-D view are still to follow the last solve."""
        return self._scene_timer.isActive() or (
            self.view3d is not None and self.view3d.rebuild_pending
        )

    def _update_title(self) -> None:
        if self.controller is None:
            self.setWindowTitle(APP_NAME)
            self.setWindowModified(False)
            return
        c = self.controller
        name = self.project_path.name if self.project_path else Path(c.project.image.path).name
        self.setWindowTitle(f"{name}[*] — {APP_NAME}")
        self.setWindowModified(self.controller.dirty)

    def _update_actions(self) -> None:
        c = self.controller
        has = c is not None
        for a in (
            self.act_save,
            self.act_save_as,
            self.act_auto,
            self.act_draw,
            self.act_report,
            *self.export_actions,
        ):
            a.setEnabled(has)
        self.act_undo.setEnabled(has and c.stack.can_undo())
        self.act_redo.setEnabled(has and c.stack.can_redo())
        # the label goes in the tooltip: a toolbar button must not change width with it
        self.act_undo.setToolTip(
            translate("MainWindow", "Undo {label} (Ctrl+Z)").format(label=c.stack.undo_label())
            if has and c.stack.can_undo()
            else translate("MainWindow", "Undo")
        )
        self.act_redo.setToolTip(
            translate("MainWindow", "Redo {label} (Ctrl+Shift+Z)").format(
                label=c.stack.redo_label()
            )
            if has and c.stack.can_redo()
            else translate("MainWindow", "Redo")
        )

    def _solver_busy(self, busy: bool) -> None:
        if busy:
            self.solve_label.setText(translate("MainWindow", "solving…"))
        else:
            d = self.solver.last_duration_s
            self.solve_label.setText(
                translate("MainWindow", "solved in {ms} ms").format(ms=f"{1000 * d:.0f}")
                if d is not None
                else ""
            )

    def apply(self, command) -> bool:
        """Push ``command``; a refused edit is shown in the status bar, nothing changes."""
        if self.controller is None:
            return False
        try:
            self.controller.apply(command)
        except ModelError as err:
            self.statusBar().showMessage(
                translate("MainWindow", "Not done: {reason}").format(reason=err), 6000
            )
            return False
        return True

    def undo(self) -> None:
        if self.controller is not None:
            self.controller.undo()

    def redo(self) -> None:
        if self.controller is not None:
            self.controller.redo()
