"""File > Export and File > Report from the window: the same io functions as
``sv3dvision export`` and ``sv3dvision report`` (sv3dvision/cli/export.py, cli/report.py),
run on the current project and solution, the slow part off the GUI thread.

* :data:`EXPORTS` — the menu entries: (label, format, level, file filter).
* :func:`export_files` — builds one export in memory (thread-safe: numpy/cv2 only, no Qt);
  :func:`write_confirmed` writes it on the GUI thread by the output rule
  (sv3dvision.app.outputs), after :func:`confirm_replace_dialog` named every existing file
  it replaces (never the photo or the project file).
* :func:`report_content` — the report's HTML and figures (thread-safe); the PDF itself is
  laid out by :func:`sv3dvision.ui.report_pdf.write_pdf` on the GUI thread (QTextDocument).
* :class:`Job` — runs a function in a Python thread and delivers its result (or the
  exception it raised) on the GUI thread.
* :class:`ReportDialog` — case / title / examiner fields.
* :class:`FacesPanel` — the proposed faces with a tick box each; ticked faces are exported
  and shown in 3-D.
"""

from __future__ import annotations

import importlib
import threading
from pathlib import Path

import numpy as np
from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QLabel,
    QLineEdit,
    QListWidget,
    QListWidgetItem,
    QVBoxLayout,
    QWidget,
)

# ExportRefused, check_solution: used by the window as exports.*
from ..app.export import ExportRefused, check_solution, export_contents, write_export  # noqa: F401
from ..app.outputs import FILE, OutputRefused, plan_outputs
from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..io.atomic import output_kind, resolved
from ..io.export_scene import ExportError

# (menu label, format, level, file-dialog filter); the label is shown as
# translate("Exports", label)
EXPORTS = (
    (
        QT_TRANSLATE_NOOP("Exports", "VRML 2.0, wireframe (.wrl)…"),
        "wrl",
        "wireframe",
        "VRML (*.wrl)",
    ),
    (QT_TRANSLATE_NOOP("Exports", "VRML 2.0, shaded (.wrl)…"), "wrl", "shaded", "VRML (*.wrl)"),
    (QT_TRANSLATE_NOOP("Exports", "VRML 2.0, textured (.wrl)…"), "wrl", "textured", "VRML (*.wrl)"),
    (QT_TRANSLATE_NOOP("Exports", "glTF binary (.glb)…"), "glb", "textured", "glTF binary (*.glb)"),
    (QT_TRANSLATE_NOOP("Exports", "glTF (.gltf)…"), "gltf", "textured", "glTF (*.gltf)"),
    (QT_TRANSLATE_NOOP("Exports", "OBJ + MTL (.obj)…"), "obj", "textured", "Wavefront OBJ (*.obj)"),
    (QT_TRANSLATE_NOOP("Exports", "PLY (.ply)…"), "ply", "shaded", "PLY (*.ply)"),
    (QT_TRANSLATE_NOOP("Exports", "Measurements as CSV (.csv)…"), "csv", None, "CSV (*.csv)"),
    (
        QT_TRANSLATE_NOOP("Exports", "Measurements as CSV, local number format (.csv)…"),
        "csv",
        "locale",  # the decimal separator of the language in use (app.translate)
        "CSV (*.csv)",
    ),
    (
        QT_TRANSLATE_NOOP("Exports", "Whole solution as JSON (.json)…"),
        "json",
        None,
        "JSON (*.json)",
    ),
)


def protected_inputs(project, project_path) -> dict:
    """What no export, report or Save As may write over: {label: path}."""
    return {"photo": project.image.path, "project file": project_path}


def refusal(out: Path, protected: dict) -> str | None:
    """Why ``out`` cannot be written at all (the photo, the project file, a folder, a
    missing folder), or None. An existing file is not refused here: it is confirmed."""
    try:
        plan_outputs([out], protected, force=True, keep_projects=True)
    except OutputRefused as err:
        return str(err)
    return None


def existing_files(paths) -> list[Path]:
    """The paths that hold a regular file already (replacing them needs a confirmation)."""
    return [Path(p) for p in paths if output_kind(p) == FILE]


