"""Metric measurements from 3-D points: distance, height, area, angle.

Values in metres, square metres and degrees. Their σ comes from
:mod:`sv3dvision.core.propagation` applied to exactly these functions.

:func:`measurement_problems` names what makes a solved measurement meaningless (a height
between two points at one height, an area of collinear points, an angle with coincident
points: the value is withheld, never a silent 0) or doubtful (points on different kinds of
constraint that are not constructed from one another).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from .problems import GeometryError, Problem

UNITS = {"distance": "m", "height": "m", "area": "m^2", "angle": "deg"}
N_POINTS = {"distance": (2,), "height": (2,), "area": tuple(range(3, 1000)), "angle": (3, 4)}


def distance(a: np.ndarray, b: np.ndarray) -> float:
    """Euclidean distance |b - a|."""
    e = np.asarray(b, float) - np.asarray(a, float)
    return math.sqrt(e @ e) if e.ndim == 1 else float(np.linalg.norm(e))  # = norm, faster


def height(foot: np.ndarray, top: np.ndarray) -> float:
    """Vertical difference ``top_Z - foot_Z`` (signed; positive when top is above foot)."""
    return float(top[2] - foot[2])


def polygon_area(P: np.ndarray) -> float:
    """Area of a planar polygon ``(N, 3)`` given in order: half the norm of its vector area.

    >>> polygon_area(np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]], float))
    2.0
    """
    P = np.asarray(P, float)
    if len(P) < 3:
        raise GeometryError("too_few_points", "an area needs at least 3 points")
    Q = P - P[0]
    s = np.sum(np.cross(Q[1:-1], Q[2:]), axis=0)
    return float(0.5 * np.linalg.norm(s))


def angle_between(u: np.ndarray, v: np.ndarray) -> float:
    """Angle in degrees, in [0, 180], between two vectors (atan2 form: accurate near 0 and 180)."""
    nu, nv = np.linalg.norm(u), np.linalg.norm(v)
    if nu < 1e-15 or nv < 1e-15:
        raise GeometryError("zero_length", "an angle needs two segments of non-zero length")
    return float(np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v)), u @ v)))


def angle_measure(P: list[np.ndarray]) -> float:
    """3 points: angle at the middle one; 4 points: angle between segments P1P2 and P3P4."""
    if len(P) == 3:
        return angle_between(P[0] - P[1], P[2] - P[1])
    if len(P) == 4:
        return angle_between(P[1] - P[0], P[3] - P[2])
    raise GeometryError(
        "bad_point_count", "an angle takes 3 points (vertex in the middle) or 4 (two segments)"
    )


def measure(kind: str, P: list[np.ndarray]) -> float:
    """Value of a measurement of ``kind`` on world points ``P``."""
    if kind == "distance":
        return distance(P[0], P[1])
    if kind == "height":
        return height(P[0], P[1])
    if kind == "area":
        return polygon_area(np.array(P))
    if kind == "angle":
        try:
            return angle_measure(P)
        except GeometryError as err:
            if err.problem.code != "zero_length":
                raise
            # coincident points: the angle is undefined; NaN keeps the rest of the solve
            # going and measurement_problems() names it
            return math.nan
    raise GeometryError("bad_kind", f"unknown measurement kind {kind!r}")


def measurement_gradient(kind: str, P: list[np.ndarray]) -> list[np.ndarray]:
    """d value / d P_k, one (3,) per point of ``P`` (a repeated point gets one per place).

    Analytic for distance, height, area and angle (:mod:`.measurements`); central
    differences where the analytic form is singular (zero area, zero or straight angle).
    """
    if kind == "distance":
        e = P[1] - P[0]
        n = float(np.sqrt(e @ e))
        if n > 0:
            return [-e / n, e / n]
    elif kind == "height":
        z = np.array([0.0, 0.0, 1.0])
        return [-z, z]
    elif kind == "area":
        A = np.asarray(P, float)
        Q = A - A[0]
        s = np.sum(np.cross(Q[1:-1], Q[2:]), axis=0)
        n = float(np.sqrt(s @ s))
        if n > 1e-12 * max(float(np.max(np.abs(Q))) ** 2, 1e-300):
            g = 0.5 * np.cross(np.roll(A, -1, axis=0) - np.roll(A, 1, axis=0), s / n)
            return list(g)
    elif kind == "angle" and len(P) in (3, 4):
        u, v = (P[0] - P[1], P[2] - P[1]) if len(P) == 3 else (P[1] - P[0], P[3] - P[2])
        w = np.cross(u, v)
        s, c = float(np.sqrt(w @ w)), float(u @ v)
        if s > 1e-9 * np.sqrt((u @ u) * (v @ v)):
            k = np.degrees(1.0) / (s * s + c * c)
            du = k * (c * np.cross(v, w / s) - s * v)
            dv = k * (c * np.cross(w / s, u) - s * u)
            return [du, -du - dv, dv] if len(P) == 3 else [-du, du, -dv, dv]
    return _numeric_gradient(kind, P)


def _numeric_gradient(kind: str, P: list[np.ndarray]) -> list[np.ndarray]:
    A = np.array(P, float)
    h = 1e-6 * max(float(np.max(np.abs(A - A.mean(axis=0)))), 1e-9)
    out = []
    for k in range(len(A)):
        g = np.zeros(3)
        for i in range(3):
            Ap, Am = A.copy(), A.copy()
            Ap[k, i] += h
            Am[k, i] -= h
            g[i] = (measure(kind, list(Ap)) - measure(kind, list(Am))) / (2.0 * h)
        out.append(g)
    return out


# --- what makes a measurement meaningless or doubtful -------------------------------------

# a height whose two points are this close in Z by construction (both on the floor, on one
# horizontal plane) is identically zero; a real height is never this small
ZERO_HEIGHT_M = 1e-9
# an area below this fraction of its perimeter squared is a line, not a polygon (a square
# gives 1/16; a 1 m strip 0.4 mm wide gives 1e-4)
COLLINEAR_AREA_RATIO = 1e-4
# arms of an angle shorter than this are coincident points
COINCIDENT_M = 1e-9

# constraint kinds as the user names them (the messages): core.scene.CONSTRAINTS
CONSTRAINT_WORDS = {
    "floor": "the floor",
    "known": "a known position",
    "vertical_line": "the vertical line through {through}",
    "vertical": "the wall through {through}",
    "horizontal": "the horizontal plane through {through}",
    "X": "the plane X = const through {through}",
    "Y": "the plane Y = const through {through}",
    "Z": "the plane Z = const through {through}",
}


def constraint_words(spec: Any) -> str:
    """What a point lies on, in words ("the horizontal plane through table_top_0")."""
    th = _through_ids(spec)
    text = CONSTRAINT_WORDS.get(spec.on, str(spec.on))
    return text.format(through=" and ".join(th) if th else "?")


def _through_ids(spec: Any) -> list[str]:
    t = spec.through
    return [] if t is None else [t] if isinstance(t, str) else list(t)


def _ancestors(points: Mapping[str, Any], pid: str) -> set[str]:
    """The points ``pid`` is constructed from, directly or not, and itself."""
    out, stack = set(), [pid]
    while stack:
        q = stack.pop()
        if q in out or q not in points:
            continue
        out.add(q)
        stack.extend(_through_ids(points[q]))
    return out


def mixed_constraints(points: Mapping[str, Any], names: Iterable[str]) -> list[list[str]]:
    """The points ``names`` (ids of ``points``: PointSpec or model Point) in groups of
    related points -- one constructed from the other, both constructed from one point, or
    both on the same surface (the floor, one plane through one point) -- when the points
    lie on different kinds of constraint and fall in more than one group: the measurement
    joins unrelated surfaces (a table-top point and a rug corner on the floor), each of
    which the user must have placed right. Known (control) points are given, not placed
    on a surface, and are left out. Else []."""
    names = [n for n in dict.fromkeys(names) if n in points and points[n].on != "known"]
    if len({points[n].on for n in names}) < 2:
        return []
    anc = {n: _ancestors(points, n) for n in names}
    surface = {n: (points[n].on, tuple(_through_ids(points[n]))) for n in names}
    group = {n: i for i, n in enumerate(names)}
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            if anc[a] & anc[b] or surface[a] == surface[b]:
                old, new = group[b], group[a]
                for n in names:
                    if group[n] == old:
                        group[n] = new
    groups: dict[int, list[str]] = {}
    for n in names:
        groups.setdefault(group[n], []).append(n)
    return list(groups.values()) if len(groups) > 1 else []


def _degenerate(kind: str, X: list[np.ndarray], value: float) -> tuple[str, str] | None:
    """(code, why) when a measurement's value is meaningless, else None."""
    if kind == "height" and abs(value) <= ZERO_HEIGHT_M:
        return (
            "height_zero",
            "its two points are at the same height by construction (e.g. both on the floor, "
            "or on one horizontal plane), so it measures nothing: make the top a point on "
            "the vertical line through the foot",
        )
    if kind == "area" and len(X) >= 3:
        A = np.asarray(X, float)
        perimeter = float(np.sum(np.linalg.norm(np.roll(A, -1, axis=0) - A, axis=1)))
        if perimeter <= COINCIDENT_M or abs(value) < COLLINEAR_AREA_RATIO * perimeter**2:
            return (
                "area_collinear",
                "its corners are on one line (or coincide), so it encloses no area",
            )
    if kind == "angle":
        arms = (X[0] - X[1], X[2] - X[1]) if len(X) == 3 else (X[1] - X[0], X[3] - X[2])
        if not math.isfinite(value) or min(float(np.linalg.norm(a)) for a in arms) <= COINCIDENT_M:
            return (
                "angle_coincident_points",
                "two of its points coincide, so one of its arms has no direction",
            )
    return None


