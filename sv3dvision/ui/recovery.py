"""No lost work in the GUI: autosave, the recovery prompt after a crash, and the prompt to
locate a moved photo. The logic is in sv3dvision.io.autosave and sv3dvision.io.relink; this
module only asks the user and drives a :class:`~sv3dvision.ui.window.MainWindow`
through its public API (``controller``, ``project_path``, ``open_path``, ``apply``,
``prompts``, ``statusBar``).

Hook-up (one line each in ui/window/shell.py / app.py):

- ``self.guard = SessionGuard(self)`` at the end of ``MainWindow.__init__``: autosaves the
  open project every :data:`~sv3dvision.io.autosave.DEFAULT_INTERVAL_S` s while it has
  unsaved changes, deletes the snapshot when it is saved, and at a normal exit;
- ``window.guard.offer_recovery()`` in ``app.main`` after ``window.show()`` (not with
  ``--screenshot``): offers the snapshots of sessions that crashed;
- ``self.guard.document_opened()`` at the end of a successful ``open_path``: asks to
  locate the photo when the project's is missing (SHA-256 checked);
- optional, ``MainWindow.set_image_file(image_file)`` (show a located photo on the canvas
  and the evidence panel without resetting the undo history): used when present.

The questions (recover an autosave? locate the photo? which file? use a file that is not
verified?) go through a :class:`~sv3dvision.ui.prompts.Prompts`: the window's
(``window.prompts``) unless one is given.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QCoreApplication, QObject, QTimer

from ..app.translate import translate
from ..io.autosave import (
    DEFAULT_INTERVAL_S,
    Autosaver,
    Recovery,
    discard_recovery,
    find_recoveries,
    recovery_edit,
)
from ..io.image import ImageError
from ..io.relink import Candidate, check_candidate, relink_edit, suggest_locations


class SessionGuard(QObject):
    """Autosave, crash recovery and photo re-linking for one window.

    folder : the autosave folder (default: the user's state folder).
    interval_s : seconds between checks; a snapshot is written only when the project
        changed since the last one, so a short interval costs nothing while idle.
    prompts : the questions (default: the window's ``prompts``, looked up when asked).
    """

    def __init__(
        self, window, *, folder=None, interval_s: float = DEFAULT_INTERVAL_S, prompts=None
    ):
        super().__init__(window)
        self.window = window
        self.folder = folder
        self.saver = Autosaver(folder)
        self._controller = None
        self._located_for = None
        self._prompts = prompts
        self.timer = QTimer(self)
        self.timer.setInterval(int(interval_s * 1000))
        self.timer.timeout.connect(self.tick)
        self.timer.start()
        app = QCoreApplication.instance()
        if app is not None:
            app.aboutToQuit.connect(self.close)

    @property
    def prompts(self):
        return self._prompts if self._prompts is not None else self.window.prompts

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
            answer = self.prompts.recovery(rec)  # "recover", "discard" or "later"
            if answer == "discard":
                discard_recovery(rec)
            elif answer == "recover" and recovered == 0 and rec.project is not None:
                if self._recover(rec):
                    recovered += 1
        return recovered

    def _recover(self, rec: Recovery) -> bool:
        base = (
            rec.project_path
            if rec.project_path and Path(rec.project_path).exists()
            else rec.image_path
        )
        if base is None or not self.window.open_path(base):
            return False
        if not self.window.apply(recovery_edit(rec.project)):
            return False
        self.tick()  # this session's own snapshot first, then the old one may go
        discard_recovery(rec)
        self.window.statusBar().showMessage(
            translate("SessionGuard", "Recovered the autosaved changes: save to keep them"),
            10000,
        )
        return True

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
        if not self.prompts.locate_photo(Path(project.image.path)):
            return None
        while True:
            suggestions = suggest_locations(project, w.project_path)
            start = (
                suggestions[0]
                if suggestions
                else (w.project_path.parent if w.project_path else None)
            )
            path = self.prompts.photo_file(start)
            if not path:
                return None
            try:
                candidate = check_candidate(project, path)
            except ImageError as err:
                self.prompts.error(str(err))
                continue
            if candidate.refused:
                self.prompts.error(candidate.message)
                continue
            if not candidate.acceptable_without_asking and not self.prompts.use_different_photo(
                candidate
            ):
                continue
            break
        if not w.apply(relink_edit(candidate)):
            return None
        if hasattr(w, "set_image_file"):
            w.set_image_file(candidate.image)
            w.statusBar().showMessage(candidate.message, 10000)
        else:
            w.statusBar().showMessage(
                translate(
                    "SessionGuard", "{message}. Save and reopen the project to show it."
                ).format(message=candidate.message),
                15000,
            )
        return candidate
