"""No lost work in the GUI: autosave, the recovery prompt after a crash, and the prompt to
locate a moved photo. The logic is in sv3dvision.io.autosave and sv3dvision.io.relink; this
module only asks the user and drives a :class:`~sv3dvision.ui.main_window.MainWindow`
through its public API (``controller``, ``project_path``, ``open_path``, ``apply``,
``statusBar``).

Hook-up (one line each in main_window.py / app.py):

- ``self.guard = SessionGuard(self)`` at the end of ``MainWindow.__init__``: autosaves the
  open project every :data:`~sv3dvision.io.autosave.DEFAULT_INTERVAL_S` s while it has
  unsaved changes, deletes the snapshot when it is saved, and at a normal exit;
- ``window.guard.offer_recovery()`` in ``app.main`` after ``window.show()`` (not with
  ``--screenshot``): offers the snapshots of sessions that crashed;
- ``self.guard.document_opened()`` at the end of a successful ``open_path``: asks to
  locate the photo when the project's is missing (SHA-256 checked);
- optional, ``MainWindow.set_image_file(image_file)`` (show a located photo on the canvas
  and the evidence panel without resetting the undo history): used when present.

The prompts are attributes (``ask_recovery``, ``ask_locate``, ``choose_file``,
``confirm_different``) so tests and headless runs replace them, as MainWindow does with
``ask``/``show_error``.
"""
from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, QTimer
from PySide6.QtWidgets import QFileDialog, QMessageBox

from ..io.autosave import (DEFAULT_INTERVAL_S, Autosaver, Recovery, discard_recovery,
                           find_recoveries, recovery_edit)
from ..io.image import ImageError
from ..io.relink import Candidate, check_candidate, relink_edit, suggest_locations

APP_NAME = "sv3dvision"


