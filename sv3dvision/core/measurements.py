"""Metric measurements from 3-D points: distance, height, area, angle.

Values in metres, square metres and degrees. Their σ comes from
:mod:`sv3dvision.core.propagation` applied to exactly these functions.
"""

from __future__ import annotations

import math

import numpy as np

from .problems import GeometryError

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
        return angle_measure(P)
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
