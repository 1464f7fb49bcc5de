"""core.image_geometry: curves and points drawn over the photo, checked against a known
camera (tests/core/synthetic.py): the horizon is the image of the horizontal directions,
a snapped point lies on the image of a vertical line."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from sv3dvision.core.frames import undistort_pixels
from sv3dvision.core.horizon import HorizonEdges
from sv3dvision.core.image_geometry import (
    border_point,
    ellipse_axes,
    horizon_band_polylines,
    horizon_polyline,
    vertical_snap,
)
from sv3dvision.core.rays import ray_from_pixel

from .synthetic import default_camera


def _vp_z(cam) -> np.ndarray:
    """The vertical vanishing point ``K R e_Z`` (homogeneous, undistorted pixels)."""
    return cam.K @ cam.R[:, 2]


def _with_horizon(cam, horizon_edges=None):
    """The synthetic camera with the solver's horizon line K^-T R e_Z (undistorted px)."""
    line = np.linalg.solve(cam.K.T, cam.R[:, 2])
    return SimpleNamespace(
        f=cam.f,
        cx=cam.cx,
        cy=cam.cy,
        k1=cam.k1,
        k2=cam.k2,
        R=cam.R,
        C=cam.C,
        horizon=line / np.hypot(line[0], line[1]),
        horizon_edges=horizon_edges,
    )


def test_vertical_snap_lands_on_the_image_of_the_vertical_line():
    cam = default_camera(k1=-0.08, k2=0.01)
    foot = np.array([3.0, 2.0, 0.0])
    anchor = cam.project(foot)[0]
    head = cam.project(foot + [0, 0, 1.8])[0]
    # on the line already: unchanged
    np.testing.assert_allclose(vertical_snap(anchor, head, cam, _vp_z(cam)), head, atol=1e-6)
    # off the line: the result is the image of a point straight above the foot
    snapped = vertical_snap(anchor, head + [25.0, 3.0], cam, _vp_z(cam))
    d = ray_from_pixel(cam, *snapped)
    # the vertical plane through the camera and the foot contains the ray
    n = np.cross(foot - cam.C, [0.0, 0.0, 1.0])
    assert abs(n @ d) / (np.linalg.norm(n) * np.linalg.norm(d)) < 1e-9


def test_vertical_snap_without_a_camera_or_a_vertical_vp_keeps_the_cursor():
    cam = default_camera()
    assert vertical_snap((1.0, 2.0), (3.0, 4.0), None, _vp_z(cam)) == (3.0, 4.0)
    assert vertical_snap((1.0, 2.0), (3.0, 4.0), cam, None) == (3.0, 4.0)
    vp = _vp_z(cam)
    at_vp = vp[:2] / vp[2]
    assert vertical_snap(at_vp, (3.0, 4.0), cam, vp) == (3.0, 4.0)


def test_ellipse_axes_of_a_rotated_covariance():
    t = math.radians(30.0)
    Rt = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
    cov = Rt @ np.diag([9.0, 1.0]) @ Rt.T
    a, b, angle = ellipse_axes(cov, 5.991464547107979)
    assert a == pytest.approx(math.sqrt(5.991464547107979 * 9.0))
    assert b == pytest.approx(math.sqrt(5.991464547107979))
    assert (angle - 30.0) % 180.0 == pytest.approx(0.0, abs=1e-9)
    assert ellipse_axes(np.full((2, 2), np.nan), 1.0) is None
    assert ellipse_axes(np.eye(3), 1.0) is None


def test_border_point():
    rect = (-0.5, -0.5, 99.5, 59.5)
    np.testing.assert_allclose(
        border_point(rect, np.array([50.0, 30.0]), np.array([1.0, 1.0])), [79.5, 59.5]
    )
    np.testing.assert_allclose(
        border_point(rect, np.array([50.0, 30.0]), np.array([0.0, -2.0])), [50.0, -0.5]
    )
    assert border_point(rect, np.array([50.0, 30.0]), np.array([0.0, 0.0])) is None
    assert border_point(rect, np.array([50.0, 30.0]), np.array([np.inf, 0.0])) is None


@pytest.mark.parametrize("k1, k2", [(0.0, 0.0), (-0.08, 0.01)])
def test_horizon_polyline_is_the_image_of_the_horizontal_directions(k1, k2):
    cam = _with_horizon(default_camera(k1=k1, k2=k2, roll=4.0))
    rect = (-0.5, -0.5, 1599.5, 1199.5)
    poly = horizon_polyline(cam, rect, samples=33)
    assert poly.shape == (33, 2)
    for u, v in poly:
        d = ray_from_pixel(cam, u, v)
        assert abs(d[2]) / np.linalg.norm(d) < 1e-8
    if k1 == 0.0:  # straight across, from one side of the photo to the other
        assert {poly[0][0], poly[-1][0]} == {-0.5, 1599.5}


def test_horizon_polyline_off_the_photo_is_none():
    cam = _with_horizon(default_camera(pitch=60.0))  # looking down: the horizon is above
    assert horizon_polyline(cam, (-0.5, -0.5, 1599.5, 1199.5)) is None
    assert horizon_polyline(None, (-0.5, -0.5, 1599.5, 1199.5)) is None
    assert horizon_polyline(cam, (0.0, 0.0, 0.0, 10.0)) is None


def test_horizon_band_edges_are_v_plus_minus_1_96_sigma():
    edges = HorizonEdges(
        u=(0.0, 1599.0), v=np.array([500.0, 520.0]), cov=np.array([[16.0, 4.0], [4.0, 9.0]])
    )
    cam = _with_horizon(default_camera(), edges)
    lines = horizon_band_polylines(cam, (-0.5, -0.5, 1599.5, 1199.5), samples=5)
    assert len(lines) == 2
    low, high = lines
    u = np.linspace(-0.5, 1599.5, 5)
    np.testing.assert_allclose(low[:, 0], u)
    t = (u - 0.0) / 1599.0
    v = 500.0 + 20.0 * t
    sigma = np.sqrt((1 - t) ** 2 * 16.0 + 2 * t * (1 - t) * 4.0 + t**2 * 9.0)
    np.testing.assert_allclose(low[:, 1], v - 1.959963984540054 * sigma, rtol=1e-6)
    np.testing.assert_allclose(high[:, 1], v + 1.959963984540054 * sigma, rtol=1e-6)
    assert horizon_band_polylines(_with_horizon(default_camera()), (0, 0, 10, 10)) == []
    unknown = HorizonEdges(u=(0.0, 1599.0), v=np.array([500.0, 520.0]), cov=None)
    assert horizon_band_polylines(_with_horizon(default_camera(), unknown), (0, 0, 10, 10)) == []


def test_horizon_band_is_distorted_like_the_horizon():
    edges = HorizonEdges(u=(0.0, 1599.0), v=np.array([500.0, 520.0]), cov=np.eye(2))
    cam = _with_horizon(default_camera(k1=-0.08), edges)
    low = horizon_band_polylines(cam, (-0.5, -0.5, 1599.5, 1199.5), samples=9)[0]
    und = undistort_pixels(low, cam.f, cam.cx, cam.cy, cam.k1, cam.k2)
    np.testing.assert_allclose(und[:, 0], np.linspace(-0.5, 1599.5, 9), atol=1e-6)
