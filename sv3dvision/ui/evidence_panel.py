"""The evidence panel: what the photo is (file, size, EXIF camera, SHA-256).

The SHA-256 is the one io computed over the exact file bytes the pixels were decoded from;
the photo is only ever read. Warnings from loading (image missing, changed since the
project was made) are shown here in red too.
"""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QFormLayout, QLabel, QWidget

from .formatting import UNKNOWN, file_size


def _label(text: str = UNKNOWN) -> QLabel:
    label = QLabel(text)
    label.setTextInteractionFlags(Qt.TextSelectableByMouse)
    label.setWordWrap(True)
    return label


class EvidencePanel(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.fields = {
            k: _label()
            for k in (
                "file",
                "folder",
                "size",
                "pixels",
                "camera",
                "lens",
                "focal",
                "sha256",
                "project",
                "warnings",
            )
        }
        self.fields["sha256"].setStyleSheet("font-family: monospace;")
        form = QFormLayout(self)
        for key, title in (
            ("file", "File"),
            ("folder", "Folder"),
            ("size", "File size"),
            ("pixels", "Image"),
            ("camera", "Camera (EXIF)"),
            ("lens", "Lens"),
            ("focal", "Focal (EXIF)"),
            ("sha256", "SHA-256"),
            ("project", "Project"),
            ("warnings", "Warnings"),
        ):
            form.addRow(title, self.fields[key])

    def show_image(self, image_file, project_path=None, warnings=()) -> None:
        f = self.fields
        if image_file is None:
            for label in f.values():
                label.setText(UNKNOWN)
        else:
            ex = image_file.exif
            f["file"].setText(image_file.path.name)
            f["folder"].setText(str(image_file.path.parent))
            f["size"].setText(file_size(len(image_file.data)))
            f["pixels"].setText(
                f"{image_file.width} × {image_file.height} px"
                + (f", EXIF orientation {ex.orientation}" if ex.orientation != 1 else "")
            )
            f["camera"].setText(ex.camera_model or "not recorded")
            f["lens"].setText(ex.lens_model or "not recorded")
            parts = []
            if ex.focal_length_mm:
                parts.append(f"{ex.focal_length_mm:g} mm")
            if ex.focal_length_35mm:
                parts.append(f"{ex.focal_length_35mm:g} mm (35 mm equiv.)")
            est = ex.focal_px_estimate(image_file.width, image_file.height)
            if est is not None:
                parts.append(f"≈ {est[0]:.0f} px")
            f["focal"].setText(", ".join(parts) or "not recorded")
            # wrap the 64 hex digits in two lines of 32
            f["sha256"].setText(image_file.sha256[:32] + "\n" + image_file.sha256[32:])
        f["project"].setText(str(project_path) if project_path else "not saved yet")
        f["warnings"].setText("\n".join(f"{w.message}" for w in warnings) if warnings else "none")
        f["warnings"].setStyleSheet("color: #e05040;" if warnings else "")
