"""A length entry a person cannot misread: text, a unit box and, live, the value understood.

:class:`DecimalSpinBox` is the same rule for the program's number boxes (a QDoubleSpinBox
follows the system locale: in es_ES it read ``1.5`` as 15, in English ``1,5`` as 15).

The text is read by :func:`sv3dvision.app.units.parse_length` (``.`` and ``,`` are both the
decimal mark, whatever the system locale; a unit typed after the number wins over the unit
box). Below the field the entry says what it understood, ``= 0.914 m``, or why it cannot
read the text, in red. :meth:`QuantityEntry.metres` is None until the text is valid: a
dialog built on it refuses OK until then. The entry starts empty unless given a value.
"""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QLocale, QRect, Qt, Signal
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QVBoxLayout,
    QWidget,
)

from ..app.presentation import display_unit
from ..app.translate import decimal_point, decimal_text, translate
from ..app.units import LENGTH_UNITS, Length, UnitsError, parse_length, to_unit

__all__ = ["QuantityEntry", "DecimalSpinBox", "metres_text"]

OK_STYLE = "color: #2a6a2a"
ERROR_STYLE = "color: #b00"
HINT_STYLE = "color: #777"


def metres_text(metres: float) -> str:
    """Metres with every digit that matters and no float noise (``0.9144``, ``0.002``)."""
    return f"{metres:.10g} m"


def _typed_text(value: float) -> str:
    return f"{value:.10g}"


class QuantityEntry(QWidget):
    """One length: a line edit, a unit box (m, cm, mm, ft, in) and the value understood.

    allow_zero : 0 is valid (a standard deviation; lengths must be > 0).
    unit : the unit box's first choice (default: the display unit of the screen).
    placeholder : the grey text in the empty field; empty_hint : the line below it then.
    ``changed`` is emitted at every edit, with the metres or None.
    """

    changed = Signal(object)

    def __init__(
        self,
        value_m: float | None = None,
        allow_zero: bool = False,
        unit: str | None = None,
        placeholder: str = "",
        parent: QWidget | None = None,
        empty_hint: str = "",
    ):
        super().__init__(parent)
        self.allow_zero = allow_zero
        self.empty_hint = empty_hint  # shown in grey while nothing is typed
        self.edit = QLineEdit(self)
        self.edit.setPlaceholderText(placeholder)
        self.unit = QComboBox(self)
        self.unit.addItems(list(LENGTH_UNITS))
        self.unit.setToolTip(translate("QuantityEntry", "The unit of a number typed without one"))
        self.unit.setCurrentText(unit if unit in LENGTH_UNITS else display_unit())
        self.understood = QLabel(self)
        self.understood.setWordWrap(True)
        row = QHBoxLayout()
        row.setContentsMargins(0, 0, 0, 0)
        row.addWidget(self.edit, 1)
        row.addWidget(self.unit)
        box = QVBoxLayout(self)
        box.setContentsMargins(0, 0, 0, 0)
        box.addLayout(row)
        box.addWidget(self.understood)
        self._length: Length | None = None
        self._error = ""
        self.edit.textChanged.connect(self._update)
        self.unit.currentTextChanged.connect(self._update)
        if value_m is not None:
            self.set_metres(value_m)
        self._update()

    def set_metres(self, metres: float) -> None:
        """Show ``metres`` in the unit box's unit (editing an existing value)."""
        self.edit.setText(_typed_text(to_unit(float(metres), self.unit.currentText())))

    def metres(self) -> float | None:
        """The length understood, in metres, or None while the text is not a valid length."""
        return None if self._length is None else self._length.metres

    def error(self) -> str:
        """Why the text is not a length ("" when it is)."""
        return self._error

    def _update(self, *_args: object) -> None:
        text = self.edit.text()
        try:
            self._length = parse_length(text, self.unit.currentText(), self.allow_zero)
            self._error = ""
        except UnitsError as e:
            self._length, self._error = None, str(e)
        if self._length is None and not text.strip():
            # nothing typed yet: a hint, not an error
            self.understood.setStyleSheet(HINT_STYLE)
            self.understood.setText(self.empty_hint)
        elif self._length is None:
            self.understood.setStyleSheet(ERROR_STYLE)
            self.understood.setText(self._error)
        else:
            self.understood.setStyleSheet(OK_STYLE)
            self.understood.setText(self.understood_text())
        self._fit_message()
        self.changed.emit(self.metres())

    def _fit_message(self) -> None:
        # a wrapped message needs its height: nested layouts do not ask for it themselves
        width = max(self.edit.width() + self.unit.width(), 50)
        box = self.understood.fontMetrics().boundingRect(
            QRect(0, 0, width, 10000), Qt.TextFlag.TextWordWrap, self.understood.text()
        )
        self.understood.setMinimumHeight(box.height())

    def resizeEvent(self, event: Any) -> None:
        super().resizeEvent(event)
        self._fit_message()

    def understood_text(self) -> str:
        """``= 0.914 m``, or ``= 36 in = 0.9144 m`` for another unit ("" when invalid)."""
        length = self._length
        if length is None:
            return ""
        if length.unit == "m":
            return translate("QuantityEntry", "= {metres}").format(
                metres=metres_text(length.metres)
            )
        return translate("QuantityEntry", "= {typed} {unit} = {metres}").format(
            typed=_typed_text(length.value), unit=length.unit, metres=metres_text(length.metres)
        )


class DecimalSpinBox(QDoubleSpinBox):
    """A QDoubleSpinBox that reads ``.`` and ``,`` both as the decimal mark, whatever the
    system locale, and shows the decimal mark of the program's language
    (:func:`sv3dvision.app.translate.decimal_point`: ``,`` in Spanish, ``.`` in English),
    like every other number on screen. No thousands separators: a second mark is refused.
    Use it instead of QDoubleSpinBox for every number a person types."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        c = QLocale.c()
        c.setNumberOptions(
            QLocale.NumberOption.OmitGroupSeparator | QLocale.NumberOption.RejectGroupSeparator
        )
        self.setLocale(c)

    def validate(self, text: str, pos: int) -> Any:
        result = super().validate(text.replace(",", "."), pos)
        mark = decimal_point()
        if mark != "." and isinstance(result, tuple) and len(result) == 3:
            state, shown, at = result  # the text Qt puts back in the box: the language's mark
            return state, shown.replace(".", mark), at
        return result

    def fixup(self, text: str) -> str:
        return super().fixup(text.replace(",", "."))

    def valueFromText(self, text: str) -> float:
        return super().valueFromText(text.replace(",", "."))

    def textFromValue(self, value: float) -> str:
        return decimal_text(super().textFromValue(value))
