"""Every question the GUI asks the user, behind one protocol.

The window (:mod:`sv3dvision.ui.window`), the measuring tools
(:class:`~sv3dvision.ui.measure_tools.MeasureTools`) and the session guard
(:class:`~sv3dvision.ui.recovery.SessionGuard`) never open a dialog themselves: they call a
:class:`Prompts`. :class:`QtPrompts` asks with Qt dialogs; :class:`ScriptedPrompts` answers
from a script and never blocks (tests, ``sv3dvision gui --screenshot``).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

from ..app.translate import QT_TRANSLATE_NOOP, translate

APP_NAME = "sv3dvision"
# shown as translate("Prompts", PHOTO_FILTER): the patterns stay, the words are translated
PHOTO_FILTER = QT_TRANSLATE_NOOP(
    "Prompts", "Images (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp);;All files (*)"
)


def _local_when(iso: str) -> str:
    """An ISO 8601 time ("2026-12-18T15:56:15") with its date as the user's language writes
    it ("18 de diciembre de 2026 15:56:15"); the text as it is when it is not one."""
    import datetime as dt

    from ..app.translate import long_date

    try:
        t = dt.datetime.fromisoformat(iso)
    except ValueError:
        return iso.replace("T", " ")
    return f"{long_date(t.year, t.month, t.day)} {t:%H:%M:%S}"


class Prompts(Protocol):
    """The questions; each returns the answer, or None / False / "cancel" when declined."""

    def error(self, message: str) -> None:
        """Tell the user why something was not done (one line)."""

    def unsaved_changes(self) -> str:
        """The project has unsaved changes: ``"save"``, ``"discard"`` or ``"cancel"``."""

    def open_path(self, caption: str, start: str, file_filter: str) -> str | None:
        """A file to open, or None."""

    def save_path(self, caption: str, suggestion: str, file_filter: str) -> str | None:
        """A file to write, or None (an existing one is confirmed by :meth:`confirm_replace`)."""

    def confirm_replace(self, paths: list[Path]) -> bool:
        """Replace these existing files (each named)?"""

    def report_fields(self, case: str, title: str, examiner: str) -> tuple[str, str, str] | None:
        """The report's case, title and examiner (the last ones given as defaults), or None."""

    def reference(
        self, point_names: list[str], first: str | None, second: str | None, current=None
    ) -> Any:
        """A :class:`~sv3dvision.model.project.Reference` (two points, length and σ in
        metres, source), or None. ``current``: the reference being edited (its values are
        shown), or None for a new one (nothing pre-filled)."""

    def face_name(self, default: str, taken: set[str]) -> str | None:
        """The name of a new face (``taken``: names in use), or None."""

    def new_name(self, question: str, default: str, taken: set[str]) -> str | None:
        """A new name for a point or a face (``default`` proposed; ``taken``: in use)."""

    def confirm_delete(self, question: str) -> bool:
        """Delete what ``question`` names (it says what else goes)?"""

    def recovery(self, rec) -> str:
        """A crashed session's autosave: ``"recover"``, ``"discard"`` or ``"later"``."""

    def locate_photo(self, missing: Path) -> bool:
        """The project's photo is not at ``missing``: look for it?"""

    def photo_file(self, start) -> str | None:
        """The photo chosen in a file dialog opened at ``start``, or None."""

    def use_different_photo(self, candidate) -> bool:
        """The chosen file is not verified as the project's photo: use it anyway?"""


