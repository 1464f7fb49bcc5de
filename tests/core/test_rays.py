"""core.rays: a pixel's ray, its floor point and the photo's corners in the scene, checked
against a known camera (tests/core/synthetic.py) that projects world points."""

from types import SimpleNamespace

import numpy as np
import pytest

from sv3dvision.core.rays import floor_point, image_corners_at_depth, ray_from_pixel

from .synthetic import default_camera


@pytest.mark.parametrize("k1, k2", [(0.0, 0.0), (-0.08, 0.01)])
def test_floor_point_recovers_floor_points_seen_through_distortion(k1, k2):
    cam = default_camera(k1=k1, k2=k2)
    rng = np.random.default_rng(3)
    X = np.column_stack([rng.uniform(1.5, 4.0, 20), rng.uniform(1.0, 3.5, 20), np.zeros(20)])
    for Xi, (u, v) in zip(X, cam.project(X)):
        got = floor_point(cam, u, v)
        assert got is not None
        np.testing.assert_allclose(got, Xi, atol=1e-6)


def test_floor_point_is_none_above_the_horizon_or_without_a_position():
    cam = default_camera()
    forward = cam.R[2] * [1, 1, 0]  # the optical axis, levelled: far points at eye height
    up = cam.C + 20.0 * forward / np.linalg.norm(forward) + [0.0, 0.0, 2.0]
    u, v = cam.project(up)[0]
    assert floor_point(cam, u, v) is None
    assert floor_point(None, u, v) is None
    no_scale = SimpleNamespace(**{**vars(cam), "C": None})
    assert floor_point(no_scale, 800.0, 1100.0) is None


def test_ray_from_pixel_points_at_what_the_pixel_sees():
    cam = default_camera(k1=-0.05)
    X = np.array([2.0, 3.0, 1.2])
    u, v = cam.project(X)[0]
    d = ray_from_pixel(cam, u, v)
    along = (X - cam.C) / np.linalg.norm(X - cam.C)
    np.testing.assert_allclose(d / np.linalg.norm(d), along, atol=1e-9)
    assert (cam.R @ d)[2] > 0  # in front of the camera


def test_image_corners_at_depth_project_back_onto_the_photo_corners():
    cam = default_camera()
    corners = image_corners_at_depth(cam, cam.width, cam.height, 0.7)
    W, H = cam.width, cam.height
    expected = [[-0.5, -0.5], [W - 0.5, -0.5], [W - 0.5, H - 0.5], [-0.5, H - 0.5]]
    np.testing.assert_allclose(cam.project(corners, distorted=False), expected, atol=1e-9)
    depth = (cam.R @ (corners - cam.C).T)[2]
    np.testing.assert_allclose(depth, 0.7, atol=1e-12)
