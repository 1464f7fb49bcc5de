"""The translation hook of the Qt-free layers: ``tr(context, text)``.

The report and the presentation module are Qt-free, so they cannot call
``QCoreApplication.translate`` themselves. Every user-visible string they produce goes
through :func:`tr` instead; by default it returns the English source text. The GUI (or
``report --lang``) connects Qt's translator once, at start-up::

    from PySide6.QtCore import QCoreApplication
    from sv3dvision.app import translate
    translate.set_translator(QCoreApplication.translate)

``context`` is the Qt translation context (one per module or section, e.g. ``"report"``);
``text`` is the English source string, a *whole* sentence with ``{name}`` placeholders,
filled in after translation (``tr("report", "Page {n} of {total}").format(n=1, total=3)``)
so that a translation can reorder the parts -- never build a sentence by concatenation.
``pyside6-lupdate`` finds the calls because the function is named ``tr`` with the
context as its first, literal argument.
"""
from __future__ import annotations

from typing import Callable

Translator = Callable[..., str]


def _identity(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    return text


_translator: Translator = _identity


def set_translator(fn: Translator | None) -> None:
    """Use ``fn(context, text, disambiguation, n)`` (the signature of
    ``QCoreApplication.translate``) for every :func:`tr`; None restores English."""
    global _translator
    _translator = fn or _identity


def tr(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """``text`` in the user's language (the English source when no translator is set, or
    when the translator fails or has no translation)."""
    try:
        out = _translator(context, text, disambiguation, n)
    except Exception:  # noqa: BLE001 - a broken translation must never lose the report
        return text
    return out if isinstance(out, str) and out else text
