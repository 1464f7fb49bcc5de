"""The window's actions, menus, toolbar and status bar, the signal wiring of its panels,
the view toggles and the settings it keeps (layout, recent files, last folder).

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`: it reads the window's
``canvas``, ``inspector``, ``geometry_panel``, ``geometry_item``, ``docks``,
``measure_tools``, ``settings`` and ``controller``.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

from PySide6.QtCore import QByteArray, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QLabel

from ...app.translate import QT_TRANSLATE_NOOP, translate
from ...core.rays import floor_point
from .. import exports, i18n
from ..camera_profile_use import use_calibration
from .layout import fit_window_to_screen

MAX_RECENT = 10
# settings (QSettings keys): extract lines automatically on opening a photo (on by default),
# or a project that has lines already (off: fills only the directions it lacks)
AUTO_PHOTO = "lines/auto_extract_photo"
AUTO_PROJECT = "lines/auto_extract_project_with_lines"
LINE_FAMILIES = {
    "X": QT_TRANSLATE_NOOP("MainWindow", "X lines"),
    "Y": QT_TRANSLATE_NOOP("MainWindow", "Y lines"),
    "Z": QT_TRANSLATE_NOOP("MainWindow", "Z lines (vertical)"),
    "outlier": QT_TRANSLATE_NOOP("MainWindow", "Outliers and rejected lines"),
}


def line_family_text(family: str) -> str:
    """The View menu's name of a family of lines (a layer of the canvas)."""
    text = LINE_FAMILIES.get(family)
    if text is None:
        return translate("MainWindow", "{family} lines").format(family=family)
    return translate("MainWindow", text)


