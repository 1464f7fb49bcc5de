"""The HTML blocks of the report (no Qt), in the subset Qt's QTextDocument renders:
tables whose header repeats on every page, paragraphs, section headings (optionally on a new
page, :data:`NEW_PAGE`), figures, the integrity box and the legend of the figures.
"""

from __future__ import annotations

import html
from collections.abc import Iterable, Sequence
from typing import Any

from ..core.problems import Problem
from .findings import problem_text
from .presentation import UnitIntroducer, axis_hex
from .translate import QT_TRANSLATE_NOOP, translate

NEW_PAGE = "<!-- new page -->"  # the PDF writer starts a new page here


def _t(text: str) -> str:
    return translate("report", text)


# The texts this module translates at run time through _t(...), written out for
# pyside6-lupdate (tests/app/test_report.py checks that this list is complete).
_FOR_LUPDATE = (
    QT_TRANSLATE_NOOP("report", "INTEGRITY CHECK FAILED"),
    QT_TRANSLATE_NOOP(
        "report",
        "The results below must not be relied on until the photograph is "
        "verified against its recorded SHA-256.",
    ),
    QT_TRANSLATE_NOOP("report", "integrity"),
    QT_TRANSLATE_NOOP("report", "unit"),
    QT_TRANSLATE_NOOP("report", "error"),
    QT_TRANSLATE_NOOP("report", "warning"),
    QT_TRANSLATE_NOOP("report", "X lines"),
    QT_TRANSLATE_NOOP("report", "Y lines"),
    QT_TRANSLATE_NOOP("report", "Z lines"),
    QT_TRANSLATE_NOOP("report", "measurement"),
    QT_TRANSLATE_NOOP("report", "reference (dashed)"),
    QT_TRANSLATE_NOOP("report", "point (white ring)"),
    QT_TRANSLATE_NOOP("report", "Legend:"),
)


def escape(x: object) -> str:
    return html.escape(str(x))


def cell(text: object) -> str:
    """A cell; numbers ("2.44 ± 0.20", "[1.9, 2.1]") are never broken across lines."""
    text = str(text)
    if text and not any(c.isalpha() for c in text):
        return f"<td>{escape(text).replace(' ', '&nbsp;')}</td>"  # Qt ignores nowrap
    return f"<td>{escape(text)}</td>"


def table(
    header: Sequence[str],
    rows: Iterable[Sequence[Any]],
    units: UnitIntroducer | None = None,
    widths: Sequence[float | int | None] | None = None,
) -> str:
    """A data table; ``<thead>`` makes Qt repeat the header row on every page it spans.
    ``units`` says the unit column's units in words on first use; ``widths`` in %."""
    unit_col = header.index(_t("unit")) if _t("unit") in header else None
    ws = list(widths) if widths is not None else [None] * len(header)
    h = "".join(
        (f'<th width="{w}%">' if w else "<th>") + f"{escape(x)}</th>" for x, w in zip(header, ws)
    )
    body = []
    for r in rows:
        cells = list(r)
        if units is not None and unit_col is not None:
            cells[unit_col] = units(cells[unit_col])
        body.append("<tr>" + "".join(cell(x) for x in cells) + "</tr>")
    return (
        '<table border="1" cellspacing="0" cellpadding="2" width="100%" '
        f'style="font-size: 8pt;"><thead><tr>{h}</tr></thead>{"".join(body)}</table>'
    )


def problem_item(p: Problem) -> str:
    where = translate("report", "{where}: ").format(where=p.where) if p.where else ""
    sev = (
        _t("integrity")
        if p.code.startswith("image_")
        else _t("error")
        if p.severity == "error"
        else _t("warning")
    )
    return f"<li><b>{escape(sev)}</b>: {escape(where)}{escape(problem_text(p))}</li>"


def integrity_box(failures: list[Problem]) -> str:
    lines = "".join(f"<p>{escape(problem_text(p))}</p>" for p in failures)
    head = _t("INTEGRITY CHECK FAILED")
    tail = _t(
        "The results below must not be relied on until the photograph is verified "
        "against its recorded SHA-256."
    )
    return (
        '<table border="2" cellspacing="0" cellpadding="8" width="100%" '
        'style="border-color: #b00000;"><tr><td bgcolor="#fde8e8">'
        f'<p><b><font color="#b00000">{escape(head)}</font></b></p>'
        f"{lines}<p><b>{escape(tail)}</b></p>"
        "</td></tr></table>"
    )


def para(text: str, small: bool = False) -> str:
    """A paragraph of the English source ``text``, translated and escaped."""
    body = escape(_t(text))
    return f"<p><small>{body}</small></p>" if small else f"<p>{body}</p>"


def section(title: str, new_page: bool = False) -> str:
    return (NEW_PAGE if new_page else "") + f"<h2>{escape(title)}</h2>"


def figure(name: str, width: int, caption: str) -> str:
    return f'<p><img src="{name}" width="{width}"></p><p><small>{escape(caption)}</small></p>'


def legend() -> str:
    items = [
        (axis_hex("X"), _t("X lines")),
        (axis_hex("Y"), _t("Y lines")),
        (axis_hex("Z"), _t("Z lines")),
        ("#ff9600", _t("measurement")),
        ("#dc28dc", _t("reference (dashed)")),
        ("#000000", _t("point (white ring)")),
    ]
    cells = "".join(
        f'<td bgcolor="{c}" width="14">&nbsp;</td><td>{escape(t)}&nbsp;&nbsp;</td>'
        for c, t in items
    )
    return (
        f'<table cellspacing="2" cellpadding="1"><tr><td><b>{escape(_t("Legend:"))}</b></td>'
        f"{cells}</tr></table>"
    )
