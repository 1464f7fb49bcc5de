"""Conversions between the named frames: pixel, conditioned pixel, normalised camera.

Conventions are those of :mod:`sv3dvision.core`. Arrays of points have shape ``(N, 2)``
(pixel or normalised) or ``(N, 3)`` (homogeneous).
"""

from __future__ import annotations

import numpy as np


def homogeneous(xy: np.ndarray) -> np.ndarray:
    """Homogeneous coordinates of points, by appending ones.

    Args:
        xy: ``(..., 2)`` points (pixel or normalised).

    Returns:
        ``(..., 3)`` the same points with a last coordinate 1.

    >>> homogeneous(np.array([[2.0, 3.0]])).tolist()
    [[2.0, 3.0, 1.0]]
    """
    xy = np.asarray(xy, dtype=float)
    return np.concatenate([xy, np.ones(xy.shape[:-1] + (1,))], axis=-1)


def intrinsic_matrix(f: float, cx: float, cy: float) -> np.ndarray:
    """The intrinsic matrix of a camera with square pixels and no skew.

    Args:
        f: focal length in pixels.
        cx, cy: principal point in pixels (origin at the centre of the top-left pixel).

    Returns:
        ``(3, 3)`` ``K = [[f, 0, cx], [0, f, cy], [0, 0, 1]]``, undistorted pixels from
        normalised camera coordinates.
    """
    return np.array([[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]])


def conditioning_matrix(width: int, height: int) -> np.ndarray:
    """Similarity T taking pixels to *conditioned* coordinates: centred, scaled by half the
    larger image side, so image points have coordinates of order 1.

    Vanishing points and lines are estimated in this frame (a pseudo-calibrated Gaussian
    sphere), which keeps the homogeneous algebra well conditioned whatever the image size.
    """
    s = 0.5 * max(width, height)
    cx, cy = (width - 1) / 2.0, (height - 1) / 2.0
    return np.array([[1.0 / s, 0.0, -cx / s], [0.0, 1.0 / s, -cy / s], [0.0, 0.0, 1.0]])


def normalised_from_pixel(uv: np.ndarray, f: float, cx: float, cy: float) -> np.ndarray:
    """Normalised camera coordinates of undistorted pixels: ``((u - cx) / f, (v - cy) / f)``.

    Args:
        uv: ``(..., 2)`` undistorted pixels (u right, v down).
        f: focal length in pixels; cx, cy: principal point in pixels.

    Returns:
        ``(..., 2)`` normalised coordinates (camera frame x right, y down, z = 1 plane).

    >>> normalised_from_pixel(np.array([[1100.0, 440.0]]), 1000.0, 960.0, 540.0).tolist()
    [[0.14, -0.1]]
    """
    uv = np.asarray(uv, dtype=float)
    return np.stack([(uv[..., 0] - cx) / f, (uv[..., 1] - cy) / f], axis=-1)


def pixel_from_normalised(xy: np.ndarray, f: float, cx: float, cy: float) -> np.ndarray:
    """Undistorted pixels of normalised camera coordinates: ``(f x + cx, f y + cy)``; the
    inverse of :func:`normalised_from_pixel`.

    Args:
        xy: ``(..., 2)`` normalised coordinates (camera frame, z = 1 plane).
        f: focal length in pixels; cx, cy: principal point in pixels.

    Returns:
        ``(..., 2)`` undistorted pixels.

    >>> pixel_from_normalised(np.array([[0.14, -0.1]]), 1000.0, 960.0, 540.0).tolist()
    [[1100.0, 440.0]]
    """
    xy = np.asarray(xy, dtype=float)
    return np.stack([f * xy[..., 0] + cx, f * xy[..., 1] + cy], axis=-1)


def distort_normalised(xy: np.ndarray, k1: float, k2: float) -> np.ndarray:
    """OpenCV's radial model: ``x_d = x_n (1 + k1 r^2 + k2 r^4)``, ``r = |x_n|``.

    Args:
        xy: ``(..., 2)`` undistorted normalised coordinates.
        k1, k2: radial coefficients (``k1 < 0``: barrel distortion).

    Returns:
        ``(..., 2)`` distorted normalised coordinates.
    """
    xy = np.asarray(xy, dtype=float)
    r2 = np.sum(xy * xy, axis=-1, keepdims=True)
    out: np.ndarray = xy * (1.0 + k1 * r2 + k2 * r2 * r2)
    return out