class QtPrompts:
    """:class:`Prompts` as modal Qt dialogs over ``parent``.

    On Qt's offscreen platform nobody can answer: the photo is not looked for and an
    autosave is kept for later, without a dialog.
    """

    def __init__(self, parent=None):
        self.parent = parent

    @staticmethod
    def _offscreen() -> bool:
        from PySide6.QtGui import QGuiApplication

        return QGuiApplication.platformName() == "offscreen"

    def error(self, message: str) -> None:
        from PySide6.QtWidgets import QMessageBox

        QMessageBox.critical(self.parent, APP_NAME, message)

    def unsaved_changes(self) -> str:
        from PySide6.QtWidgets import QMessageBox

        box = QMessageBox(
            QMessageBox.Warning,
            APP_NAME,
            translate("Prompts", "The project has unsaved changes."),
            QMessageBox.Save | QMessageBox.Discard | QMessageBox.Cancel,
            self.parent,
        )
        box.setInformativeText(translate("Prompts", "Save them before closing it?"))
        answer = box.exec()
        return {QMessageBox.Save: "save", QMessageBox.Discard: "discard"}.get(answer, "cancel")

    def open_path(self, caption: str, start: str, file_filter: str) -> str | None:
        from PySide6.QtWidgets import QFileDialog

        path, _ = QFileDialog.getOpenFileName(self.parent, caption, start, file_filter)
        return path or None

    def save_path(self, caption: str, suggestion: str, file_filter: str) -> str | None:
        from PySide6.QtWidgets import QFileDialog

        path, _ = QFileDialog.getSaveFileName(
            self.parent, caption, suggestion, file_filter, options=QFileDialog.DontConfirmOverwrite
        )
        return path or None  # an existing file is confirmed by confirm_replace

    def confirm_replace(self, paths: list[Path]) -> bool:
        from .exports import confirm_replace_dialog

        return confirm_replace_dialog(self.parent, paths)

    def report_fields(self, case: str, title: str, examiner: str) -> tuple[str, str, str] | None:
        from .exports import ReportDialog

        dialog = ReportDialog(case, title, examiner, parent=self.parent)
        return dialog.fields() if dialog.exec() else None

    def reference(
        self, point_names: list[str], first: str | None, second: str | None, current=None
    ):
        from .reference_dialog import ReferenceDialog

        if current is None:
            dialog = ReferenceDialog(point_names, first, second, parent=self.parent)
        else:
            dialog = ReferenceDialog(
                point_names,
                first,
                second,
                current.length,
                current.sigma,
                parent=self.parent,
                source=current.source,
            )
        return dialog.reference() if dialog.exec() else None

    def face_name(self, default: str, taken: set[str]) -> str | None:
        from PySide6.QtWidgets import QInputDialog, QLineEdit

        name, ok = QInputDialog.getText(
            self.parent,
            translate("Prompts", "Face"),
            translate("Prompts", "Name of the new face:"),
            QLineEdit.Normal,
            default,
        )
        return name.strip() if ok else None

    def new_name(self, question: str, default: str, taken: set[str]) -> str | None:
        from PySide6.QtWidgets import QInputDialog, QLineEdit

        from ..app.translate import translate

        name, ok = QInputDialog.getText(
            self.parent, translate("Prompts", "Rename"), question, QLineEdit.Normal, default
        )
        return name.strip() if ok else None

    def confirm_delete(self, question: str) -> bool:
        from PySide6.QtWidgets import QMessageBox

        from ..app.translate import translate

        box = QMessageBox(
            QMessageBox.Warning,
            APP_NAME,
            question,
            QMessageBox.NoButton,
            self.parent,
        )
        delete = box.addButton(translate("Prompts", "Delete"), QMessageBox.DestructiveRole)
        keep = box.addButton(translate("Prompts", "Keep"), QMessageBox.RejectRole)
        box.setDefaultButton(keep)
        box.exec()
        return box.clickedButton() is delete

    def recovery(self, rec) -> str:
        if self._offscreen():
            return "later"
        from PySide6.QtWidgets import QMessageBox

        if rec.project is None:
            box = QMessageBox(
                QMessageBox.Warning,
                APP_NAME,
                translate("Prompts", "An autosave file cannot be read."),
                QMessageBox.Discard | QMessageBox.Ignore,
                self.parent,
            )
            box.setInformativeText(
                translate(
                    "Prompts", "{error}\n\nDelete it, or keep it to look at later ({path})?"
                ).format(error=rec.error, path=rec.path)
            )
            return "discard" if box.exec() == QMessageBox.Discard else "later"
        when = (
            _local_when(rec.saved_at) if rec.saved_at else translate("Prompts", "an unknown time")
        )
        text = translate("Prompts", "sv3dvision ended without saving {title}.").format(
            title=rec.title
        )
        host = rec.host or translate("Prompts", "this computer")
        if rec.project_newer:
            details = translate(
                "Prompts",
                "Its changes were autosaved at {when} (UTC) on {host}.\n\nThe project file "
                "was saved again after that: the autosave may be older than the file."
                "\n\nRecover them? They will be shown as unsaved changes (Undo returns "
                "to the file).",
            )
        else:
            details = translate(
                "Prompts",
                "Its changes were autosaved at {when} (UTC) on {host}.\n\nRecover them? "
                "They will be shown as unsaved changes (Undo returns to the file).",
            )
        details = details.format(when=when, host=host)
        box = QMessageBox(QMessageBox.Question, APP_NAME, text, QMessageBox.NoButton, self.parent)
        recover = box.addButton(translate("Prompts", "Recover"), QMessageBox.AcceptRole)
        discard = box.addButton(
            translate("Prompts", "Discard the changes"), QMessageBox.DestructiveRole
        )
        box.addButton(translate("Prompts", "Later"), QMessageBox.RejectRole)
        box.setInformativeText(details)
        box.setDefaultButton(recover)
        box.exec()
        clicked = box.clickedButton()
        return "recover" if clicked is recover else "discard" if clicked is discard else "later"

    def locate_photo(self, missing: Path) -> bool:
        if self._offscreen():
            return False
        from PySide6.QtWidgets import QMessageBox

        box = QMessageBox(
            QMessageBox.Warning,
            APP_NAME,
            translate("Prompts", "The photo {name} is not where the project says.").format(
                name=missing.name
            ),
            QMessageBox.Yes | QMessageBox.No,
            self.parent,
        )
        box.setInformativeText(
            translate(
                "Prompts",
                "Expected at {path}.\n\nLocate it? The file you choose is "
                "checked against the SHA-256 the project recorded.",
            ).format(path=missing)
        )
        box.button(QMessageBox.Yes).setText(translate("Prompts", "Locate…"))
        return box.exec() == QMessageBox.Yes

    def photo_file(self, start) -> str | None:
        return self.open_path(
            translate("Prompts", "Locate the photo"),
            str(start or ""),
            translate("Prompts", PHOTO_FILTER),
        )

    def use_different_photo(self, candidate) -> bool:
        from PySide6.QtWidgets import QMessageBox

        icon = QMessageBox.Critical if candidate.verdict == "different" else QMessageBox.Warning
        box = QMessageBox(
            icon,
            APP_NAME,
            translate("Prompts", "This file is not verified as the project's photo."),
            QMessageBox.NoButton,
            self.parent,
        )
        box.setInformativeText(
            translate(
                "Prompts",
                "{why}.\n\nThe positions in the project may not fit it. Use it anyway? "
                "The project will then record this file's SHA-256.",
            ).format(why=candidate.message)
        )
        use = box.addButton(
            translate("Prompts", "Use this file anyway"), QMessageBox.DestructiveRole
        )
        other = box.addButton(translate("Prompts", "Choose another file"), QMessageBox.RejectRole)
        box.setDefaultButton(other)
        box.exec()
        return box.clickedButton() is use


