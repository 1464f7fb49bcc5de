"""Is a reference length plausible? Warnings (never refusals) and residuals, no Qt.

A scale reference typed wrong (a decimal mark read as a thousands separator, centimetres
typed as metres, feet as metres) scales *every* length of the photo by the same factor,
and the σ with it: nothing in the solve itself can see it. Three checks catch the usual
slips:

* **range**: a reference outside 1 mm – 1 km (:data:`PLAUSIBLE_M`) is almost surely a unit
  or decimal-mark slip;
* **the other references**: with two or more, each reference's own scale (its given length
  over the length the solution computes for it) is compared with the others' (the other
  one's with two, when both are flagged; the median of all with three or more, so that one
  slip does not move it); a ratio beyond :data:`SCALE_RATIO` (25 %: far above click
  noise, below the ×2.54, ×3.28, ×10 of a unit slip) is a warning on that reference;
* **the camera height** the references imply (the solved camera centre's Z above the floor):
  outside :data:`CAMERA_HEIGHT_M` (5 cm – 500 m: a photo from a drone or a tower still
  passes) the scale as a whole is suspect.

Residuals: with several references the position adjustment reports, for each, the length
the solution computes between its points and the residual (computed − given), in metres
(:func:`reference_rows`).
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field
from typing import Any

from ..core.problems import Problem
from ..model.project import Project, Reference
from .presentation import with_sigma
from .translate import translate

__all__ = [
    "PLAUSIBLE_M",
    "SCALE_RATIO",
    "CAMERA_HEIGHT_M",
    "ReferenceRow",
    "range_warning",
    "reference_rows",
    "reference_problems",
    "PROBLEM_CODE",
]

PROBLEM_CODE = "reference_implausible"  # the code of these warnings in the one list
PLAUSIBLE_M = (0.001, 1000.0)
SCALE_RATIO = 1.25
CAMERA_HEIGHT_M = (0.05, 500.0)


@dataclass
class ReferenceRow:
    """One reference with what the solution says of it.

    computed : the length between its points in the solution (m), None when unsolved.
    residual : computed − given (m), None when unsolved. scale_ratio : this reference's own
    scale over the others' (see the module doc; None with fewer than two). warnings : translated
    sentences (empty: plausible).
    """

    index: int
    reference: Reference
    computed: float | None = None
    residual: float | None = None
    scale_ratio: float | None = None
    warnings: list[str] = field(default_factory=list)


def range_warning(length_m: float) -> str | None:
    """The warning for a length outside 1 mm – 1 km, or None."""
    lo, hi = PLAUSIBLE_M
    if lo <= length_m <= hi:
        return None
    return translate(
        "ReferenceChecks",
        "{length} is outside 1 mm – 1 km: check the unit and the decimal mark.",
    ).format(length=f"{length_m:.10g} m")  # as typed, every digit


def _residual_entries(solution: Any) -> list[dict[str, Any]]:
    adj = getattr(solution, "adjustment", None)
    if adj is None:
        return []
    return [r for r in adj.residuals if r.get("kind") == "reference"]


def reference_rows(project: Project, solution: Any = None) -> list[ReferenceRow]:
    """Each reference of ``project`` with its computed length, residual, scale ratio and
    warnings (see the module doc); ``solution`` is a :class:`~sv3dvision.core.solve.Solution`
    or None."""
    rows = [ReferenceRow(i, r) for i, r in enumerate(project.references)]
    # the adjustment lists the references it used, in order (invalid ones left out)
    entries = _residual_entries(solution)
    k = 0
    for row in rows:
        if k < len(entries) and tuple(entries[k]["points"]) == tuple(row.reference.points):
            row.computed = float(entries[k]["computed"])
            row.residual = float(entries[k]["residual"])
            k += 1
    for row in rows:
        w = range_warning(row.reference.length)
        if w:
            row.warnings.append(w)
    _scale_checks(rows)
    _camera_height_check(rows, solution)
    return rows


def _own_scale(row: ReferenceRow) -> float | None:
    if row.computed is None or row.computed <= 0 or row.reference.length <= 0:
        return None
    return row.reference.length / row.computed


def _scale_checks(rows: list[ReferenceRow]) -> None:
    usable = [(row, s) for row in rows if (s := _own_scale(row)) is not None]
    if len(usable) < 2:
        return
    logs = sorted(math.log(s) for _, s in usable)
    for row, s in usable:
        if len(usable) == 2:  # which of two is wrong cannot be known: both are flagged
            consensus = next(so for other, so in usable if other is not row)
        else:  # the median: one slip among three or more does not move it
            consensus = math.exp(float(statistics.median(logs)))
        ratio = s / consensus
        row.scale_ratio = ratio
        if ratio > SCALE_RATIO or ratio < 1.0 / SCALE_RATIO:
            row.warnings.append(
                translate(
                    "ReferenceChecks",
                    "Its scale is {ratio} times that of the other references: check its "
                    "length, its unit and its points.",
                ).format(ratio=f"{ratio:.3g}")
            )


def _camera_height_check(rows: list[ReferenceRow], solution: Any) -> None:
    cam = getattr(solution, "camera", None)
    C = getattr(cam, "C", None)
    if C is None or not rows:
        return
    h = float(C[2])
    lo, hi = CAMERA_HEIGHT_M
    if lo <= abs(h) <= hi:
        return
    text = translate(
        "ReferenceChecks",
        "The references put the camera {height} above the floor: check their lengths and units.",
    ).format(height=with_sigma(h, None, "m"))
    for row in rows:
        if row.computed is not None:
            row.warnings.append(text)


def reference_problems(project: Project, solution: Any = None) -> list[Problem]:
    """The warnings of :func:`reference_rows` as problems for the one list of
    :func:`sv3dvision.app.findings.warning_list` (code :data:`PROBLEM_CODE`, where
    ``references[i]``, severity warning), one per reference and sentence."""
    out = []
    for row in reference_rows(project, solution):
        a, b = row.reference.points
        for text in row.warnings:
            message = translate("ReferenceChecks", "reference {a} – {b}: {why}").format(
                a=a, b=b, why=text
            )
            out.append(Problem(PROBLEM_CODE, message, f"references[{row.index}]", "warning"))
    return out