def undistort_normalised(
    xy_d: np.ndarray, k1: float, k2: float, iterations: int = 50
) -> np.ndarray:
    """Invert :func:`distort_normalised` by Newton's method on the radius.

    The radial model maps radius ``r`` to ``r_d = r (1 + k1 r^2 + k2 r^4)``; the direction is
    unchanged, so only the scalar radius is solved. Converges to ~1e-15 in a few steps for
    the distortions of real lenses (the model must be monotonic over the image).
    """
    xy_d = np.asarray(xy_d, dtype=float)
    if k1 == 0.0 and k2 == 0.0:
        return xy_d.copy()
    rd = np.sqrt(np.sum(xy_d * xy_d, axis=-1))
    r = rd.copy()
    r2, g, dg = np.empty_like(r), np.empty_like(r), np.empty_like(r)
    k1_3, k2_5 = 3.0 * k1, 5.0 * k2
    for _ in range(iterations):
        # g = r (1 + k1 r^2 + k2 r^4) - rd and dg = g' = 1 + 3 k1 r^2 + 5 k2 r^4 in Horner
        # form, in place (this runs inside the distortion fit's every residual evaluation)
        np.multiply(r, r, out=r2)
        np.multiply(r2, k2, out=g)
        g += k1
        g *= r2
        g += 1.0
        g *= r
        g -= rd
        np.multiply(r2, k2_5, out=dg)
        dg += k1_3
        dg *= r2
        dg += 1.0
        dg[np.abs(dg) < 1e-12] = 1e-12
        g /= dg  # the Newton step
        r -= g
        if np.all(np.abs(g) < 1e-15):
            break
    scale = np.where(rd > 0, r / np.where(rd > 0, rd, 1.0), 1.0)
    return xy_d * scale[..., None]


def undistort_pixels(
    uv_d: np.ndarray, f: float, cx: float, cy: float, k1: float, k2: float
) -> np.ndarray:
    """Undistorted pixels of distorted ones (as in the photo), the same K on both sides.

    Args:
        uv_d: ``(..., 2)`` distorted pixels (positions in the photo as displayed).
        f, cx, cy: intrinsics in pixels; k1, k2: OpenCV radial coefficients.

    Returns:
        ``(..., 2)`` undistorted pixels (a copy when k1 = k2 = 0).
    """
    if k1 == 0.0 and k2 == 0.0:
        return np.asarray(uv_d, dtype=float).copy()
    xn = undistort_normalised(normalised_from_pixel(uv_d, f, cx, cy), k1, k2)
    return pixel_from_normalised(xn, f, cx, cy)


def distort_pixels(
    uv: np.ndarray, f: float, cx: float, cy: float, k1: float, k2: float
) -> np.ndarray:
    """Distorted pixels (where a point appears in the photo) of undistorted ones.

    Args:
        uv: ``(..., 2)`` undistorted pixels.
        f, cx, cy: intrinsics in pixels; k1, k2: OpenCV radial coefficients.

    Returns:
        ``(..., 2)`` distorted pixels (a copy when k1 = k2 = 0).
    """
    if k1 == 0.0 and k2 == 0.0:
        return np.asarray(uv, dtype=float).copy()
    xd = distort_normalised(normalised_from_pixel(uv, f, cx, cy), k1, k2)
    return pixel_from_normalised(xd, f, cx, cy)


def unit(v: np.ndarray) -> np.ndarray:
    """``v / |v|`` along the last axis (the 1-D case written out: it is in every hot loop)."""
    v = np.asarray(v, dtype=float)
    if v.ndim == 1:
        one: np.ndarray = v / np.sqrt(v @ v)
        return one
    out: np.ndarray = v / np.linalg.norm(v, axis=-1, keepdims=True)
    return out


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (np.cross is slow for single vectors)."""
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def tangent_basis(v: np.ndarray) -> np.ndarray:
    """Orthonormal ``(3, 2)`` basis of the plane orthogonal to the unit 3-vector ``v``.

    Used to perturb a point on the unit sphere with two parameters: ``unit(v + B @ d)``.
    """
    x, y, z = np.asarray(v, float) / np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    # b1 = v x a with a = e_x (or e_y when v is near e_x); written out: np.cross is slow on 3-vectors
    if abs(x) < 0.9:
        b1 = np.array([0.0, z, -y])
    else:
        b1 = np.array([-z, 0.0, x])
    b1 /= np.sqrt(b1 @ b1)
    b2 = np.array([y * b1[2] - z * b1[1], z * b1[0] - x * b1[2], x * b1[1] - y * b1[0]])
    return np.stack([b1, b2], axis=1)