def confirm_replace_dialog(parent, paths: list[Path]) -> bool:
    """Ask before replacing existing files, naming each (a modal question)."""
    from PySide6.QtWidgets import QMessageBox

    names = "\n".join(str(p) for p in paths[:12]) + (
        "\n" + translate("Exports", "… and %n more", None, len(paths) - 12)
        if len(paths) > 12
        else ""
    )
    box = QMessageBox(
        QMessageBox.Warning,
        "sv3dvision",
        translate("Exports", "Replace %n existing file(s)?", None, len(paths))
        if len(paths) > 1
        else translate("Exports", "Replace the existing file {name}?").format(
            name=Path(paths[0]).name
        ),
        QMessageBox.Yes | QMessageBox.Cancel,
        parent,
    )
    box.setInformativeText(names)
    box.button(QMessageBox.Yes).setText(translate("Exports", "Replace"))
    box.setDefaultButton(QMessageBox.Cancel)
    return box.exec() == QMessageBox.Yes


def write_confirmed(
    files: list[tuple[Path, bytes]], protected: dict, confirm, confirmed=()
) -> list[Path] | None:
    """Write an export's ``files`` (from :func:`export_files`) as one set, by the output
    rule. Existing files not already ``confirmed`` are named to ``confirm(paths) -> bool``
    first; None when it declines (nothing written). Raises OutputRefused / OSError."""
    done = {resolved(p) for p in confirmed}
    ask = [p for p in existing_files(p for p, _ in files) if resolved(p) not in done]
    if ask and not confirm(ask):
        return None
    return write_export(files, protected, force=True)


def export_files(
    project,
    solution,
    image_rgb: np.ndarray | None,
    fmt: str,
    level: str | None,
    out: Path,
    faces=None,
    input_info: dict | None = None,
    title: str = "",
) -> tuple[list[tuple[Path, bytes]], list[str]]:
    """The export ``fmt`` of ``solution`` to ``out``, built in memory, not written: (every
    file as (path, bytes), the model last; warnings). See :func:`write_confirmed`.

    project : a copy (the GUI keeps editing its own). image_rgb : (H, W, 3) uint8 RGB photo
    as displayed, or None. faces : list of core.faces.Face (the ticked ones), or None for
    the project's or the proposed ones (as the command line does). Raises ExportRefused.
    """
    return export_contents(
        project,
        solution,
        image_rgb,
        fmt,
        level,
        out,
        faces=faces,
        input_info=input_info,
        title=title,
    )


def report_content(
    project,
    solution,
    image_file,
    case: str,
    title: str,
    examiner: str,
    figure_width_px: int,
    *,
    project_path=None,
    project_sha256: str | None = None,
    problems=(),
):
    """The report of ``solution`` (HTML + figures), as ``sv3dvision report`` builds it.
    ``project_path`` and ``project_sha256`` (None: not saved as reported) fill the
    reproducibility block; ``problems`` are the load findings to put first."""
    from ..app.report import CaseInfo, ImageInfo, Reproduction, build_report

    if solution is None:
        raise ExportRefused("there is no solution yet (wait for the solve to finish)")
    info = ImageInfo(
        Path(project.image.path).name,
        int(project.image.width or 0),
        int(project.image.height or 0),
        project.image.sha256,
        None if image_file is None else image_file.sha256,
    )
    return build_report(
        project,
        solution,
        None if image_file is None else image_file.bgr(),
        info,
        CaseInfo(case, title, examiner),
        problems=list(problems),
        reproduction=Reproduction(
            "" if project_path is None else str(project_path), project_sha256
        ),
        figure_width_px=figure_width_px,
    )


def user_message(err: BaseException) -> str:
    """One line for the status bar / error box."""
    if isinstance(err, OutputRefused):
        return str(err)
    if isinstance(err, OSError):
        return f"cannot write {err.filename or ''} ({err.strerror or err})".replace(" ()", "")
    if isinstance(err, (ExportRefused, ExportError)):
        return str(err)
    return f"unexpected error ({type(err).__name__}: {err}); please report it"


