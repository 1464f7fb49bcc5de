"""Opening and saving: a photo or a project becomes the window's document (one
:class:`~sv3dvision.model.controller.Controller`), and is written back atomically.

All the window's open/save code is here, so that it can be switched to the use cases of
``sv3dvision.app`` with a small diff. A mixin of
:class:`~sv3dvision.ui.window.shell.MainWindow`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PySide6.QtGui import QImage

from ...app import document, findings
from ...app.findings import problem_text
from ...app.translate import QT_TRANSLATE_NOOP, translate
from ...core import AXES
from ...io.project import ProjectError, save_project
from ...model.autolines import missing_axes
from .. import exports
from .actions import AUTO_PHOTO, AUTO_PROJECT, setting_on
from .layout import compact_rows

IMAGE_FILTER = QT_TRANSLATE_NOOP(
    "MainWindow", "Photos (*.jpg *.jpeg *.png *.tif *.tiff *.bmp *.webp)"
)
PROJECT_FILTER = QT_TRANSLATE_NOOP("MainWindow", "Projects (*.json)")


def qimage_from_bgr(bgr: np.ndarray) -> QImage:
    """A QImage owning a copy of an (H, W, 3) uint8 BGR array."""
    h, w = bgr.shape[:2]
    bgr = np.ascontiguousarray(bgr)
    return QImage(bgr.data, w, h, 3 * w, QImage.Format_BGR888).copy()


class DocumentMixin:
    """Open a photo or a project, show a located photo, save, ask before discarding."""

    def open_dialog(self) -> None:
        filters = ";;".join(
            (
                translate("MainWindow", IMAGE_FILTER),
                translate("MainWindow", PROJECT_FILTER),
                translate("MainWindow", "All files (*)"),
            )
        )
        path = self.prompts.open_path(
            translate("MainWindow", "Open a photo or a project"), self.last_folder(), filters
        )
        if path:
            self.open_path(path)

    def open_path(self, path) -> bool:
        """Open a project (.json) or a photo. Asks before discarding unsaved changes."""
        path = Path(path)
        if not self.maybe_discard():
            return False
        try:
            doc = document.open_document(path)  # the one "open a photo or a project"
        except (document.DocumentError, OSError) as err:
            self.prompts.error(
                translate("MainWindow", "Cannot open {name}: {reason}").format(
                    name=path.name, reason=err
                )
            )
            return False
        project, image_file, warnings = doc.project, doc.image, doc.warnings
        if project.photos:
            # the window edits one photo; showing only photo 0 of a several-photo project
            # would hide marks and let a save look complete when it is not
            self.prompts.error(
                translate(
                    "MainWindow",
                    "{name} holds {n} photos of one scene; this version of the window opens "
                    "one-photo projects only: measure it with 'sv3dvision measure {name}'",
                ).format(name=path.name, n=len(project.photos) + 1)
            )
            return False
        project_path = None if doc.path is None else doc.path.resolve()
        self._set_document(project, image_file, project_path, warnings)
        self._add_recent(path)
        self.guard.document_opened()  # a missing photo: ask to locate it (SHA-256 checked)
        if self.auto_extract_wanted(doc):
            self.run_auto_extract(self.auto_panel.params(), missing_axes(project))
        return True

    def auto_extract_wanted(self, doc: document.Document) -> bool:
        """Whether opening ``doc`` extracts lines for the directions it lacks: the setting
        for a photo (or a project without any line; on by default), the other for a
        project that has lines (off by default: what was drawn is what is shown); never
        without a readable photo or a missing direction."""
        project = doc.project
        if doc.image is None or not missing_axes(project):
            return False
        if self.auto_extract_on_open is not None:
            return bool(self.auto_extract_on_open)
        has_lines = any(project.vanishing_lines.get(a) for a in AXES)
        if doc.path is None or not has_lines:
            return setting_on(self.settings, AUTO_PHOTO, True)
        return setting_on(self.settings, AUTO_PROJECT, False)

    def _set_document(self, project, image_file, project_path, warnings) -> None:
        # imported here, not at start-up: the solver pulls in scipy.stats (~0.7 s), which
        # need not delay the window from appearing
        from ...app.lens import document_solver
        from ...model.controller import Controller

        if self._unsubscribe is not None:
            self._unsubscribe()
        self.extractor.cancel()
        # a project stating no lens is solved with its photo's (app.lens), as by measure
        solver = document_solver(lambda: self.image_file)
        self.controller = Controller(project, auto_solve=False, solver=solver)
        self._unsubscribe = self.controller.subscribe(self._on_change)
        self.project_path = project_path
        self.image_file = image_file
        self.load_warnings = warnings
        self._line_cache = {}
        self.canvas.set_image(None if image_file is None else qimage_from_bgr(image_file.bgr()))
        self.hint.setVisible(image_file is None)
        self.canvas.setVisible(image_file is not None)
        if image_file is None:
            self.hint.setText(
                translate(
                    "MainWindow",
                    "The photo of this project cannot be shown (see the warning above).",
                )
            )
        self._show_banner()
        self.evidence.show_image(image_file, project_path, warnings)
        self.camera_panel.set_exif(
            image_file.exif if image_file else None,
            project.image.width or 0,
            project.image.height or 0,
        )
        self._refresh_lines()
        self._refresh_solution()
        self._attach_measuring(image_file)
        compact_rows(self)  # the table is made with the first document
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
        self._show_banner()
        self.evidence.show_image(image_file, self.project_path, self.load_warnings)
        self._line_cache = {}
        self._refresh_lines()
        self._refresh_solution()
        self._attach_measuring(image_file)

    def banner_findings(self) -> list:
        """What the banner over the photo shows: the load warnings in the one order of
        :func:`sv3dvision.app.findings.warning_list` (the same list the report and
        ``measure`` give), with the integrity finding from the two hashes when the load
        warnings carry none."""
        if self.controller is None:
            return []
        image = self.controller.project.image
        found = None if self.image_file is None else self.image_file.sha256
        integrity = findings.integrity_problem(Path(image.path).name, image.sha256, found)
        return findings.warning_list(self.load_warnings, integrity=integrity)

    def _show_banner(self) -> None:
        shown = self.banner_findings()
        self.banner.setText(
            "\n".join(
                translate("MainWindow", "⚠ {message}").format(message=problem_text(p))
                for p in shown
            )
        )
        self.banner.setVisible(bool(shown))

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
        suggestion = self.project_path or image.with_name(image.stem + ".project.json")
        # the replacement is confirmed below, naming the file (also when ".json" was added)
        path = self.prompts.save_path(
            translate("MainWindow", "Save the project"),
            str(suggestion),
            translate("MainWindow", PROJECT_FILTER),
        )
        if not path:
            return False
        if not path.lower().endswith(".json"):
            path += ".json"
        own = (
            self.project_path is not None
            and Path(path).resolve() == Path(self.project_path).resolve()
        )
        if (
            not own
            and exports.existing_files([path])
            and not self.prompts.confirm_replace([Path(path)])
        ):
            return False
        return self.save_to(Path(path))

    def save_to(self, path: Path) -> bool:
        """Write the project atomically to ``path`` (never over the photo)."""
        path = Path(path)
        image = Path(self.controller.project.image.path)
        if image.exists() and path.exists() and path.resolve() == image.resolve():
            self.prompts.error(
                translate("MainWindow", "Refusing to write the project over the photo.")
            )
            return False
        try:
            save_project(self.controller.project, path)
        except (OSError, ValueError, ProjectError) as err:
            self.prompts.error(
                translate("MainWindow", "Cannot save {path}: {reason}").format(
                    path=path, reason=err
                )
            )
            return False
        self.project_path = path.resolve()
        self.controller.mark_saved()
        self.evidence.show_image(self.image_file, self.project_path, self.load_warnings)
        self._add_recent(path)
        self._update_title()
        self.statusBar().showMessage(
            translate("MainWindow", "Saved {path}").format(path=path), 4000
        )
        return True

    def maybe_discard(self) -> bool:
        """True when the current project may be closed (saved, discarded or clean)."""
        if self.controller is None or not self.controller.dirty:
            return True
        answer = self.prompts.unsaved_changes()
        if answer == "save":
            return self.save()
        return answer == "discard"
