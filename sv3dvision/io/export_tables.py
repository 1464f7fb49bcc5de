"""Tables out of a solution: the measurements as CSV, the whole solution as JSON.

CSV columns (one row per measurement, comma-separated, RFC 4180 quoting, UTF-8, a dot as
decimal separator whatever the locale): ``id, kind, points, value, sigma, ci95_low,
ci95_high, unit``; ``points`` joins the point ids with ``;``; unknown values are empty.
Full precision (repr of the float): rounding is for the reader, not for the file.

JSON: :meth:`Solution.as_dict` (the fixed keys of ``sv3dvision measure``) plus an ``input``
block (project, image and its SHA-256 as recorded and as found, program version).
"""
from __future__ import annotations

import csv
import io
import os
from pathlib import Path
from typing import Any

from ..core.solve import Solution
from ..version import program_version
from .atomic import atomic_write_text
from .jsonio import dumps_finite

CSV_COLUMNS = ("id", "kind", "points", "value", "sigma", "ci95_low", "ci95_high", "unit")


def _num(x: float | None) -> str:
    return "" if x is None else repr(float(x))


def measurements_csv(solution: Solution) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\r\n")
    w.writerow(CSV_COLUMNS)
    for m in solution.measurements:
        lo, hi = m.ci95 if m.ci95 is not None else (None, None)
        w.writerow([m.id, m.kind, ";".join(m.points), _num(m.value), _num(m.sigma), _num(lo),
                    _num(hi), m.unit])
    return buf.getvalue()


def solution_json(solution: Solution, input_info: dict[str, Any] | None = None) -> str:
    out = solution.as_dict()
    out["input"] = dict(input_info or {})
    out["input"].setdefault("program", f"sv3dvision {program_version()}")
    return dumps_finite(out)


def write_csv(solution: Solution, path: str | os.PathLike[str]) -> list[Path]:
    atomic_write_text(Path(path), measurements_csv(solution))
    return [Path(path)]


def write_json(solution: Solution, path: str | os.PathLike[str],
               input_info: dict[str, Any] | None = None) -> list[Path]:
    atomic_write_text(Path(path), solution_json(solution, input_info))
    return [Path(path)]