def _preload_job_modules() -> None:
    """Import on the GUI thread what the export and report jobs import lazily.

    A module's first import on a worker thread while the GUI thread renders the 3-D view was
    seen to deadlock (the extraction's scipy.sparse import hung ``gui --screenshot`` in 3 runs
    of 14); a job then only finds modules already loaded. scipy.stats (~0.3 s, once) is for
    the Student quantiles of repeated takes in the report."""
    for name in (
        "scipy.stats",
        "sv3dvision.io.export_gltf",
        "sv3dvision.io.export_mesh",
        "sv3dvision.io.export_scene",
        "sv3dvision.io.export_tables",
        "sv3dvision.io.export_vrml",
        "sv3dvision.app.report",
    ):
        importlib.import_module(name)


class Job(QObject):
    """``Job(fn).start()`` runs ``fn()`` in a Python thread; ``done(result)`` is emitted on
    the GUI thread with its return value, or with the exception it raised."""

    done = Signal(object)

    def __init__(self, fn, parent: QObject | None = None):
        super().__init__(parent)
        self._fn = fn
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        _preload_job_modules()
        self._thread = threading.Thread(target=self._run, name="sv3dvision-export", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        try:
            result = self._fn()
        except BaseException as err:  # delivered to the GUI thread, shown there
            result = err
        self.done.emit(result)  # queued: the Job lives on the GUI thread

    def wait(self, timeout_s: float | None = None) -> bool:
        if self._thread is not None:
            self._thread.join(timeout_s)
            return not self._thread.is_alive()
        return True

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()


class ReportDialog(QDialog):
    """Case identifier, report title and examiner for the report's first page."""

    def __init__(self, case: str = "", title: str = "", examiner: str = "", parent=None):
        super().__init__(parent)
        self.setWindowTitle(translate("ReportDialog", "Report"))
        self.case = QLineEdit(case, self)
        self.title = QLineEdit(title, self)
        self.examiner = QLineEdit(examiner, self)
        self.case.setPlaceholderText(translate("ReportDialog", "e.g. 2024-0173"))
        self.title.setPlaceholderText(
            translate("ReportDialog", "e.g. Height of the person in photo 12")
        )
        self.examiner.setPlaceholderText(translate("ReportDialog", "name of the examiner"))
        form = QFormLayout(self)
        form.addRow(translate("ReportDialog", "Case"), self.case)
        form.addRow(translate("ReportDialog", "Title"), self.title)
        form.addRow(translate("ReportDialog", "Examiner"), self.examiner)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel, self)
        buttons.button(QDialogButtonBox.Ok).setText(translate("ReportDialog", "Choose the PDF…"))
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)
        self.setMinimumWidth(420)

    def fields(self) -> tuple[str, str, str]:
        return self.case.text().strip(), self.title.text().strip(), self.examiner.text().strip()


