"""The translation hook of the Qt-free layers: ``translate(context, text)`` (alias ``tr``).

The report and the presentation module are Qt-free, so they cannot call
``QCoreApplication.translate`` themselves. Every user-visible string they produce goes
through :func:`translate` instead; by default it returns the English source text. The GUI
(or ``report --lang``) connects Qt's translator once, at start-up, with
``set_translator(QCoreApplication.translate)`` (a ``ui`` module does it: this layer never
imports Qt).

``context`` is the Qt translation context (``"report"``, ``"units"``); ``text`` is the
English source string, a *whole* sentence with ``{name}`` placeholders filled in after
translation (``translate("report", "{footer} · page {n} of {total}")``), so that a
translation can reorder the parts -- never build a sentence by concatenation.

Extraction: ``pyside6-lupdate`` (Qt for Python 6.12.1, checked) finds ``translate("ctx", "text")``
calls and ``QT_TRANSLATE_NOOP("ctx", "text")`` markers with their context; it reads a bare
``tr(a, b)`` as ``tr(source, disambiguation)`` (the QObject method), which is why the calls
are written ``translate(...)``. Texts kept in constants, or passed through a short helper
(``_t("Case")`` in :mod:`.report`, the table headers in :mod:`.report_tables`), are marked
with :func:`QT_TRANSLATE_NOOP` (the constants themselves, and one ``_FOR_LUPDATE`` list per
module; ``tests/app/test_report.py`` fails when a text is missing from it). lupdate over
``sv3dvision/app`` finds 172 texts in the contexts ``report`` and ``units``.

Plurals: ``translate("Ctx", "%n line(s)", None, n)`` -- Qt's numerus form; ``%n`` is
replaced by ``n`` (also by the English identity translator when ``n >= 0``).

Numbers and dates in the user's language (:func:`set_number_format`, set by the same
start-up code): :func:`decimal_text` writes a number's decimal separator as the language
does (``2,44`` in Spanish), :func:`long_date` a date as the language writes it
(``18 de diciembre de 2026``). Machine outputs (JSON, the project file, CSV by default)
never go through these.
"""

from __future__ import annotations

from collections.abc import Callable

Translator = Callable[..., str]


def _identity(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    return text.replace("%n", str(n)) if n >= 0 else text


_translator: Translator = _identity


def set_translator(fn: Translator | None) -> None:
    """Use ``fn(context, text, disambiguation, n)`` (the signature of
    ``QCoreApplication.translate``) for every :func:`translate`; None restores English."""
    global _translator
    _translator = fn or _identity


def translate(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """``text`` in the user's language (the English source when no translator is set, or
    when the translator fails or has no translation)."""
    try:
        out = _translator(context, text, disambiguation, n)
    except Exception:  # noqa: BLE001 - a broken translation must never lose the report
        return _identity(context, text, disambiguation, n)
    if isinstance(out, str) and out:
        return out
    return _identity(context, text, disambiguation, n)


tr = translate  # the name the brief gave the hook; prefer translate() (see above)


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - Qt's name, for lupdate
    """Marks ``text`` for extraction under ``context``; returns it unchanged (translate it
    later with :func:`translate`)."""
    return text


_decimal_point = "."


def set_number_format(decimal_point: str = ".") -> None:
    """The decimal separator numbers are shown with (``","`` in Spanish); ``"."`` restores
    the neutral form."""
    global _decimal_point
    _decimal_point = decimal_point or "."


def decimal_point() -> str:
    """The decimal separator in use for numbers shown to people."""
    return _decimal_point


def decimal_text(text: str) -> str:
    """A number written with ``.`` (as Python formats it) in the user's form: the decimal
    point replaced by the language's separator (``"2.44"`` -> ``"2,44"``). No grouping of
    thousands: a figure in a report is read digit by digit."""
    return text.replace(".", _decimal_point) if _decimal_point != "." else text


MONTHS = (
    QT_TRANSLATE_NOOP("Dates", "January"),
    QT_TRANSLATE_NOOP("Dates", "February"),
    QT_TRANSLATE_NOOP("Dates", "March"),
    QT_TRANSLATE_NOOP("Dates", "April"),
    QT_TRANSLATE_NOOP("Dates", "May"),
    QT_TRANSLATE_NOOP("Dates", "June"),
    QT_TRANSLATE_NOOP("Dates", "July"),
    QT_TRANSLATE_NOOP("Dates", "August"),
    QT_TRANSLATE_NOOP("Dates", "September"),
    QT_TRANSLATE_NOOP("Dates", "October"),
    QT_TRANSLATE_NOOP("Dates", "November"),
    QT_TRANSLATE_NOOP("Dates", "December"),
)


def long_date(year: int, month: int, day: int) -> str:
    """A calendar date as the user's language writes it: ``2026-12-18`` in English (ISO
    8601, unambiguous in a report read abroad), ``18 de diciembre de 2026`` in Spanish."""
    template = translate(
        "Dates",
        "{year:04d}-{month:02d}-{day:02d}",
        "a calendar date; {month_name} is the month in words (e.g. 18 de {month_name} de {year})",
    )
    name = translate("Dates", MONTHS[month - 1])
    try:
        return template.format(year=year, month=month, day=day, month_name=name)
    except (KeyError, IndexError, ValueError):  # a broken translation: the neutral form
        return f"{year:04d}-{month:02d}-{day:02d}"
