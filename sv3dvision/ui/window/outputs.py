"""File > Export and File > Report: ask where, refuse to write over the photo or the
project, write in a worker thread, say in the status bar when it is done, and record what
left the program in the audit log.

A mixin of :class:`~sv3dvision.ui.window.shell.MainWindow`; what is written is what
``sv3dvision export`` / ``sv3dvision report`` write (:mod:`sv3dvision.ui.exports`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

from ...app import document
from ...app.translate import translate
from .. import exports


class OutputsMixin:
    """Exports and the report."""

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
            self.statusBar().showMessage(
                translate("MainWindow", "An export is still being written; wait for it."), 6000
            )
            return True
        return False

    def export_dialog(self, fmt: str, level: str | None, file_filter: str) -> bool:
        """File > Export > …: ask where, then :meth:`export_to`."""
        if self.controller is None or self._busy_exporting():
            return False
        suffix = f".{level}.wrl" if fmt == "wrl" and level != "textured" else f".{fmt}"
        path = self.prompts.save_path(
            translate("MainWindow", "Export ({format})").format(format=fmt),
            self._suggest(suffix),
            file_filter,
        )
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
            self.prompts.error(
                translate("MainWindow", "Cannot export: {reason}").format(reason=why)
            )
            return False
        if exports.existing_files([out]) and not self.prompts.confirm_replace([out]):
            return False
        project, solution = c.project.copy(), c.solution
        rgb = None
        if self.image_file is not None and fmt not in ("csv", "json") and level != "wireframe":
            rgb = np.ascontiguousarray(self.image_file.bgr()[..., ::-1])
        info = document.input_block(
            project, self.image_file, self.project_path, unsaved_changes=c.dirty
        )

        def work():
            # faces None: the project's recorded faces, else the proposals -- exactly what the
            # command line exports (the faces panel records every tick in the project)
            faces = None
            return exports.export_files(
                project,
                solution,
                rgb,
                fmt,
                level,
                out,
                faces,
                info,
                title=Path(project.image.path).name,
            )

        self.settings.setValue("export_folder", str(out.parent))
        self._start_job(work, lambda result: self._export_done(out, fmt, result, confirmed=[out]))
        self.statusBar().showMessage(
            translate("MainWindow", "Exporting {name}…").format(name=out.name)
        )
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
                files = exports.write_confirmed(
                    contents, self._protected(), self.prompts.confirm_replace, confirmed
                )
            except Exception as err:  # noqa: BLE001 - every failure is one message
                result = err
            else:
                if files is None:
                    self.statusBar().showMessage(
                        translate(
                            "MainWindow", "Export of {name} cancelled: nothing written"
                        ).format(name=out.name),
                        6000,
                    )
                    return
        if isinstance(result, BaseException):
            self.statusBar().clearMessage()
            self.prompts.error(
                translate("MainWindow", "Cannot export {name}: {reason}").format(
                    name=out.name, reason=exports.user_message(result)
                )
            )
            return
        self._audit("export", files, format=fmt)
        if warnings:
            text = translate(
                "MainWindow", "Exported {n} file(s): {path} ({count} warning(s): {first})"
            ).format(n=len(files), path=out, count=len(warnings), first=warnings[0])
        else:
            text = translate("MainWindow", "Exported {n} file(s): {path}").format(
                n=len(files), path=out
            )
        self.statusBar().showMessage(text, 10000)
        self.last_export = (files, warnings)

    def report_dialog(self) -> bool:
        """File > Report: the case fields, then where to write the PDF."""
        if self.controller is None or self._busy_exporting():
            return False
        fields = self.prompts.report_fields(*self.report_fields)
        if fields is None:
            return False
        self.report_fields = fields
        path = self.prompts.save_path(
            translate("MainWindow", "Write the report"),
            self._suggest(".report.pdf"),
            translate("MainWindow", "PDF (*.pdf)"),
        )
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
            why = translate("MainWindow", "there is no solution yet (wait for the solve to finish)")
        if why is not None:
            self.prompts.error(
                translate("MainWindow", "Cannot write the report: {reason}").format(reason=why)
            )
            return False
        if exports.existing_files([out]) and not self.prompts.confirm_replace([out]):
            return False
        from ..report_pdf import printable_width_px

        project, solution, image_file = c.project.copy(), c.solution, self.image_file
        width = printable_width_px()
        sha, problems = self._report_provenance()
        self.settings.setValue("export_folder", str(out.parent))
        path = self.project_path
        self._start_job(
            lambda: exports.report_content(
                project,
                solution,
                image_file,
                case,
                title,
                examiner,
                width,
                project_path=path,
                project_sha256=sha,
                problems=problems,
            ),
            lambda result: self._report_done(out, case, result),
        )
        self.statusBar().showMessage(
            translate("MainWindow", "Writing the report {name}…").format(name=out.name)
        )
        return True

    def _report_provenance(self) -> tuple[str | None, list]:
        """The SHA-256 of the project file for the reproducibility block, and the findings
        to put first in the report (the load warnings; the report adds the integrity
        check). The hash names the file only when what is reported is what it holds: a
        project never saved, or with unsaved changes, has none, and the report says why."""
        from ...core.problems import Problem
        from ...io.audit_log import file_sha256

        problems = list(self.load_warnings)
        c = self.controller
        if self.project_path is None:
            sha = None
            problems.append(
                Problem(
                    "project_not_saved",
                    translate(
                        "MainWindow",
                        "the project has not been saved: save it and write the report "
                        "again so that the numbers can be reproduced from its file",
                    ),
                    "project",
                    "warning",
                )
            )
        elif c.dirty:
            sha = None
            problems.append(
                Problem(
                    "project_unsaved_changes",
                    translate(
                        "MainWindow",
                        "the project has changes not saved in {name}: save it and write "
                        "the report again so that the SHA-256 names the file the numbers "
                        "come from",
                    ).format(name=Path(self.project_path).name),
                    "project",
                    "warning",
                )
            )
        else:
            sha = file_sha256(self.project_path)
        return sha, problems

    def _report_done(self, out: Path, case: str, result) -> None:
        from ..report_pdf import write_pdf

        try:
            if isinstance(result, BaseException):
                raise result
            write_pdf(result, out, footer=case or Path(self.controller.project.image.path).name)
        except Exception as err:  # noqa: BLE001 - every failure is one message, not a crash
            self._job_finished()
            self.statusBar().clearMessage()
            self.prompts.error(
                translate("MainWindow", "Cannot write the report {name}: {reason}").format(
                    name=out.name, reason=exports.user_message(err)
                )
            )
            return
        self._job_finished()
        self._audit("report", [out], case=case)
        self.statusBar().showMessage(
            translate("MainWindow", "Report written: {path}").format(path=out), 10000
        )

    def _audit(self, event: str, outputs, **extra) -> None:
        """What left the program, as the command line records it (never fails the export)."""
        from ...io import audit_log

        c = self.controller
        problem = audit_log.record(
            event,
            source="gui",
            outputs=[str(Path(f).resolve()) for f in outputs],
            project_file=None if self.project_path is None else str(self.project_path),
            unsaved_changes=c.dirty,
            inputs=audit_log.inputs_summary(c.project),
            results=None if c.solution is None else audit_log.results_summary(c.solution.as_dict()),
            **extra,
        )
        if problem:
            self.statusBar().showMessage(
                translate("MainWindow", "⚠ {message}").format(message=problem), 8000
            )