class FacesPanel(QWidget):
    """The planar faces: the ones the project records (confirmed by the user, saved with
    the project) and the ones proposed from the solution (floor, main walls, area
    polygons), each with a tick box. Ticked faces are exported and drawn in 3-D.

    While the project records no face, every proposal is ticked (what the command line
    exports). Ticking or unticking any face records the ticked ones in the project, an
    undoable edit saved with it: a polygon of points as its points, the floor or a wall
    (bounded by the photo, not by points) as a proposal kept by its id and rebuilt from
    the solution at each export. From then on the exports write exactly the recorded faces.
    """

    changed = Signal()
    record = Signal(list)  # core.faces.Face of the faces to record

    def __init__(self, parent=None):
        super().__init__(parent)
        self.faces: list = []
        self.recorded_ids: set[str] = set()
        self.list = QListWidget(self)
        self.list.setTextElideMode(Qt.ElideMiddle)  # a long name keeps its start and its end
        self.list.setAlternatingRowColors(True)  # two lines an entry: where each ends shows
        self.list.setToolTip(
            translate(
                "FacesPanel",
                "Planar faces recorded in the project and proposed from the points "
                "and the area measurements; tick or untick one to choose what is "
                "exported and shown in 3-D (recorded in the project, undoable)",
            )
        )
        self.caption = QLabel(self)
        self.caption.setWordWrap(True)
        self.caption.setStyleSheet("color: #aaa;")
        lay = QVBoxLayout(self)
        lay.setContentsMargins(4, 2, 4, 2)
        title = QLabel(
            translate("FacesPanel", "Faces: the ticked ones are exported and shown in 3-D"), self
        )
        title.setWordWrap(True)  # the dock is narrow; the 3-D view needs the width
        lay.addWidget(title)
        lay.addWidget(self.list, 1)
        lay.addWidget(self.caption)
        self.list.itemChanged.connect(self._ticked)
        self.set_faces([], translate("FacesPanel", "no solution yet"))

    def set_faces(self, faces: list, why_none: str = "", recorded: list | None = None) -> None:
        """``faces``: the proposals; ``recorded``: the project's faces (core Faces), listed
        first, ticked; a proposal with a recorded face's id is that face."""
        recorded = list(recorded or [])
        self.recorded_ids = {f.id for f in recorded}
        self.faces = recorded + [f for f in faces if f.id not in self.recorded_ids]
        self.list.blockSignals(True)
        self.list.clear()
        for face in self.faces:
            n = len(face.points) if face.points else len(face.vertices)
            recorded_face = face.id in self.recorded_ids
            # the name on a line of its own, the details below it: the dock beside the 3-D
            # view is narrow, and a name cut off is no use (the tooltip has it all)
            details = (
                translate("FacesPanel", "{kind}, %n corners, recorded", None, n)
                if recorded_face
                else translate("FacesPanel", "{kind}, %n corners, proposed", None, n)
            ).format(kind=translate("FacesPanel", face.kind))
            item = QListWidgetItem(f"{face.id}\n{details}")
            item.setData(Qt.UserRole, face.id)
            item.setFlags(Qt.ItemIsEnabled | Qt.ItemIsUserCheckable | Qt.ItemIsSelectable)
            if not face.points:
                tip = translate(
                    "FacesPanel",
                    "{face}: {details}\nbounded by the photo's extent and the solved points; "
                    "recorded by its id, its outline follows the solution",
                )
            else:
                tip = translate("FacesPanel", "{face}: {details}\ncorners: {corners}")
            tip = tip.format(face=face.id, details=details, corners=", ".join(face.points or ()))
            item.setToolTip(tip)
            item.setCheckState(Qt.Checked if self._is_ticked(face) else Qt.Unchecked)
            self.list.addItem(item)
        self.list.blockSignals(False)
        self.caption.setText(
            "" if self.faces else (why_none or translate("FacesPanel", "no face can be proposed"))
        )
        self.changed.emit()

    def _is_ticked(self, face) -> bool:
        return face.id in self.recorded_ids if self.recorded_ids else True

    def confirmed(self) -> list:
        return [f for f in self.faces if self._is_ticked(f)]

    def set_ticked(self, face_id: str, on: bool) -> None:
        for i in range(self.list.count()):
            item = self.list.item(i)
            if item.data(Qt.UserRole) == face_id:
                item.setCheckState(Qt.Checked if on else Qt.Unchecked)

    def _ticked(self, item: QListWidgetItem) -> None:
        # the boxes as they are now (the project may not have caught up with earlier ticks)
        on = {
            self.list.item(i).data(Qt.UserRole)
            for i in range(self.list.count())
            if self.list.item(i).checkState() == Qt.Checked
        }
        self.record.emit([f for f in self.faces if f.id in on])


# the kinds of face (core.faces), shown as translate("FacesPanel", kind)
_FACE_KINDS = (
    QT_TRANSLATE_NOOP("FacesPanel", "floor"),
    QT_TRANSLATE_NOOP("FacesPanel", "horizontal"),
    QT_TRANSLATE_NOOP("FacesPanel", "wall_X"),
    QT_TRANSLATE_NOOP("FacesPanel", "wall_Y"),
    QT_TRANSLATE_NOOP("FacesPanel", "vertical"),
    QT_TRANSLATE_NOOP("FacesPanel", "plane"),
)
