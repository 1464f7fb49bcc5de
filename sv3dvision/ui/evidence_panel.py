"""The evidence panel: what the photo is (file, size, EXIF camera, SHA-256).

The SHA-256 is the one io computed over the exact file bytes the pixels were decoded from;
the photo is only ever read. Warnings from loading (image missing, changed since the
project was made) are shown here in red too.
"""

from __future__ import annotations

import os
from pathlib import Path

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFormLayout, QLabel, QWidget

from ..app.findings import problem_text
from ..app.translate import QT_TRANSLATE_NOOP, translate
from .formatting import UNKNOWN, file_size

TITLES = (
    ("file", QT_TRANSLATE_NOOP("EvidencePanel", "File")),
    ("folder", QT_TRANSLATE_NOOP("EvidencePanel", "Folder")),
    ("size", QT_TRANSLATE_NOOP("EvidencePanel", "File size")),
    ("pixels", QT_TRANSLATE_NOOP("EvidencePanel", "Image")),
    ("camera", QT_TRANSLATE_NOOP("EvidencePanel", "Camera (EXIF)")),
    ("lens", QT_TRANSLATE_NOOP("EvidencePanel", "Lens")),
    ("focal", QT_TRANSLATE_NOOP("EvidencePanel", "Focal (EXIF)")),
    ("sha256", QT_TRANSLATE_NOOP("EvidencePanel", "SHA-256")),
    ("project", QT_TRANSLATE_NOOP("EvidencePanel", "Project")),
    ("warnings", QT_TRANSLATE_NOOP("EvidencePanel", "Warnings")),
)


def shown_path(path) -> Path:
    """``path`` as the panel shows it: absolute and normalised (symbolic links and ``..``
    resolved, so ``a/b/../../c`` is shown as the folder the file is really in)."""
    try:
        return Path(path).resolve()
    except (OSError, RuntimeError):  # a loop of links: at least absolute and without ..
        return Path(os.path.normpath(os.path.abspath(path)))


def _label(text: str = UNKNOWN) -> QLabel:
    label = QLabel(text)
    label.setTextInteractionFlags(Qt.TextSelectableByMouse)
    label.setWordWrap(True)
    return label


class EvidencePanel(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.fields = {k: _label() for k, _ in TITLES}
        self.fields["sha256"].setStyleSheet("font-family: monospace;")
        form = QFormLayout(self)
        # long paths and hashes wrap rather than widen the dock (small screens)
        form.setRowWrapPolicy(QFormLayout.WrapLongRows)
        for key, title in TITLES:
            form.addRow(translate("EvidencePanel", title), self.fields[key])

    def show_image(self, image_file, project_path=None, warnings=()) -> None:
        f = self.fields
        not_recorded = translate("EvidencePanel", "not recorded")
        if image_file is None:
            for label in f.values():
                label.setText(UNKNOWN)
        else:
            ex = image_file.exif
            path = shown_path(image_file.path)
            f["file"].setText(path.name)
            f["folder"].setText(str(path.parent))
            f["size"].setText(file_size(len(image_file.data)))
            size = translate("EvidencePanel", "{width} × {height} px").format(
                width=image_file.width, height=image_file.height
            )
            if ex.orientation != 1:
                size = translate("EvidencePanel", "{size}, EXIF orientation {n}").format(
                    size=size, n=ex.orientation
                )
            f["pixels"].setText(size)
            f["camera"].setText(ex.camera_model or not_recorded)
            f["lens"].setText(ex.lens_model or not_recorded)
            parts = []
            if ex.focal_length_mm:
                parts.append(f"{ex.focal_length_mm:g} mm")
            if ex.focal_length_35mm:
                parts.append(
                    translate("EvidencePanel", "{mm} mm (35 mm equiv.)").format(
                        mm=f"{ex.focal_length_35mm:g}"
                    )
                )
            est = ex.focal_px_estimate(image_file.width, image_file.height)
            if est is not None:
                parts.append(f"≈ {est[0]:.0f} px")
            f["focal"].setText(", ".join(parts) or not_recorded)
            # wrap the 64 hex digits in two lines of 32
            f["sha256"].setText(image_file.sha256[:32] + "\n" + image_file.sha256[32:])
        f["project"].setText(
            str(shown_path(project_path))
            if project_path
            else translate("EvidencePanel", "not saved yet")
        )
        f["warnings"].setText(
            "\n".join(problem_text(w) for w in warnings)
            if warnings
            else translate("EvidencePanel", "none")
        )
        f["warnings"].setStyleSheet("color: #e05040;" if warnings else "")
