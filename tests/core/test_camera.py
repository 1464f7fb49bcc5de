"""core.camera: the one Camera type, its conventions and its doctests."""

from __future__ import annotations

import doctest

import cv2
import numpy as np
import pytest

from sv3dvision.core import camera as camera_module
from sv3dvision.core import frames, propagation, statistics
from sv3dvision.core.camera import Camera

from .synthetic import WORLD, default_camera, make_scene


@pytest.mark.parametrize("module", [camera_module, propagation, frames, statistics])
def test_doctests(module):
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0


def test_world_camera_pixel_round_trips():
    cam = default_camera(k1=-0.08, k2=0.01)
    X = np.array([WORLD[p] for p in ("A", "Ph", "Wq")], float)
    Xc = cam.camera_from_world(X)
    assert np.allclose(cam.world_from_camera(Xc), X, atol=1e-12)
    assert np.allclose(Xc, (cam.R @ (X - cam.C).T).T)  # X_cam = R (X_world - C)
    assert np.allclose(cam.t, -cam.R @ cam.C)
    uv = cam.project(X, distorted=False)
    rays = cam.ray_directions(uv)
    along = (X - cam.C) / np.linalg.norm(X - cam.C, axis=1, keepdims=True)
    assert np.allclose(rays, along, atol=1e-12)
    assert np.allclose(cam.undistort(cam.project(X)), uv, atol=1e-9)


def test_project_is_opencv_project_points():
    cam = default_camera(k1=-0.08, k2=0.01)
    X = np.array([WORLD[p] for p in WORLD], float)
    rvec, _ = cv2.Rodrigues(cam.R)
    uv, _ = cv2.projectPoints(X, rvec, cam.t, cam.K, np.array([cam.k1, cam.k2, 0.0, 0.0, 0.0]))
    assert np.allclose(cam.project(X), uv.reshape(-1, 2), atol=1e-9)


def test_vanishing_point_is_the_image_of_a_far_point_along_the_axis():
    cam = default_camera()
    for k, a in enumerate("XYZ"):
        far = cam.C + 1e7 * np.eye(3)[k]
        h = cam.vanishing_point(a)
        assert np.allclose(cam.project(far, distorted=False)[0], h[:2] / h[2], atol=1e-3)


def test_a_camera_without_centre_says_so():
    with pytest.raises(ValueError, match="centre"):
        Camera(1000.0, 500.0, 400.0).project(np.zeros((1, 3)))


def test_the_solve_produces_the_camera_it_was_given():
    from sv3dvision.core.solve import solve_scene

    cam = default_camera(k1=-0.05)
    sol = solve_scene(make_scene(cam))
    got = sol.camera.camera
    assert isinstance(got, Camera) and got.k1 == cam.k1
    assert np.allclose(got.K, cam.K, rtol=1e-7)
    # datum: the world origin is the first reference point A
    X = np.array(WORLD["Ph"]) - WORLD["A"]
    assert np.allclose(got.project(X), cam.project(np.array(WORLD["Ph"])), atol=1e-5)


def test_the_project_and_the_solver_share_one_camera_type():
    from sv3dvision.core.scene import CameraPrior
    from sv3dvision.model.project import CameraKnowns, ImageRef, Project

    assert CameraKnowns is CameraPrior
    assert isinstance(Project(ImageRef("x.jpg")).camera, CameraPrior)


def test_a_calibration_gives_its_camera():
    from sv3dvision.core.calibration import calibrate
    from sv3dvision.core.solve import solve_scene

    cam = default_camera()
    sol = solve_scene(make_scene(cam))
    cal = calibrate(sol.vanishing_points, cam.width, cam.height)
    assert isinstance(cal.camera, Camera) and cal.camera.C is None
    assert np.allclose(cal.camera.K, cam.K, rtol=1e-7) and np.allclose(
        cal.camera.R, cam.R, atol=1e-7
    )
