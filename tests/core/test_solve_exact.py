"""Exact synthetic data: everything recovered to 1e-6 relative (issue 2, "Done means")."""

import numpy as np
import pytest

from sv3dvision.core.scene import CameraPrior, PointSpec, ReferenceSpec
from sv3dvision.core.solve import solve_scene

from .synthetic import WORLD, default_camera, make_scene, truth_value

CAMERAS = {
    "oblique": dict(),
    "barrel": dict(k1=-0.08, k2=0.01),
    "pincushion_offcentre": dict(k1=0.04, cx=860.0, cy=560.0),
    "steep": dict(pitch=32.0, yaw=50.0, roll=-4.0, C=(0.5, 0.4, 2.2)),
    "level_2vp": dict(pitch=0.0, roll=0.0, cx=799.5, cy=599.5),
}


@pytest.mark.parametrize("name", list(CAMERAS))
def test_exact_points_give_exact_camera_and_measurements(name):
    cam = default_camera(**CAMERAS[name])
    sol = solve_scene(make_scene(cam))
    assert sol.ok, sol.problems
    c = sol.camera
    assert c.f == pytest.approx(cam.f, rel=1e-6)
    assert c.cx == pytest.approx(cam.cx, abs=1e-6 * cam.f) and c.cy == pytest.approx(
        cam.cy, abs=1e-6 * cam.f
    )
    assert np.allclose(c.R, cam.R, atol=1e-6)
    # datum: origin at the first reference point A
    assert np.allclose(c.C, cam.C - np.array(WORLD["A"]), atol=1e-6)
    for m in sol.measurements:
        assert m.value == pytest.approx(truth_value(m.kind, m.points), rel=1e-6), m.id
        assert m.sigma > 0 and np.isfinite(m.sigma)
    for pid, p in sol.points.items():
        assert np.allclose(p.xyz, np.array(WORLD[pid]) - WORLD["A"], atol=1e-6), pid
    assert c.mode == ("2vp" if name == "level_2vp" else "3vp")


def test_horizon_passes_through_horizontal_vps():
    cam = default_camera()
    sol = solve_scene(make_scene(cam))
    l = sol.camera.horizon
    for a in "XY":
        h = sol.vanishing_points[a].h
        assert abs(l @ h) / np.linalg.norm(h) < 1e-9


def test_known_focal_and_principal_point():
    cam = default_camera()
    prior = CameraPrior(focal_px=cam.f, principal_point=(cam.cx, cam.cy))
    sol = solve_scene(make_scene(cam, prior=prior))
    assert sol.ok and sol.camera.mode == "known"
    assert np.allclose(sol.camera.cov_intrinsics, 0)
    for m in sol.measurements:
        assert m.value == pytest.approx(truth_value(m.kind, m.points), rel=1e-6)


def test_redundant_references_give_residuals_and_sigma0():
    cam = default_camera()
    inp = make_scene(cam, ref_sigma=0.002)
    d = float(np.linalg.norm(np.subtract(WORLD["T1"], WORLD["P"])))
    inp.references.append(ReferenceSpec(("T1", "P"), d + 0.004, 0.002))
    sol = solve_scene(inp)
    adj = sol.adjustment
    assert adj.dof == 1 and adj.sigma0 is not None and adj.sigma0 > 0
    res = [r["residual"] for r in adj.residuals]
    assert res[0] > 0 and res[1] < 0  # the inconsistent second reference pulls the scale up


def test_control_points_fix_the_datum():
    cam = default_camera()
    inp = make_scene(cam)
    for pid in ("A", "W1"):
        p = inp.points[pid]
        inp.points[pid] = PointSpec(pid, p.xy, on="known", xyz=WORLD[pid], sigma_xyz=(0.001,) * 3)
    sol = solve_scene(inp)
    assert sol.ok, sol.problems
    assert np.allclose(sol.camera.C, cam.C, atol=1e-6)  # world datum of the control points
    for m in sol.measurements:
        assert m.value == pytest.approx(truth_value(m.kind, m.points), rel=1e-6)


def test_no_reference_gives_intrinsics_orientation_and_angles_only():
    cam = default_camera()
    inp = make_scene(cam)
    inp.references = []
    sol = solve_scene(inp)
    assert sol.ok
    assert sol.camera.f == pytest.approx(cam.f, rel=1e-9) and sol.camera.C is None
    for m in sol.measurements:
        if m.kind == "angle":
            assert m.value == pytest.approx(truth_value(m.kind, m.points), rel=1e-6)
        else:
            assert m.value is None and m.sigma is None
    assert any(p.code == "no_scale" for p in sol.problems)
    d = sol.as_dict()
    assert d["camera"]["center"] is None and d["points"]["A"]["xyz"] is None


def test_lines_only_project():
    cam = default_camera()
    inp = make_scene(cam)
    inp.points, inp.references, inp.measurements = {}, [], []
    sol = solve_scene(inp)
    assert sol.ok and sol.camera.f == pytest.approx(cam.f, rel=1e-9)
