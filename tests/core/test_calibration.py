import numpy as np
import pytest

from sv3dvision.core.calibration import (
    camera_from_vps,
    focal_from_vanishing_points,
    is_acute_triangle,
    principal_point_orthocentre,
)
from sv3dvision.core.orientation import (
    axis_tilt_swing,
    rotation_from_axis_tilt_swing,
    rotation_from_vanishing_points,
)
from sv3dvision.core.problems import GeometryError
from sv3dvision.core.scene import CameraPrior

from .synthetic import default_camera, look_rotation


def vps_of(cam):
    return {a: cam.vanishing_point(a) / np.linalg.norm(cam.vanishing_point(a)) for a in "XYZ"}


@pytest.mark.parametrize("yaw,pitch,roll", [(40, 15, 2), (30, 25, -5), (55, 10, 8), (20, 35, 0)])
def test_three_vp_recovers_K_and_R_exactly(yaw, pitch, roll):
    cam = default_camera(yaw=yaw, pitch=pitch, roll=roll, f=1300.0, cx=790.0, cy=615.0)
    vc = camera_from_vps(vps_of(cam), 1600, 1200, CameraPrior())
    c, mode = vc.camera, vc.mode
    assert mode == "3vp"
    assert abs(c.f - 1300.0) < 1e-6 * 1300 and abs(c.cx - 790) < 1e-6 and abs(c.cy - 615) < 1e-6
    assert np.allclose(c.R, cam.R, atol=1e-9)


def test_two_vp_level_camera_with_vertical_vp_at_infinity():
    cam = default_camera(yaw=35, pitch=0, roll=0, f=1500.0, cx=799.5, cy=599.5)
    hs = vps_of(cam)
    assert abs(hs["Z"][2]) < 1e-12
    vc = camera_from_vps(hs, 1600, 1200, CameraPrior())
    c, mode = vc.camera, vc.mode
    assert mode == "2vp"
    assert abs(c.f - 1500) < 1e-6 and abs(c.cx - 799.5) < 1e-6 and abs(c.cy - 599.5) < 1e-6
    assert np.allclose(c.R, cam.R, atol=1e-9)


def test_two_vp_uses_only_x_and_y():
    cam = default_camera(yaw=35, pitch=0, roll=0, f=1500.0, cx=799.5, cy=599.5)
    hs = vps_of(cam)
    del hs["Z"]
    vc = camera_from_vps(hs, 1600, 1200, CameraPrior())
    c = vc.camera
    assert abs(c.f - 1500) < 1e-6 and np.allclose(c.R, cam.R, atol=1e-9)


def test_known_camera_needs_only_rotation():
    cam = default_camera()
    prior = CameraPrior(focal_px=cam.f, principal_point=(cam.cx, cam.cy))
    hs = vps_of(cam)
    del hs["Y"]
    vc = camera_from_vps(hs, 1600, 1200, prior)
    c, mode = vc.camera, vc.mode
    assert mode == "known" and np.allclose(c.R, cam.R, atol=1e-9)


def test_known_focal_two_vp_puts_principal_point_on_the_circle():
    cam = default_camera(yaw=35, pitch=0, roll=0, f=1500.0, cx=799.5, cy=599.5)
    prior = CameraPrior(focal_px=1500.0, mode="2vp")
    vc = camera_from_vps(vps_of(cam), 1600, 1200, prior)
    c = vc.camera
    assert abs(c.cx - 799.5) < 1e-6 and abs(c.cy - 599.5) < 1e-6


def test_orthocentre_and_focal_closed_forms():
    p = principal_point_orthocentre(
        np.array([0.0, 0.0]), np.array([4.0, 0.0]), np.array([1.0, 3.0])
    )
    assert np.allclose(p, [1, 1])
    assert focal_from_vanishing_points(
        np.array([-1000.0, 0.0]), np.array([1000.0, 0.0]), np.zeros(2)
    ) == pytest.approx(1000)


def test_degenerate_geometry_is_reported():
    with pytest.raises(GeometryError) as e:
        focal_from_vanishing_points(np.array([100.0, 0.0]), np.array([300.0, 0.0]), np.zeros(2))
    assert e.value.problem.code == "focal_imaginary"
    obtuse = {
        "X": np.array([0.0, 0.0, 1.0]),
        "Y": np.array([1000.0, 0.0, 1.0]),
        "Z": np.array([500.0, 50.0, 1.0]),
    }
    with pytest.raises(GeometryError) as e:
        camera_from_vps(obtuse, 1000, 800, CameraPrior(mode="3vp"))
    assert e.value.problem.code == "obtuse_triangle"
    assert not is_acute_triangle(*(v[:2] for v in obtuse.values()))
    with pytest.raises(GeometryError) as e:
        principal_point_orthocentre(
            np.array([0.0, 0.0]), np.array([1.0, 1.0]), np.array([2.0, 2.0])
        )
    assert e.value.problem.code == "collinear_vps"


def test_rotation_axis_signs_are_right_handed_z_up():
    R = look_rotation(200, 10, 3)  # camera looking towards -X: X must flip to point away
    dirs = {a: (-1) ** k * R[:, k] for k, a in enumerate("XYZ")}  # arbitrary signs
    Rs = rotation_from_vanishing_points(dirs)
    assert np.isclose(np.linalg.det(Rs), 1.0)
    assert Rs[1, 2] < 0  # Z up: negative camera y
    assert Rs[2, 0] > 0  # X away from camera


@pytest.mark.parametrize(
    "yaw,pitch,roll", [(40, 15, 2), (130, -10, -20), (300, 60, 45), (10, 0, 0)]
)
def test_axis_tilt_swing_round_trip_and_meaning(yaw, pitch, roll):
    R = look_rotation(yaw, pitch, roll)
    a, t, s = axis_tilt_swing(R)
    assert t == pytest.approx(90 - pitch)  # tilt from the nadir
    assert a == pytest.approx((90 - yaw) % 360)  # clockwise from +Y
    assert np.allclose(rotation_from_axis_tilt_swing(a, t, s), R, atol=1e-9)


def test_upright_photo_has_swing_180():
    a, t, s = axis_tilt_swing(look_rotation(40, 15, 0))
    assert s == pytest.approx(180.0)


def test_auto_mode_prefers_the_more_precise_focal_length():
    """Oblique view: 3-VP; a nearly frontal view (X VP ~90 image widths away) with noisy lines:
    the orthocentre is too uncertain and 2-VP (principal point assumed) is more precise."""
    from sv3dvision.core.calibration import select_mode
    from sv3dvision.core.solve import solve_scene

    from .synthetic import make_scene

    oblique = solve_scene(
        make_scene(default_camera(), line_noise=1.0, rng=np.random.default_rng(3))
    )
    assert oblique.camera.mode == "3vp"
    frontal_cam = default_camera(yaw=89.4, pitch=12.0, roll=0.0, cx=799.5, cy=599.5)
    frontal = solve_scene(make_scene(frontal_cam, line_noise=1.0, rng=np.random.default_rng(3)))
    assert frontal.ok, frontal.problems
    assert frontal.camera.mode == "2vp"
    assert select_mode(frontal.vanishing_points, 1600, 1200, CameraPrior(mode="3vp")) == "3vp"
    assert abs(frontal.camera.f - frontal_cam.f) < 3 * np.sqrt(frontal.camera.cov_intrinsics[0, 0])