def setting_on(settings, key: str, default: bool) -> bool:
    """A yes/no setting (QSettings gives "true"/"false" strings from an INI file)."""
    value = settings.value(key, default)
    if isinstance(value, str):
        return value.strip().lower() in ("1", "true", "yes", "on")
    return bool(value)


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

        self.act_open = A(translate("MainWindow", "&Open…"), self.open_dialog, QKeySequence.Open)
        self.act_save = A(translate("MainWindow", "&Save"), self.save, QKeySequence.Save)
        self.act_save_as = A(
            translate("MainWindow", "Save &As…"), self.save_as, QKeySequence("Ctrl+Shift+S")
        )
        self.act_quit = A(translate("MainWindow", "&Quit"), self.close, QKeySequence.Quit)
        self.act_undo = A(translate("MainWindow", "&Undo"), self.undo, QKeySequence("Ctrl+Z"))
        self.act_redo = A(
            translate("MainWindow", "&Redo"),
            self.redo,
            [QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")],
        )
        self.act_zoom_in = A(
            translate("MainWindow", "Zoom &in"),
            lambda: self.canvas.zoom_by(1.25),
            [QKeySequence.ZoomIn, QKeySequence("Ctrl+=")],
        )
        self.act_zoom_out = A(
            translate("MainWindow", "Zoom &out"),
            lambda: self.canvas.zoom_by(0.8),
            QKeySequence.ZoomOut,
        )
        # no plain "F": it is the floor-point tool's key (measure_tools.TOOLS)
        self.act_fit = A(
            translate("MainWindow", "&Fit to window"), self.canvas.fit, QKeySequence("Ctrl+0")
        )
        self.act_1to1 = A(
            translate("MainWindow", "&Actual pixels (1:1)"),
            self.canvas.zoom_1to1,
            QKeySequence("Ctrl+1"),
        )
        self.act_loupe = A(
            translate("MainWindow", "&Loupe"),
            self._toggle_loupe,
            QKeySequence("M"),
            checkable=True,
            tip=translate("MainWindow", "A magnifier for sub-pixel placement"),
        )
        self.act_draw = A(
            translate("MainWindow", "&Draw line"),
            self._set_draw_mode,
            QKeySequence("L"),
            checkable=True,
            tip=translate(
                "MainWindow", "Drag on the photo to draw a new line of the chosen direction"
            ),
        )
        self.act_auto = A(
            translate("MainWindow", "&Auto-extract lines"),
            self._auto_run_from_menu,
            QKeySequence("Ctrl+E"),
        )
        self.act_auto_photo = A(
            translate("MainWindow", "Extract lines automatically when a &photo is opened"),
            lambda on: self.settings.setValue(AUTO_PHOTO, on),
            checkable=True,
            tip=translate("MainWindow", "A setting, kept between sessions"),
        )
        self.act_auto_project = A(
            translate(
                "MainWindow", "Fill the missing directions when a project with lines is opened"
            ),
            lambda on: self.settings.setValue(AUTO_PROJECT, on),
            checkable=True,
            tip=translate(
                "MainWindow", "A setting, kept between sessions: the lines drawn are never replaced"
            ),
        )
        self.act_auto_photo.setChecked(setting_on(self.settings, AUTO_PHOTO, True))
        self.act_auto_project.setChecked(setting_on(self.settings, AUTO_PROJECT, False))
        self.act_geometry = A(
            translate("MainWindow", "Show the &geometry"),
            self._show_geometry,
            QKeySequence("Ctrl+G"),
            checkable=True,
        )
        self.act_show_points = A(
            translate("MainWindow", "Points and &measurements"),
            lambda on: self._overlay("show_points", on),
            checkable=True,
        )
        self.act_show_vps = A(
            translate("MainWindow", "&Vanishing points"),
            lambda on: self._overlay("show_vps", on),
            checkable=True,
        )
        self.act_show_horizon = A(
            translate("MainWindow", "&Horizon"),
            lambda on: self._overlay("show_horizon", on),
            checkable=True,
        )
        self.act_report = A(
            translate("MainWindow", "&Report (PDF)…"),
            self.report_dialog,
            QKeySequence("Ctrl+P"),
            tip=translate(
                "MainWindow", "The court report: camera, references, measurements with σ"
            ),
        )
        self.act_shortcuts = A(
            translate("MainWindow", "&Keyboard shortcuts"), self.show_shortcuts, QKeySequence("F1")
        )
        self.act_manual = A(translate("MainWindow", "&Manual"), self.show_manual)
        self.act_sample = A(translate("MainWindow", "Open the &sample"), self.open_sample)
        self.act_about = A(translate("MainWindow", "&About sv3dvision"), self.show_about)
        self.act_about.setMenuRole(QAction.AboutRole)
        self.export_actions = []
        for label, fmt, level, filt in exports.EXPORTS:
            a = A(label, lambda _=False, f=fmt, lv=level, fl=filt: self.export_dialog(f, lv, fl))
            self.export_actions.append(a)
        for a in (self.act_show_points, self.act_show_vps, self.act_show_horizon):
            a.setChecked(True)
        # the menus by key, so that a panel added later can put its actions in one
        # (``self.menus["view"].addAction(...)``); docks listed in ``self.docks`` appear in
        # the View menu without more code
        self.menus = {}
        menu = self.menus["file"] = self.menuBar().addMenu(translate("MainWindow", "&File"))
        menu.addAction(self.act_open)
        self.recent_menu = menu.addMenu(translate("MainWindow", "Open &Recent"))
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        menu.addSeparator()
        menu.addAction(self.act_save)
        menu.addAction(self.act_save_as)
        menu.addSeparator()
        self.export_menu = menu.addMenu(translate("MainWindow", "&Export"))
        for a in self.export_actions:
            self.export_menu.addAction(a)
        menu.addAction(self.act_report)
        menu.addSeparator()
        menu.addAction(self.act_quit)
        menu = self.menus["edit"] = self.menuBar().addMenu(translate("MainWindow", "&Edit"))
        menu.addAction(self.act_undo)
        menu.addAction(self.act_redo)
        menu = self.menus["view"] = self.menuBar().addMenu(translate("MainWindow", "&View"))
        for a in (self.act_zoom_in, self.act_zoom_out, self.act_fit, self.act_1to1, self.act_loupe):
            menu.addAction(a)
        menu.addSeparator()
        self.lines_view_menu = menu.addMenu(translate("MainWindow", "&Lines shown"))
        self.line_family_actions = {}
        for family in self.canvas.layers:
            self._add_line_family(family)
        for a in (
            self.act_show_points,
            self.act_show_vps,
            self.act_show_horizon,
            self.act_geometry,
        ):
            menu.addAction(a)
        menu.addSeparator()
        i18n.add_language_menu(menu, self.settings, self)  # effective on the next start
        menu.addSeparator()
        # the panels' toggles last, refreshed each time the menu opens
        self.view_menu = menu
        self._panel_actions: list = []
        menu.aboutToShow.connect(self._fill_panels)
        self._fill_panels()
        menu = self.menus["lines"] = self.menuBar().addMenu(translate("MainWindow", "&Lines"))
        menu.addAction(self.act_draw)
        menu.addAction(self.act_auto)
        menu.addSeparator()
        menu.addAction(self.act_auto_photo)
        menu.addAction(self.act_auto_project)
        menu = self.menus["help"] = self.menuBar().addMenu(translate("MainWindow", "&Help"))
        for a in (self.act_shortcuts, self.act_manual, self.act_sample):
            menu.addAction(a)
        menu.addSeparator()
        menu.addAction(self.act_about)
        tb = self.addToolBar(translate("MainWindow", "Main"))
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

    def _add_line_family(self, family: str) -> QAction:
        """View > Lines shown > FAMILY: show or hide one layer of lines of the canvas (its
        key in ``canvas.layers``); a layer added to the canvas later is added with this."""
        text = line_family_text(family)
        a = self._action(text, lambda on, f=family: self.show_line_family(f, on), checkable=True)
        a.setChecked(self.canvas.layers[family].isVisible())
        self.lines_view_menu.addAction(a)
        self.line_family_actions[family] = a
        return a

    def show_line_family(self, family: str, on: bool) -> None:
        """Show or hide the lines of ``family`` on the photo (nothing in the project
        changes; hidden lines cannot be clicked)."""
        self.canvas.layers[family].setVisible(on)
        action = self.line_family_actions.get(family)
        if action is not None and action.isChecked() != on:
            action.setChecked(on)

    def _fill_panels(self) -> None:
        """View menu: one toggle per dock of ``self.docks`` (a dock added later by any
        mixin is listed without more code)."""
        for a in self._panel_actions:
            self.view_menu.removeAction(a)
        self._panel_actions = [dock.toggleViewAction() for dock in self.docks.values()]
        for a in self._panel_actions:
            self.view_menu.addAction(a)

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
        c.zoom_changed.connect(
            lambda s: self.zoom_label.setText(
                translate("MainWindow", "zoom {percent} %").format(percent=f"{100 * s:.0f}")
            )
        )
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
            fit_window_to_screen(self)  # never larger than the screen (a 1366 x 768 laptop)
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
            self.recent_menu.addAction(translate("MainWindow", "(none)")).setEnabled(False)

    def last_folder(self) -> str:
        return str(self.settings.value("last_folder", str(Path.home())))

    def _cursor_moved(self, u: float, v: float) -> None:
        self.pos_label.setText(
            translate("MainWindow", "u {u}  v {v} px").format(u=f"{u:.1f}", v=f"{v:.1f}")
        )
        sol = self.controller.solution if self.controller else None
        X = floor_point(sol.camera if sol is not None else None, u, v)
        self.floor_label.setText(
            ""
            if X is None
            else translate("MainWindow", "floor X {x}  Y {y} m").format(
                x=f"{X[0]:.3f}", y=f"{X[1]:.3f}"
            )
        )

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

    # --- Help ----------------------------------------------------------------------------
    def _show_help(self, key: str, make):
        """Show the Help window ``key`` (made once, non-modal: the user reads it beside the
        photo); returns it."""
        dialogs = self.__dict__.setdefault("help_dialogs", {})
        dialog = dialogs.get(key)
        if dialog is None or key == "shortcuts":  # the shortcuts are read afresh each time
            if dialog is not None:
                dialog.deleteLater()
            dialog = dialogs[key] = make()
        dialog.show()
        dialog.raise_()
        return dialog

    def show_shortcuts(self):
        """Help > Keyboard shortcuts: every shortcut of the window's actions."""
        from ..help import ShortcutsDialog

        return self._show_help("shortcuts", lambda: ShortcutsDialog(self))

    def show_manual(self):
        """Help > Manual: the manual shipped with the program, offline."""
        from ..help import ManualDialog

        try:  # the language of the window (ui.i18n: the setting, else the system's)
            from ..i18n import choose_language

            language: str | None = choose_language(None, self.settings)
        except ImportError:  # a build without translations: the setting alone
            language = str(self.settings.value("language", "") or "") or None
        return self._show_help("manual", lambda: ManualDialog(self, language))

    def show_about(self):
        """Help > About: the version and the licences of the libraries used."""
        from ..help import AboutDialog

        return self._show_help("about", lambda: AboutDialog(self))

    def open_sample(self) -> bool:
        """Help > Open the sample: a fresh copy of the bundled sample (photo and project) in
        a new temporary folder is opened, so that saving never changes the original."""
        from ...resources import ResourceError, resource_path

        try:
            project = resource_path("samples", "room.project.json")
            photo = resource_path("samples", "room.jpg")
        except ResourceError as err:
            self.prompts.error(str(err))
            return False
        folder = Path(tempfile.mkdtemp(prefix="sv3dvision-sample-"))
        for source in (project, photo):
            shutil.copyfile(source, folder / source.name)
        if not self.open_path(folder / project.name):
            return False
        self.statusBar().showMessage(
            translate(
                "MainWindow", "The sample is a copy in {folder}: save it elsewhere to keep it."
            ).format(folder=folder),
            10000,
        )
        return True
