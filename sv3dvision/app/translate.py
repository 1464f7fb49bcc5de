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
"""

from __future__ import annotations

from collections.abc import Callable

Translator = Callable[..., str]


def _identity(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    return text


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
        return text
    return out if isinstance(out, str) and out else text


tr = translate  # the name the brief gave the hook; prefer translate() (see above)


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - Qt's name, for lupdate
    """Marks ``text`` for extraction under ``context``; returns it unchanged (translate it
    later with :func:`translate`)."""
    return text
