"""Geometry drawn over the photo: the horizon and its 95 % band as curves of the photo, a
point snapped onto the image of a vertical line, a covariance ellipse, where a ray leaves a
rectangle.

Everything is in *pixels* (origin at the centre of the top-left pixel, v down; see
:mod:`sv3dvision.core`). Curves that must lie on the photo are returned in *distorted*
pixels: they are computed on the ideal (undistorted) image and each sample is distorted
with k1, k2. A rectangle is ``(left, top, right, bottom)`` in pixels.

``camera`` is anything with ``f``, ``cx``, ``cy`` (pixels), ``k1``, ``k2`` and, for the
horizon, ``horizon`` (the line ``(a, b, c)`` of the undistorted image) and
``horizon_edges`` (a :class:`~sv3dvision.core.horizon.HorizonEdges` or None): a solved
camera (``core.solve.CameraResult``) today.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from .frames import distort_pixels, undistort_pixels
from .rays import PinholeLike


class HorizonCamera(PinholeLike, Protocol):
    """A camera that knows its horizon (see the module doc)."""

    @property
    def horizon(self) -> np.ndarray: ...


Rect = tuple[float, float, float, float]  # left, top, right, bottom (pixels)


def _finite(x: Any) -> bool:
    try:
        return x is not None and math.isfinite(float(x))
    except (TypeError, ValueError):
        return False


def vertical_snap(
    anchor_xy: Any, cursor_xy: Any, camera: PinholeLike | None, vp_z: Any
) -> tuple[float, float]:
    """The point of the image of the vertical line through ``anchor_xy`` nearest to
    ``cursor_xy`` (both distorted pixels), in distorted pixels.

    The line joins the anchor and the vertical vanishing point ``vp_z`` (homogeneous
    ``(3,)``, undistorted pixels; at infinity it is a direction) in the undistorted image; the
    foot of the perpendicular from the cursor is distorted back. Without a camera or a
    vertical vanishing point, or when the anchor is the vanishing point, the cursor is
    returned unchanged.

    >>> from types import SimpleNamespace
    >>> cam = SimpleNamespace(f=500.0, cx=320.0, cy=240.0, k1=0.0, k2=0.0)
    >>> vertical_snap((100.0, 200.0), (130.0, 50.0), cam, np.array([0.0, 1.0, 0.0]))
    (100.0, 50.0)
    """
    if camera is None or vp_z is None:
        return (float(cursor_xy[0]), float(cursor_xy[1]))
    a, c = undistort_pixels(
        np.array([anchor_xy, cursor_xy], float),
        camera.f,
        camera.cx,
        camera.cy,
        camera.k1,
        camera.k2,
    )
    h = np.asarray(vp_z, float)
    d = h[:2] - h[2] * a  # direction anchor -> VP (homogeneous: valid at infinity too)
    n = np.linalg.norm(d)
    if n < 1e-12:
        return (float(cursor_xy[0]), float(cursor_xy[1]))
    d = d / n
    s = (c - a) @ d
    u = distort_pixels((a + s * d)[None, :], camera.f, camera.cx, camera.cy, camera.k1, camera.k2)[
        0
    ]
    return (float(u[0]), float(u[1]))


def ellipse_axes(cov: Any, chi2: float) -> tuple[float, float, float] | None:
    """``(semi-major, semi-minor, angle)`` of the ellipse ``x^T cov^-1 x = chi2`` of a (2, 2)
    covariance (pixels², so the axes are in pixels); the angle of the major axis in degrees
    from +u towards +v. None when ``cov`` is not a finite (2, 2) matrix.

    >>> ellipse_axes(np.diag([1.0, 4.0]), 1.0)
    (2.0, 1.0, 90.0)
    """
    cov = np.asarray(cov, float)
    if cov.shape != (2, 2) or not np.all(np.isfinite(cov)):
        return None
    w, V = np.linalg.eigh(0.5 * (cov + cov.T))
    w = np.clip(w, 0.0, None)
    a, b = math.sqrt(chi2 * w[1]), math.sqrt(chi2 * w[0])
    angle = math.degrees(math.atan2(V[1, 1], V[0, 1]))
    return a, b, angle


def border_point(rect: Rect, origin: np.ndarray, direction: Any) -> np.ndarray | None:
    """Where the ray ``origin + t direction`` (t > 0, pixels) leaves ``rect``, ``(2,)``; None
    for a zero or non-finite direction.

    >>> border_point((0.0, 0.0, 10.0, 10.0), np.array([5.0, 5.0]), np.array([1.0, 0.0])).tolist()
    [10.0, 5.0]
    """
    d = np.asarray(direction, float)
    if not np.all(np.isfinite(d)) or np.hypot(*d) == 0:
        return None
    left, top, right, bottom = rect
    ts = []
    for lo, hi, o, di in ((left, right, origin[0], d[0]), (top, bottom, origin[1], d[1])):
        if di > 0:
            ts.append((hi - o) / di)
        elif di < 0:
            ts.append((lo - o) / di)
    return origin + min(ts) * d if ts else None


def horizon_polyline(
    camera: HorizonCamera | None, rect: Rect, samples: int = 65
) -> np.ndarray | None:
    """The horizon across ``rect`` as ``(samples, 2)`` *distorted* pixels (a curve when
    k1, k2 != 0), or None when it does not cross the rectangle.

    ``camera.horizon`` is a line of the undistorted image; it is clipped to the rectangle,
    sampled, and each sample distorted with k1, k2 so it lies on the photo's horizon."""
    if camera is None:
        return None
    x0, y0, x1, y1 = rect
    if not (x1 > x0 and y1 > y0):
        return None
    a, b, c = (float(x) for x in camera.horizon)
    if not all(map(_finite, (a, b, c))):
        return None
    pts = []
    if abs(b) > 1e-12:
        for x in (x0, x1):
            pts.append((x, -(a * x + c) / b))
    if abs(a) > 1e-12:
        for y in (y0, y1):
            pts.append((-(b * y + c) / a, y))
    eps = 1e-6 * ((x1 - x0) + (y1 - y0))
    inside = [p for p in pts if x0 - eps <= p[0] <= x1 + eps and y0 - eps <= p[1] <= y1 + eps]
    if len(inside) < 2:
        return None
    p = np.asarray(inside[0])
    q = np.asarray(max(inside, key=lambda r: np.hypot(*(np.asarray(r) - inside[0]))))
    t = np.linspace(0.0, 1.0, samples)[:, None]
    und = p + t * (q - p)
    if camera.k1 or camera.k2:
        und = distort_pixels(und, camera.f, camera.cx, camera.cy, camera.k1, camera.k2)
    return und if np.all(np.isfinite(und)) else None