def measurement_problems(
    points: Mapping[str, Any], results: Iterable[Any], xyz: Mapping[str, Any]
) -> list[Problem]:
    """The problems of solved measurements, one per measurement at most, each with
    ``where`` = the measurement id. A degenerate one (see :func:`_degenerate`) has its value
    and σ withheld (set to None on ``results``, which are mutated). A measurement
    joining points on different kinds of constraint not constructed from one another
    (:func:`mixed_constraints`) gets a warning naming what each lies on.

    points : {id: PointSpec}; results : objects with ``id, kind, points, value, sigma``;
    xyz : {id: (3,) solved position (m) or None}.
    """
    out: list[Problem] = []
    for r in results:
        X = [xyz.get(q) for q in r.points]
        if r.value is not None and all(x is not None for x in X):
            bad = _degenerate(r.kind, [np.asarray(x, float) for x in X], r.value)
            if bad is not None:
                r.value, r.sigma = None, None
                code, why = bad
                out.append(Problem(code, f'{r.kind} "{r.id}" has no value: {why}', r.id, "warning"))
                continue
        groups = mixed_constraints(points, r.points)
        if groups:
            where = "; ".join(
                ", ".join(f"{n} on {constraint_words(points[n])}" for n in g) for g in groups
            )
            out.append(
                Problem(
                    "mixed_constraints",
                    f'{r.kind} "{r.id}" joins points on different kinds of constraint, not '
                    f"built on a common point ({where}): check that each is on the surface it "
                    "was placed on",
                    r.id,
                    "warning",
                )
            )
    return out