# What a ScriptedPrompts answers when the script says nothing: the user declines.
DECLINED = {
    "unsaved_changes": "cancel",
    "open_path": None,
    "save_path": None,
    "confirm_replace": False,
    "report_fields": None,
    "reference": None,
    "face_name": None,
    "new_name": None,
    "confirm_delete": False,
    "recovery": "later",
    "locate_photo": False,
    "photo_file": None,
    "use_different_photo": False,
}


class ScriptedPrompts:
    """:class:`Prompts` answered from a script; never opens a dialog.

    ``answers`` maps a prompt's name (a method of :class:`Prompts`) to its answer, or to a
    callable taking the prompt's arguments and returning it; a prompt the script does not
    answer is declined (:data:`DECLINED`). :attr:`errors` collects the messages of
    :meth:`error` (and ``answers["error"]``, when given, is called with each); :attr:`asked`
    the ``(prompt, args)`` of every question, in order. ``reference`` is called with
    ``(point_names, first, second)`` for a new reference and with the reference edited as a
    fourth argument (``current``) when one is edited.

    >>> p = ScriptedPrompts(unsaved_changes="discard", face_name=lambda default, taken: default)
    >>> p.unsaved_changes(), p.face_name("face_1", set()), p.save_path("Save", "a.json", "")
    ('discard', 'face_1', None)
    >>> p.error("Cannot open x.jpg: not an image"); p.errors
    ['Cannot open x.jpg: not an image']
    """

    def __init__(self, **answers):
        unknown = set(answers) - set(DECLINED) - {"error"}
        if unknown:
            raise TypeError(f"no such prompt: {', '.join(sorted(unknown))}")
        self.answers: dict[str, Any] = answers
        self.errors: list[str] = []
        self.asked: list[tuple[str, tuple]] = []

    def set(self, **answers) -> ScriptedPrompts:
        """Change some answers (returns self)."""
        unknown = set(answers) - set(DECLINED) - {"error"}
        if unknown:
            raise TypeError(f"no such prompt: {', '.join(sorted(unknown))}")
        self.answers.update(answers)
        return self

    def _answer(self, prompt: str, *args):
        self.asked.append((prompt, args))
        answer = self.answers.get(prompt, DECLINED[prompt])
        return answer(*args) if callable(answer) else answer

    def error(self, message: str) -> None:
        self.errors.append(message)
        hook: Callable | None = self.answers.get("error")
        if hook is not None:
            hook(message)

    def unsaved_changes(self) -> str:
        return self._answer("unsaved_changes")

    def open_path(self, caption, start, file_filter):
        return self._answer("open_path", caption, start, file_filter)

    def save_path(self, caption, suggestion, file_filter):
        return self._answer("save_path", caption, suggestion, file_filter)

    def confirm_replace(self, paths):
        return self._answer("confirm_replace", paths)

    def report_fields(self, case, title, examiner):
        return self._answer("report_fields", case, title, examiner)

    def reference(self, point_names, first, second, current=None):
        if current is None:  # the scripts written before references could be edited
            return self._answer("reference", point_names, first, second)
        return self._answer("reference", point_names, first, second, current)

    def face_name(self, default, taken):
        return self._answer("face_name", default, taken)

    def new_name(self, question, default, taken):
        return self._answer("new_name", question, default, taken)

    def confirm_delete(self, question):
        return self._answer("confirm_delete", question)

    def recovery(self, rec):
        return self._answer("recovery", rec)

    def locate_photo(self, missing):
        return self._answer("locate_photo", missing)

    def photo_file(self, start):
        return self._answer("photo_file", start)

    def use_different_photo(self, candidate):
        return self._answer("use_different_photo", candidate)