def horizon_band_polylines(camera: Any, rect: Rect, samples: int = 65) -> list[np.ndarray]:
    """The edges of the horizon's pointwise 95 % band across ``rect``, each ``(n, 2)``
    *distorted* pixels.

    At each column u the band is ``v(u) ± 1.96 σ(u)``, with ``σ(u)`` interpolated exactly from
    the covariance of the edge heights (:class:`~sv3dvision.core.horizon.HorizonEdges`): it
    narrows where the horizon is best known. Each edge is sampled, cut to the rows of the
    rectangle (with a margin of 5 % of its height, so a painter's clip makes the ends), then
    distorted with k1, k2 like the horizon itself. Empty when the camera, the heights or
    their σ are unknown."""
    he = getattr(camera, "horizon_edges", None)
    x0, y0, x1, y1 = rect
    if he is None or not (x1 > x0 and y1 > y0):
        return []
    u = np.linspace(x0, x1, samples)
    band = he.band(u)
    if band is None:
        return []
    v, half = band
    margin = 0.05 * (y1 - y0)
    out = []
    for side in (v - half, v + half):
        keep = (side >= y0 - margin) & (side <= y1 + margin) & np.isfinite(side)
        # consecutive runs of kept samples (the edge may leave the rectangle and come back)
        edges = np.flatnonzero(np.diff(np.r_[0, keep.astype(int), 0]))
        for a, b in zip(edges[0::2], edges[1::2]):
            if b - a < 2:
                continue
            pts = np.column_stack([u[a:b], side[a:b]])
            if camera.k1 or camera.k2:
                pts = distort_pixels(pts, camera.f, camera.cx, camera.cy, camera.k1, camera.k2)
            if np.all(np.isfinite(pts)):
                out.append(pts)
    return out
