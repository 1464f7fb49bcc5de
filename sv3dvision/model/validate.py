"""Consistency checks of a Project that a JSON Schema cannot express.

Every finding is ``(field, message)`` where ``field`` is the dotted path used in the project
file (``points.H.through``, ``measurements[2].points``) so that a message can be read as
``points.H.through: no point named "Z"``. The same checks guard files on load (io) and edits
in the GUI (the controller refuses an edit that breaks them).
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import AXES
from ..core.scene import CALIBRATION_MODES, CONSTRAINTS, MEASUREMENT_KINDS
from .project import LINE_WEIGHTINGS, Measurement, Project

# Constraints that hang off exactly one other point / exactly two / none.
ONE_THROUGH = ("vertical_line", "horizontal", "X", "Y", "Z")
TWO_THROUGH = ("vertical",)
NO_THROUGH = ("floor", "known")

# Largest magnitude accepted for any coordinate (pixels or metres): beyond it the value is a
# typo or garbage and would wreck the conditioning of the solve.
MAX_ABS = 1e6
# Smallest plausible values: below them the number is a typo or garbage, and the solve
# squares or inverts it (1/sigma**2 overflows below 1e-154; f below 1e-300 breaks the
# eigen-decomposition of the vanishing points). A reference sigma of 0 means "not given".
MIN_FOCAL_PX = 1.0
MIN_REFERENCE_SIGMA_M = 1e-9
# Most points a project may hold, set from `tests/benchmarks/bench_scale.py --only limit`
# (the block-sparse propagation is linear, 0.3 ms of CPU a point): 5,000 points with 5,000
# distances solve in 1.5 s of CPU and 76 MB, 10,000 in 3.1 s. Far beyond a scene clicked by
# hand; a bound on what a small hostile file can make the program do (robustness.md).
MAX_POINTS = 5_000


@dataclass(frozen=True)
class Finding:
    field: str
    message: str

    def __str__(self) -> str:
        return f"{self.field}: {self.message}"


def _bad_number(x: object) -> str | None:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return f"expected a number, got {x!r}"
    if not math.isfinite(x):
        return f"must be a finite number, got {x!r}"
    if abs(x) > MAX_ABS:
        return f"{x!r} is too large (the limit is {MAX_ABS:g})"
    return None


def _check_numbers(
    out: list[Finding],
    field: str,
    values: Iterable[Any],
    n: int | None,
    *,
    minimum: float | None = None,
) -> None:
    values = tuple(values)
    if n is not None and len(values) != n:
        out.append(Finding(field, f"expected {n} numbers, got {len(values)}"))
        return
    for i, x in enumerate(values):
        bad = _bad_number(x)
        if bad is None and minimum is not None and x < minimum:
            bad = f"must be >= {minimum}, got {x!r}"
        if bad:
            out.append(Finding(f"{field}[{i}]" if n != 1 else field, bad))


def _segments_fine(segs: Sequence[Any]) -> bool:
    """True when every segment is 4 plain finite numbers within range with distinct ends."""
    if len(segs) == 0:
        return True
    try:
        a = np.asarray(segs)
    except ValueError:  # ragged
        return False
    if a.ndim != 2 or a.shape[1] != 4 or a.dtype.kind not in "fiu":
        return False  # wrong shape or not numbers: the slow path names the culprit
    return bool(
        np.all(np.isfinite(a))
        and np.all(np.abs(a) <= MAX_ABS)
        and not np.any((a[:, 0] == a[:, 2]) & (a[:, 1] == a[:, 3]))
    )


def _check_scalars(project: Project, out: list[Finding]) -> None:
    cam = project.camera
    if cam.focal_px is not None:
        _check_numbers(out, "camera.focal_px", (cam.focal_px,), 1)
        if not _bad_number(cam.focal_px) and cam.focal_px <= 0:
            out.append(Finding("camera.focal_px", f"must be > 0, got {cam.focal_px!r}"))
        elif not _bad_number(cam.focal_px) and cam.focal_px < MIN_FOCAL_PX:
            out.append(
                Finding(
                    "camera.focal_px",
                    f"{cam.focal_px!r} px is not a focal length "
                    f"(the smallest accepted is {MIN_FOCAL_PX:g} px)",
                )
            )
    if cam.principal_point is not None:
        _check_numbers(out, "camera.principal_point", cam.principal_point, 2)
    _check_numbers(out, "camera.k1", (cam.k1,), 1)
    _check_numbers(out, "camera.k2", (cam.k2,), 1)
    if cam.k_sigma is not None:
        _check_numbers(out, "camera.k_sigma", cam.k_sigma, 2, minimum=0)
    if cam.mode not in CALIBRATION_MODES:
        out.append(
            Finding("camera.mode", f"{cam.mode!r} is not one of {', '.join(CALIBRATION_MODES)}")
        )
    for name in ("point_sigma_px", "line_sigma_px"):
        value = getattr(project, name)
        bad = _bad_number(value) or (None if value > 0 else f"must be > 0, got {value!r}")
        if bad:
            out.append(Finding(name, bad))
    if project.line_weighting not in LINE_WEIGHTINGS:
        out.append(
            Finding(
                "line_weighting",
                f"{project.line_weighting!r} is not one of {', '.join(LINE_WEIGHTINGS)}",
            )
        )
    for axis, segs in project.vanishing_lines.items():
        if axis not in AXES:
            out.append(Finding("vanishing_lines", f'unknown axis "{axis}" (expected X, Y or Z)'))
            continue
        if _segments_fine(segs):
            continue  # the common case, checked at once (thousands of extracted lines)
        for i, seg in enumerate(segs):
            _check_numbers(out, f"vanishing_lines.{axis}[{i}]", seg, 4)
            if len(seg) == 4 and seg[0] == seg[2] and seg[1] == seg[3]:
                out.append(
                    Finding(
                        f"vanishing_lines.{axis}[{i}]",
                        "the two endpoints are the same (a segment needs a length)",
                    )
                )


def _check_point(project: Project, name: str, out: list[Finding]) -> None:
    p = project.points[name]
    field = f"points.{name}"
    if p.xy is not None:  # None: not seen in photo 0 (model.photos checks it is marked)
        _check_numbers(out, f"{field}.xy", p.xy, 2)
    if p.on not in CONSTRAINTS:
        out.append(Finding(f"{field}.on", f"{p.on!r} is not one of {', '.join(CONSTRAINTS)}"))
        return
    through = p.through_ids()
    if p.on in NO_THROUGH and p.through is not None:
        out.append(Finding(f"{field}.through", f'not allowed with "on": "{p.on}"'))
    if p.on in ONE_THROUGH and not isinstance(p.through, str):
        out.append(
            Finding(f"{field}.through", f'"on": "{p.on}" needs "through": the name of one point')
        )
    if p.on in TWO_THROUGH:
        if isinstance(p.through, str) or len(through) != 2:
            out.append(
                Finding(
                    f"{field}.through",
                    '"on": "vertical" needs "through": a list of two point names',
                )
            )
        elif through[0] == through[1]:
            out.append(Finding(f"{field}.through", "the two points must differ"))
    for other in through:
        if other == name:
            out.append(Finding(f"{field}.through", "a point cannot be constrained through itself"))
        elif other not in project.points:
            out.append(Finding(f"{field}.through", f'no point named "{other}"'))
    if p.on == "known":
        if p.xyz is None:
            out.append(
                Finding(f"{field}.xyz", 'missing: "on": "known" needs the world position [X, Y, Z]')
            )
        else:
            _check_numbers(out, f"{field}.xyz", p.xyz, 3)
        if p.sigma_xyz is not None:
            _check_numbers(out, f"{field}.sigma_xyz", p.sigma_xyz, 3, minimum=0)
    else:
        for key in ("xyz", "sigma_xyz"):
            if getattr(p, key) is not None:
                out.append(
                    Finding(f"{field}.{key}", f'only allowed with "on": "known", not "{p.on}"')
                )


def constraint_cycle(project: Project) -> list[str] | None:
    """The first cycle in the 'through' graph as a list of names (first == last), or None.

    Iterative depth-first search, so a long chain of points cannot hit the recursion limit.
    """
    done: set[str] = set()
    for start in project.points:
        if start in done:
            continue
        path: list[str] = [start]
        on_path = {start}
        stack = [iter(project.points[start].through_ids())]
        while stack:
            other = next(stack[-1], None)
            if other is None:
                stack.pop()
                done.add(path[-1])
                on_path.discard(path.pop())
                continue
            if other not in project.points or other in done:
                continue
            if other in on_path:
                return path[path.index(other) :] + [other]
            path.append(other)
            on_path.add(other)
            stack.append(iter(project.points[other].through_ids()))
    return None


def _check_graph(project: Project, out: list[Finding]) -> None:
    cycle = constraint_cycle(project)
    if cycle:
        out.append(
            Finding(
                f"points.{cycle[0]}.through",
                "constraint cycle "
                + " -> ".join(cycle)
                + " (each point must hang off points that do not depend on it)",
            )
        )


def _check_references(project: Project, out: list[Finding]) -> None:
    for i, r in enumerate(project.references):
        field = f"references[{i}]"
        if len(r.points) != 2:
            out.append(Finding(f"{field}.points", f"expected 2 point names, got {len(r.points)}"))
        elif r.points[0] == r.points[1]:
            out.append(Finding(f"{field}.points", "the two points must differ"))
        for name in r.points:
            if name not in project.points:
                out.append(Finding(f"{field}.points", f'no point named "{name}"'))
        bad = _bad_number(r.length) or (None if r.length > 0 else f"must be > 0, got {r.length!r}")
        if bad:
            out.append(Finding(f"{field}.length", bad))
        bad = _bad_number(r.sigma) or (None if r.sigma >= 0 else f"must be >= 0, got {r.sigma!r}")
        if bad is None and 0 < r.sigma < MIN_REFERENCE_SIGMA_M:
            bad = (
                f"{r.sigma!r} m is below a nanometre ({MIN_REFERENCE_SIGMA_M:g} m), not a "
                "standard deviation of a measured length; is the unit right? (0: not given)"
            )
        if bad:
            out.append(Finding(f"{field}.sigma", bad))


def _measurement_count_problem(kind: str, points: tuple[str, ...]) -> str | None:
    n = len(points)
    if kind in ("distance", "height"):
        if n != 2:
            return f'"{kind}" takes 2 points, got {n}'
        if points[0] == points[1]:
            return "the two points must differ"
    elif kind == "area":
        if n < 3:
            return f'"area" takes 3 or more points (a polygon in order), got {n}'
        if len(set(points)) != n:
            return "a polygon cannot visit the same point twice"
    elif kind == "angle":
        if n == 3:
            if len(set(points)) != 3:
                return 'the three points P, Q, R of an "angle" must differ'
        elif n == 4:
            if points[0] == points[1] or points[2] == points[3]:
                return "each segment P1P2, P3P4 needs two different points"
        else:
            return f'"angle" takes 3 points (P, Q, R: angle at Q) or 4 (P1, P2, P3, P4), got {n}'
    return None


def _check_measurements(project: Project, out: list[Finding]) -> None:
    seen: dict[str, int] = {}
    for i, m in enumerate(project.measurements):
        field = f"measurements[{i}]"
        if not m.id:
            out.append(Finding(f"{field}.id", "must not be empty"))
        elif (bad := _unprintable(m.id)) is not None:
            out.append(Finding(f"{field}.id", _unprintable_message(bad)))
        elif m.id in seen:
            out.append(
                Finding(f"{field}.id", f'"{m.id}" is already used by measurements[{seen[m.id]}]')
            )
        else:
            seen[m.id] = i
        if m.kind not in MEASUREMENT_KINDS:
            out.append(
                Finding(f"{field}.kind", f"{m.kind!r} is not one of {', '.join(MEASUREMENT_KINDS)}")
            )
            continue
        problem = _measurement_count_problem(m.kind, tuple(m.points))
        if problem:
            out.append(Finding(f"{field}.points", problem))
        for name in m.points:
            if name not in project.points:
                out.append(Finding(f"{field}.points", f'no point named "{name}"'))
        _check_measurement_extras(m, field, out)


def _unprintable(text: str) -> str | None:
    """The first character of ``text`` that is not printed as itself (a line break, a tab,
    another control or format character), or None. Every space (no-break, ideographic) is
    text."""
    for c in text:
        if not c.isprintable() and unicodedata.category(c) != "Zs":
            return c
    return None


def _unprintable_message(c: str) -> str:
    name = unicodedata.name(c, "a control character")
    return f"must not contain control characters (line breaks, tabs): U+{ord(c):04X} ({name})"


def _printable_problem(text: object) -> str | None:
    if not isinstance(text, str):
        return f"expected text, got {text!r}"
    bad = _unprintable(text)
    return None if bad is None else _unprintable_message(bad)


def _check_measurement_extras(m: Measurement, field: str, out: list[Finding]) -> None:
    """Label, reference value and repeated takes (issue 5)."""
    if m.label is not None:
        bad = _printable_problem(m.label)
        if bad:
            out.append(Finding(f"{field}.label", bad))
    if m.reference_value is not None:
        bad = _bad_number(m.reference_value)
        if bad:
            out.append(Finding(f"{field}.reference_value", bad))
    for k, take in enumerate(m.takes):
        tfield = f"{field}.takes[{k}]"
        if take.operator is not None:
            bad = _printable_problem(take.operator)
            if bad:
                out.append(Finding(f"{tfield}.operator", bad))
        for name, xy in take.xy.items():
            if name not in m.points:
                out.append(Finding(f"{tfield}.xy.{name}", "is not a point of this measurement"))
                continue
            _check_numbers(out, f"{tfield}.xy.{name}", xy, 2)


def _check_faces(project: Project, out: list[Finding]) -> None:
    """Faces: unique printable ids, 3 or more distinct existing points, colour and
    transparency in [0, 1]. (Planarity needs the solution: the export checks it.)"""
    seen: dict[str, int] = {}
    for i, f in enumerate(project.faces):
        field = f"faces[{i}]"
        bad = _printable_problem(f.id) or (None if f.id else "must not be empty")
        if bad:
            out.append(Finding(f"{field}.id", bad))
        elif f.id in seen:
            out.append(Finding(f"{field}.id", f'"{f.id}" is already used by faces[{seen[f.id]}]'))
        else:
            seen[f.id] = i
        points = tuple(f.points)
        if getattr(f, "proposal", False):
            if points:
                out.append(
                    Finding(
                        f"{field}.points", "a proposed face is kept by its id and takes no points"
                    )
                )
        elif len(points) < 3:
            out.append(
                Finding(
                    f"{field}.points",
                    f"a face takes 3 or more points (a polygon in order), got {len(points)}",
                )
            )
        elif len(set(points)) != len(points):
            out.append(Finding(f"{field}.points", "a polygon cannot visit the same point twice"))
        for name in points:
            if name not in project.points:
                out.append(Finding(f"{field}.points", f'no point named "{name}"'))
        if not isinstance(f.texture, bool):
            out.append(Finding(f"{field}.texture", f"expected true or false, got {f.texture!r}"))
        if f.color is not None:
            _check_numbers(out, f"{field}.color", f.color, 3, minimum=0)
            if len(tuple(f.color)) == 3 and any(not _bad_number(c) and c > 1 for c in f.color):
                out.append(Finding(f"{field}.color", "each component must be in [0, 1]"))
        if f.transparency is not None:
            t = f.transparency
            bad = _bad_number(t) or (None if 0 <= t <= 1 else f"must be in [0, 1], got {t!r}")
            if bad:
                out.append(Finding(f"{field}.transparency", bad))


def check_project(project: Project) -> list[Finding]:
    """All consistency problems of ``project`` (empty list: consistent)."""
    out: list[Finding] = []
    if "\x00" in str(project.image.path):
        out.append(Finding("image.path", "contains a NUL character, which no file name can hold"))
    if project.image.width is not None and project.image.width < 1:
        out.append(Finding("image.width", "must be >= 1"))
    if project.image.height is not None and project.image.height < 1:
        out.append(Finding("image.height", "must be >= 1"))
    _check_scalars(project, out)
    if len(project.points) > MAX_POINTS:
        out.append(
            Finding(
                "points",
                f"{len(project.points)} points, more than the {MAX_POINTS} "
                "a project may hold (resources/docs/robustness.md)",
            )
        )
        return out  # checking each of them would take as long as the solve
    for name in project.points:
        if not name or any(ch.isspace() for ch in name):
            out.append(Finding(f"points.{name}", "a point name must be non-empty with no spaces"))
        _check_point(project, name, out)
    _check_graph(project, out)
    _check_references(project, out)
    _check_measurements(project, out)
    _check_faces(project, out)
    from .photos import check_photos  # several photos of the scene (issue 19)

    out += check_photos(project)
    return out
