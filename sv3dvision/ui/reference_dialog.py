"""The reference distance dialog: two points, the known length, its σ and where it comes from.

Length and σ are :class:`~sv3dvision.ui.quantity_entry.QuantityEntry` fields (``.`` or
``,``, units m, cm, mm, ft, in, the value understood shown live); nothing is pre-filled for a
new reference, so Enter cannot accept a length nobody typed. OK stays disabled until both
are valid and the points differ. A length outside 1 mm – 1 km is a warning shown in the
dialog, not a refusal (:func:`sv3dvision.app.reference_checks.range_warning`).
"""

from __future__ import annotations

from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QLabel,
    QLayout,
    QWidget,
)

from ..app.reference_checks import range_warning
from ..app.translate import QT_TRANSLATE_NOOP, translate
from ..model.project import Reference
from .quantity_entry import QuantityEntry

__all__ = ["ReferenceDialog", "SOURCE_SUGGESTIONS", "MAX_SOURCE_CHARS"]

MAX_SOURCE_CHARS = 500  # the project schema's limit
SOURCE_SUGGESTIONS = (
    QT_TRANSLATE_NOOP("ReferenceDialog", "tape measure on site"),
    QT_TRANSLATE_NOOP("ReferenceDialog", "laser distance meter on site"),
    QT_TRANSLATE_NOOP("ReferenceDialog", "manufacturer's specification"),
    QT_TRANSLATE_NOOP("ReferenceDialog", "building plan"),
    QT_TRANSLATE_NOOP("ReferenceDialog", "standard dimension (not measured)"),
)


class ReferenceDialog(QDialog):
    """Two points, the known length, its σ and its source; :meth:`reference` gives the
    :class:`~sv3dvision.model.project.Reference` in metres. ``length``/``sigma`` (m) and
    ``source`` pre-fill it when an existing reference is edited."""

    def __init__(
        self,
        point_names: list[str],
        first: str | None = None,
        second: str | None = None,
        length: float | None = None,
        sigma: float | None = None,
        parent: QWidget | None = None,
        source: str = "",
    ):
        super().__init__(parent)
        self.setWindowTitle(translate("ReferenceDialog", "Reference distance"))
        self.a, self.b = QComboBox(self), QComboBox(self)
        for box, name in ((self.a, first), (self.b, second)):
            box.addItems(point_names)
            if name in point_names:
                box.setCurrentText(name)
        self.length = QuantityEntry(
            length,
            placeholder=translate("ReferenceDialog", "e.g. 0.914, 91.4 cm or 3 ft"),
            parent=self,
            empty_hint=translate(
                "ReferenceDialog", "The known length: . or , is the decimal mark; m, cm, mm, ft, in"
            ),
        )
        self.sigma = QuantityEntry(
            sigma,
            allow_zero=True,
            placeholder=translate("ReferenceDialog", "e.g. 2 mm for a tape measure"),
            parent=self,
            empty_hint=translate("ReferenceDialog", "How far the length may be off; 0 if exact"),
        )
        self.sigma.setToolTip(
            translate(
                "ReferenceDialog",
                "Standard deviation of the length: how far it may be off (2 mm for a tape, "
                "0 for an exact specification)",
            )
        )
        self.source = QComboBox(self)
        self.source.setEditable(True)
        self.source.addItem("")
        self.source.addItems([translate("ReferenceDialog", s) for s in SOURCE_SUGGESTIONS])
        self.source.setCurrentText(source)
        line = self.source.lineEdit()
        assert line is not None  # an editable combo box has one
        line.setMaxLength(MAX_SOURCE_CHARS)
        line.setPlaceholderText(translate("ReferenceDialog", "where the length comes from"))
        self.warning = QLabel(self)
        self.warning.setStyleSheet("color: #a60")
        self.warning.setWordWrap(True)
        self.error = QLabel(self)
        self.error.setStyleSheet("color: #b00")
        form = QFormLayout(self)
        # the dialog follows its messages' height (a wrapped message is never cut off)
        form.setSizeConstraint(QLayout.SizeConstraint.SetFixedSize)
        self.length.setMinimumWidth(380)
        form.addRow(translate("ReferenceDialog", "From point"), self.a)
        form.addRow(translate("ReferenceDialog", "To point"), self.b)
        form.addRow(translate("ReferenceDialog", "Length"), self.length)
        form.addRow(translate("ReferenceDialog", "σ"), self.sigma)
        form.addRow(translate("ReferenceDialog", "Source"), self.source)
        form.addRow(self.warning)
        form.addRow(self.error)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel, parent=self
        )
        self.buttons.accepted.connect(self._accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        for w in (self.length, self.sigma):
            w.changed.connect(self._update)
        self.a.currentTextChanged.connect(self._update)
        self.b.currentTextChanged.connect(self._update)
        self._update()

    def problem(self) -> str:
        """Why OK is refused now ("" when the dialog can be accepted)."""
        if self.a.currentText() == self.b.currentText():
            return translate("ReferenceDialog", "Choose two different points.")
        if self.length.metres() is None:
            return translate("ReferenceDialog", "Length: {why}").format(why=self.length.error())
        if self.sigma.metres() is None:
            return translate("ReferenceDialog", "σ: {why}").format(why=self.sigma.error())
        return ""

    def _update(self, *_args: object) -> None:
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setEnabled(not self.problem())
        m = self.length.metres()
        self.warning.setText((range_warning(m) or "") if m is not None else "")

    def reference(self) -> Reference | None:
        """The reference typed (metres), or None while the dialog cannot be accepted."""
        if self.problem():
            return None
        return Reference(
            (self.a.currentText(), self.b.currentText()),
            float(self.length.metres()),  # type: ignore[arg-type]
            float(self.sigma.metres()),  # type: ignore[arg-type]
            self.source.currentText().strip()[:MAX_SOURCE_CHARS],
        )

    def _accept(self) -> None:
        why = self.problem()
        if why:
            self.error.setText(why)
            return
        self.accept()
