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
    raise GeometryError("bad_point_count", "an angle takes 3 points (vertex in the middle) or 4 (two segments)")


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
