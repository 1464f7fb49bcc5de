"""Rays from the photo into the world: a pixel's viewing ray, where it meets the floor, and
the photo's corners placed in the scene (the camera frustum).

Frames and units follow :mod:`sv3dvision.core` (pixel origin at the centre of the top-left
pixel, v down; ``X_cam = R (X_world - C)``; world in metres, Z up, floor ``Z = 0``).

``camera`` is anything with the attributes ``f``, ``cx``, ``cy`` (pixels), ``k1``, ``k2``
(radial distortion), ``R`` ((3, 3) world-to-camera) and ``C`` ((3,) camera centre, metres,
or None while the scale is unknown): a solved camera (``core.solve.CameraResult``) today.
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np

from .frames import intrinsic_matrix, undistort_pixels


class PinholeLike(Protocol):
    """What these functions read of a camera (pixels, metres; see the module doc)."""

    @property
    def f(self) -> float: ...
    @property
    def cx(self) -> float: ...
    @property
    def cy(self) -> float: ...
    @property
    def k1(self) -> float: ...
    @property
    def k2(self) -> float: ...
    @property
    def R(self) -> np.ndarray: ...
    @property
    def C(self) -> np.ndarray | None: ...


def ray_from_pixel(camera: PinholeLike, u: float, v: float) -> np.ndarray:
    """World direction ``(3,)`` (not normalised, positive depth) of the ray through the
    *distorted* pixel ``(u, v)``: the pixel is undistorted with k1, k2, then
    ``d = R^T K^-1 (u', v', 1)``.

    >>> from types import SimpleNamespace
    >>> cam = SimpleNamespace(f=100.0, cx=50.0, cy=40.0, k1=0.0, k2=0.0, R=np.eye(3), C=None)
    >>> ray_from_pixel(cam, 150.0, 40.0).tolist()
    [1.0, 0.0, 1.0]
    """
    und = undistort_pixels(
        np.array([[u, v]], float), camera.f, camera.cx, camera.cy, camera.k1, camera.k2
    )[0]
    K = intrinsic_matrix(camera.f, camera.cx, camera.cy)
    return np.asarray(camera.R, float).T @ np.linalg.solve(K, np.array([und[0], und[1], 1.0]))


def floor_point(camera: PinholeLike | None, u: float, v: float) -> np.ndarray | None:
    """World point ``(3,)`` (m) on the floor ``Z = 0`` seen at the distorted pixel ``(u, v)``.

    None when ``camera`` or its centre ``C`` is unknown, or when the ray does not reach the
    floor in front of the camera (at or above the horizon).

    >>> from types import SimpleNamespace
    >>> R = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # looking along +Y, level
    >>> cam = SimpleNamespace(f=100.0, cx=50.0, cy=40.0, k1=0.0, k2=0.0, R=R, C=[0, 0, 1.5])
    >>> floor_point(cam, 50.0, 90.0).tolist()  # 50 px below the centre: 1.5 m down in 3 m
    [0.0, 3.0, 0.0]
    >>> floor_point(cam, 50.0, 30.0) is None  # above the horizon
    True
    """
    if camera is None or camera.C is None:
        return None
    ray = ray_from_pixel(camera, u, v)
    C = np.asarray(camera.C, float)
    if abs(ray[2]) < 1e-12:
        return None
    t = -C[2] / ray[2]
    if not (t > 0 and math.isfinite(t)):
        return None
    point: np.ndarray = C + t * ray
    return point


def image_corners_at_depth(
    camera: PinholeLike, width: int, height: int, depth: float
) -> np.ndarray:
    """World corners ``(4, 3)`` (m) of the photo's ideal (undistorted) image placed in front
    of the camera at ``depth`` m along the optical axis: top-left, top-right, bottom-right,
    bottom-left as the photo is displayed. The photo spans ``[-0.5, W - 0.5] x [-0.5, H - 0.5]``
    pixels. Needs ``camera.C``.

    >>> from types import SimpleNamespace
    >>> cam = SimpleNamespace(f=100.0, cx=49.5, cy=39.5, k1=0.0, k2=0.0, R=np.eye(3), C=[0, 0, 0])
    >>> image_corners_at_depth(cam, 100, 80, 2.0)[0].tolist()
    [-1.0, -0.8, 2.0]
    """
    W, H = width, height
    uv = np.array([[-0.5, -0.5], [W - 0.5, -0.5], [W - 0.5, H - 0.5], [-0.5, H - 0.5]])
    K = intrinsic_matrix(camera.f, camera.cx, camera.cy)
    rays = np.linalg.solve(K, np.column_stack([uv, np.ones(4)]).T)  # camera frame, z = 1
    R = np.asarray(camera.R, float)
    corners: np.ndarray = (np.asarray(camera.C, float)[:, None] + depth * (R.T @ rays)).T
    return corners