class SessionGuard(QObject):
    """Autosave, crash recovery and photo re-linking for one window.

    folder : the autosave folder (default: the user's state folder).
    interval_s : seconds between checks; a snapshot is written only when the project
        changed since the last one, so a short interval costs nothing while idle.
    """

    def __init__(self, window, *, folder=None, interval_s: float = DEFAULT_INTERVAL_S):
        super().__init__(window)
        self.window = window
        self.folder = folder
        self.saver = Autosaver(folder)
        self._controller = None
        self._located_for = None
        self.ask_recovery = self._ask_recovery_dialog
        self.ask_locate = self._ask_locate_dialog
        self.choose_file = self._choose_file_dialog
        self.confirm_different = self._confirm_different_dialog
        self.timer = QTimer(self)
        self.timer.setInterval(int(interval_s * 1000))
        self.timer.timeout.connect(self.tick)
        self.timer.start()
        app = QCoreApplication.instance()
        if app is not None:
            app.aboutToQuit.connect(self.close)

    # --- autosave ------------------------------------------------------------------------------
    def tick(self) -> bool:
        """Snapshot the open project if it has unsaved changes; delete the snapshot once it
        is saved. Returns True when a snapshot was written."""
        c = self.window.controller
        if c is not self._controller:  # another document: the last one was saved or discarded
            self.saver.discard()
            self._controller = c
        if c is None:
            return False
        if not c.dirty:
            self.saver.discard()
            return False
        written = self.saver.snapshot(c.project, self.window.project_path, (id(c), c.revision))
        if self.saver.last_error:
            self.window.statusBar().showMessage(f"⚠ {self.saver.last_error}", 10000)
        return written

    def close(self) -> None:
        """A normal exit: the window accepted closing (saved or deliberately discarded).
        Safe to call more than once (window close and application quit both call it)."""
        if getattr(self, "_closed", False):
            return
        self._closed = True
        self.timer.stop()
        self.saver.close()

    # --- recovery -----------------------------------------------------------------------------
    def offer_recovery(self) -> int:
        """Ask about each snapshot left by a crashed session; returns how many were
        recovered. Only one can be open in this window: the first accepted is opened,
        the others are kept for later unless the user deletes them."""
        recovered = 0
        for rec in find_recoveries(self.folder):
            answer = self.ask_recovery(rec)  # "recover", "discard" or "later"
            if answer == "discard":
                discard_recovery(rec)
            elif answer == "recover" and recovered == 0 and rec.project is not None:
                if self._recover(rec):
                    recovered += 1
        return recovered

    def _recover(self, rec: Recovery) -> bool:
        base = rec.project_path if rec.project_path and Path(rec.project_path).exists() else rec.image_path
        if base is None or not self.window.open_path(base):
            return False
        if not self.window.apply(recovery_edit(rec.project)):
            return False
        self.tick()  # this session's own snapshot first, then the old one may go
        discard_recovery(rec)
        self.window.statusBar().showMessage("Recovered the autosaved changes: save to keep them", 10000)
        return True

    def _ask_recovery_dialog(self, rec: Recovery) -> str:
        if rec.project is None:
            box = QMessageBox(QMessageBox.Warning, APP_NAME, "An autosave file cannot be read.",
                              QMessageBox.Discard | QMessageBox.Ignore, self.window)
            box.setInformativeText(f"{rec.error}\n\nDelete it, or keep it to look at later "
                                   f"({rec.path})?")
            return "discard" if box.exec() == QMessageBox.Discard else "later"
        when = (rec.saved_at or "an unknown time").replace("T", " ")
        text = f"sv3dvision ended without saving {rec.title}."
        details = (f"Its changes were autosaved at {when} (UTC) on {rec.host or 'this computer'}."
                   + ("\n\nThe project file was saved again after that: the autosave may be older "
                      "than the file." if rec.project_newer else "")
                   + "\n\nRecover them? They will be shown as unsaved changes (Undo returns to the file).")
        box = QMessageBox(QMessageBox.Question, APP_NAME, text, QMessageBox.NoButton, self.window)
        recover = box.addButton("Recover", QMessageBox.AcceptRole)
        discard = box.addButton("Discard the changes", QMessageBox.DestructiveRole)
        box.addButton("Later", QMessageBox.RejectRole)
        box.setInformativeText(details)
        box.setDefaultButton(recover)
        box.exec()
        clicked = box.clickedButton()
        return "recover" if clicked is recover else "discard" if clicked is discard else "later"

    # --- a moved photo ------------------------------------------------------------------------
    def document_opened(self) -> Candidate | None:
        """After a project was opened: if its photo is missing, ask to locate it, check the
        file chosen (SHA-256) and re-link it as an undoable edit."""
        w = self.window
        missing = [p for p in getattr(w, "load_warnings", []) if p.code == "image_missing"]
        if w.controller is None or not missing or self._located_for is w.controller:
            return None
        self._located_for = w.controller
        project = w.controller.project
        if not self.ask_locate(Path(project.image.path)):
            return None
        while True:
            suggestions = suggest_locations(project, w.project_path)
            path = self.choose_file(suggestions[0] if suggestions else
                                    (w.project_path.parent if w.project_path else None))
            if not path:
                return None
            try:
                candidate = check_candidate(project, path)
            except ImageError as err:
                w.show_error(str(err))
                continue
            if candidate.refused:
                w.show_error(candidate.message)
                continue
            if not candidate.acceptable_without_asking and not self.confirm_different(candidate):
                continue
            break
        if not w.apply(relink_edit(candidate)):
            return None
        if hasattr(w, "set_image_file"):
            w.set_image_file(candidate.image)
            w.statusBar().showMessage(candidate.message, 10000)
        else:
            w.statusBar().showMessage(f"{candidate.message}. Save and reopen the project to show it.", 15000)
        return candidate

    def _ask_locate_dialog(self, missing: Path) -> bool:
        box = QMessageBox(QMessageBox.Warning, APP_NAME, f"The photo {missing.name} is not where the "
                          "project says.", QMessageBox.Yes | QMessageBox.No, self.window)
        box.setInformativeText(f"Expected at {missing}.\n\nLocate it? The file you choose is checked "
                               "against the SHA-256 the project recorded.")
        box.button(QMessageBox.Yes).setText("Locate…")
        return box.exec() == QMessageBox.Yes

    def _choose_file_dialog(self, start) -> str | None:
        path, _ = QFileDialog.getOpenFileName(self.window, "Locate the photo", str(start or ""),
                                              "Images (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp);;All files (*)")
        return path or None

    def _confirm_different_dialog(self, candidate: Candidate) -> bool:
        box = QMessageBox(QMessageBox.Critical if candidate.verdict == "different" else QMessageBox.Warning,
                          APP_NAME, "This file is not verified as the project's photo.",
                          QMessageBox.NoButton, self.window)
        box.setInformativeText(candidate.message + ".\n\nThe positions in the project may not fit it. "
                               "Use it anyway? The project will then record this file's SHA-256.")
        use = box.addButton("Use this file anyway", QMessageBox.DestructiveRole)
        other = box.addButton("Choose another file", QMessageBox.RejectRole)
        box.setDefaultButton(other)
        box.exec()
        return box.clickedButton() is use
