"""Tables out of a solution: the measurements as CSV, the whole solution as JSON.

CSV columns (one row per measurement, comma-separated, RFC 4180 quoting, UTF-8, a dot as
decimal separator whatever the locale): ``id, kind, points, value, sigma, ci95_low,
ci95_high, unit``; ``points`` joins the point ids with ``;``; unknown values are empty.
Full precision (repr of the float): rounding is for the reader, not for the file.

The locale's form (``decimal_point=","``, the GUI's "local number format" entry, for a
spreadsheet set to Spanish): the same columns separated by ``;``, numbers with a decimal
comma, and a first line ``sep=;`` that states the separator (spreadsheets read it and do not
show it). The default, neutral form has no such line.

Formula injection: a spreadsheet runs a cell that starts with ``=``, ``+``, ``-``, ``@``,
a tab or a carriage return as a formula (``=HYPERLINK(...)`` as a point name). Every *text*
cell (ids, labels, point names, kinds, units) starting with one of them is written with a
single quote in front, as OWASP's "CSV Injection" page recommends (the quote shows, and
says the cell was changed); numbers are written as numbers, a negative one included.
:func:`csv_table` is the one writer of CSV text: the file export and the window's Copy CSV.

JSON: :meth:`Solution.as_dict` (the fixed keys of ``sv3dvision measure``) plus an ``input``
block (project, image and its SHA-256 as recorded and as found, program version).
"""

from __future__ import annotations

import csv
import io
import numbers
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..core.solve import Solution
from ..version import program_version
from .atomic import write_files
from .jsonio import dumps_finite

# "label": the name the user gave the measurement ("" when none), last so that a reader by
# position keeps its columns
CSV_COLUMNS = (
    "id",
    "kind",
    "points",
    "value",
    "sigma",
    "ci95_low",
    "ci95_high",
    "unit",
    "label",
)


FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def neutralise_cell(text: str) -> str:
    """A text cell a spreadsheet will not run as a formula (see the module doc)."""
    return "'" + text if text.startswith(FORMULA_STARTS) else text


def _cell(x: object, decimal_point: str = ".") -> str:
    if x is None:
        return ""
    if isinstance(x, str):
        return neutralise_cell(x)
    if isinstance(x, (bool, np.bool_)):  # before Integral: a bool is an int
        return str(bool(x)).lower()
    if isinstance(x, numbers.Integral):
        return str(int(x))
    if isinstance(x, numbers.Real):  # numpy scalars too; repr(np.float64) is not the number
        return repr(float(x)).replace(".", decimal_point)
    return neutralise_cell(str(x))


def csv_table(
    header: Sequence[object],
    rows: Iterable[Sequence[object]],
    lineterminator: str = "\r\n",
    decimal_point: str = ".",
) -> str:
    """CSV text (RFC 4180 quoting) of ``header`` and ``rows``: numbers in full precision,
    None empty, text cells neutralised against formula injection (:func:`neutralise_cell`).
    ``decimal_point=","``: the locale's form (``sep=;`` first, ``;`` between cells)."""
    buf = io.StringIO()
    delimiter = "," if decimal_point == "." else ";"
    if delimiter != ",":
        buf.write(f"sep={delimiter}{lineterminator}")
    w = csv.writer(buf, lineterminator=lineterminator, delimiter=delimiter)
    w.writerow([_cell(h) for h in header])
    for row in rows:
        w.writerow([_cell(c, decimal_point) for c in row])
    return buf.getvalue()


def _float(x: float | None) -> float | None:
    return None if x is None else float(x)


def measurements_csv(
    solution: Solution, labels: dict[str, str | None] | None = None, decimal_point: str = "."
) -> str:
    """The measurements as CSV; ``labels``: {id: the user's label} (the project's);
    ``decimal_point=","``: the locale's form (see the module doc)."""
    labels = labels or {}
    rows = []
    for m in solution.measurements:
        lo, hi = m.ci95 if m.ci95 is not None else (None, None)
        rows.append(
            [
                m.id,
                m.kind,
                ";".join(m.points),
                _float(m.value),
                _float(m.sigma),
                _float(lo),
                _float(hi),
                m.unit,
                labels.get(m.id) or "",
            ]
        )
    return csv_table(CSV_COLUMNS, rows, decimal_point=decimal_point)


def solution_json(solution: Solution, input_info: dict[str, Any] | None = None) -> str:
    out = solution.as_dict()
    out["input"] = dict(input_info or {})
    out["input"].setdefault("program", f"sv3dvision {program_version()}")
    return dumps_finite(out)


def csv_files(
    solution: Solution,
    path: str | os.PathLike[str],
    labels: dict[str, str | None] | None = None,
    decimal_point: str = ".",
) -> list[tuple[Path, bytes]]:
    return [(Path(path), measurements_csv(solution, labels, decimal_point).encode("utf-8"))]


def json_files(
    solution: Solution, path: str | os.PathLike[str], input_info: dict[str, Any] | None = None
) -> list[tuple[Path, bytes]]:
    return [(Path(path), solution_json(solution, input_info).encode("utf-8"))]


def write_csv(
    solution: Solution,
    path: str | os.PathLike[str],
    labels: dict[str, str | None] | None = None,
) -> list[Path]:
    return write_files(csv_files(solution, path, labels))


def write_json(
    solution: Solution, path: str | os.PathLike[str], input_info: dict[str, Any] | None = None
) -> list[Path]:
    return write_files(json_files(solution, path, input_info))
