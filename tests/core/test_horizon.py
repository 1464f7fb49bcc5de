"""The horizon's edge heights and their covariance (core.horizon), in the project solve and in
the calibration the automatic pipeline uses: exact values, degenerate cases, Monte Carlo.

The Monte Carlo runs are seeded (reproducible); their bounds leave room for the sampling error
of TRIALS trials (σ of a ratio of standard deviations ~ 1/sqrt(2 TRIALS) = 3.5 %, of a
coverage near 95 % over 2 TRIALS pooled intervals ~ 0.8 %), and fail for an error in the
propagation of 15 % in σ.

They use N_LINES lines per direction. The VP covariances take σ0 a posteriori from the lines'
residuals (N - 2 degrees of freedom per direction), so the reported σ is itself an estimate;
v ± 1.96 σ̂ then covers less than 95 % when the lines are few (Student's t, not the normal):
with 10 lines the σ still matches the scatter (RMS ratio 0.94-0.96) but only 88-90 % of the
intervals hold the truth, as for the focal length (89 %). 40 lines make σ̂ nearly exact, so the
coverage checks the propagation, not the σ0 estimate. What remains is the VP fit's own
optimism on Gaussian noise: its robust reweighting lowers σ0 (0.69 px where the endpoint
noise gives 0.71 px), so its σ is ~5 % small (here σ f: ratio 0.95, 94 % coverage); the
coverage bounds below (pooled >= 91 %, each edge >= 90 %) allow for that and still fail for
a σ 15 % too small.
"""

import json

import numpy as np
import pytest

from sv3dvision.core.calibration import calibrate
from sv3dvision.core.horizon import (
    MAX_RELATIVE_SIGMA_DY,
    HorizonEdges,
    edge_columns,
    edge_values,
    horizon_edges,
    line_edge_heights,
)
from sv3dvision.core.report_dict import finite
from sv3dvision.core.solve import solve_scene
from sv3dvision.core.statistics import Z95
from sv3dvision.core.vanishing import vanishing_point_from_segments

from .synthetic import default_camera, look_rotation, make_lines, make_scene

TRIALS = 400
N_LINES = 40
CHI2_2DOF_95 = 5.991464547107979
FLOOR_ONLY = {"A": dict(on="floor"), "B": dict(on="floor")}  # the reference's points: lines matter


def true_heights(cam):
    return edge_values(cam.f, cam.cx, cam.cy, cam.R, cam.width)[:2]


# --- exact values ------------------------------------------------------------------------


@pytest.mark.parametrize("yaw,pitch,roll", [(40, 15, 2), (10, -20, -12), (70, 60, 35), (0, 0, 0)])
def test_edge_heights_lie_on_the_horizon_line(yaw, pitch, roll):
    cam = default_camera(yaw=yaw, pitch=pitch, roll=roll)
    v = true_heights(cam)
    l = np.linalg.solve(cam.K.T, cam.R[:, 2])  # K^-T R e_Z, the horizon of CameraResult
    for u, vv in zip(edge_columns(cam.width), v):
        assert l @ np.array([u, vv, 1.0]) == pytest.approx(
            0.0, abs=1e-9 * np.linalg.norm(l) * cam.width
        )
    np.testing.assert_allclose(line_edge_heights(l, cam.width), v, rtol=1e-12, atol=1e-9)
    # a point at the camera's height, far away, projects onto the horizon
    X = cam.C + 1e6 * np.array([np.cos(np.radians(yaw)), np.sin(np.radians(yaw)), 0.0])
    uv = cam.project(X, distorted=False)[0]
    t = uv[0] / (cam.width - 1)
    assert uv[1] == pytest.approx((1 - t) * v[0] + t * v[1], abs=1e-3)


def test_columns_are_the_first_and_last_pixel_centres():
    assert edge_columns(640) == (0.0, 639.0)


def test_solve_reports_the_edge_heights_of_its_horizon():
    cam = default_camera()
    he = solve_scene(make_scene(cam)).camera.horizon_edges  # exact lines
    np.testing.assert_allclose(he.v, true_heights(cam), atol=1e-6)
    sol = solve_scene(make_scene(cam, line_noise=1.0))
    he = sol.camera.horizon_edges
    np.testing.assert_allclose(he.v, line_edge_heights(sol.camera.horizon, cam.width), atol=1e-9)
    assert he.u == (0.0, 1599.0) and he.position == "crosses the image" and he.reason is None
    d = sol.as_dict()["camera"]["horizon_edges_px"]
    json.dumps(d, allow_nan=False)
    assert d["u"] == [0.0, 1599.0] and len(d["v"]) == 2 and len(d["cov"]) == 2
    lo, hi = np.array(d["ci95"]).T
    np.testing.assert_allclose(hi - lo, 2 * Z95 * np.array(d["sigma"]))


def test_band_interpolates_the_covariance_exactly():
    he = HorizonEdges(
        (0.0, 99.0), v=np.array([10.0, 30.0]), cov=np.array([[4.0, -3.0], [-3.0, 9.0]])
    )
    v, half = he.band(np.array([0.0, 49.5, 99.0]))
    np.testing.assert_allclose(v, [10.0, 20.0, 30.0])
    np.testing.assert_allclose(half, Z95 * np.sqrt([4.0, 0.25 * (4 - 6 + 9), 9.0]))
    rng = np.random.default_rng(5)
    s = rng.multivariate_normal(he.v, he.cov, 20000)
    mid = 0.5 * (s[:, 0] + s[:, 1])
    assert np.std(mid) == pytest.approx(half[1] / Z95, rel=0.03)


def test_calibration_horizon_in_3vp_mode_is_the_line_through_the_x_and_y_vps():
    # the orthocentre makes the frame exactly orthogonal, so K^-T R e_Z = h_X x h_Y (up to scale)
    cam = default_camera(roll=7.0)
    lines = make_lines(cam, 10, np.random.default_rng(12345), 0.0)
    rng = np.random.default_rng(4)
    vps = {
        a: vanishing_point_from_segments(
            x + rng.normal(0.0, 1.0, x.shape),
            cam.width,
            cam.height,
            weighting="uniform",
            robust=True,
            sigma_px=1.0,
        )
        for a, x in lines.items()
    }
    cal = calibrate(vps, cam.width, cam.height)
    assert cal.mode == "3vp"
    np.testing.assert_allclose(
        cal.horizon_values[:2],
        line_edge_heights(np.cross(vps["X"].h, vps["Y"].h), cam.width),
        atol=1e-6,
    )
    assert cal.horizon_values[2] == pytest.approx(cal.R[1, 2])
    assert cal.cov_horizon.shape == (3, 3) and np.all(
        np.linalg.eigvalsh(cal.cov_horizon[:2, :2]) > 0
    )


# --- degenerate cases: data, not exceptions --------------------------------------------


def test_vertical_horizon_has_no_heights():
    # the camera rolled by 90 deg: the horizon is a vertical line of the photo
    R = look_rotation(30.0, 10.0, 90.0)
    vals = edge_values(1000.0, 800.0, 600.0, R, 1600)
    assert np.all(np.isnan(vals[:2])) and abs(vals[2]) < 1e-6
    he = horizon_edges(vals, np.eye(3), 1600, 1200)
    assert he.v is None and he.cov is None and he.sigma is None and he.ci95 is None
    assert "vertical" in he.reason and he.band(np.arange(3)) is None
    json.dumps(finite(he.as_dict()), allow_nan=False)


def test_camera_looking_straight_down_has_no_heights():
    R = look_rotation(30.0, 90.0, 0.0)
    he = horizon_edges(edge_values(1000.0, 800.0, 600.0, R, 1600), None, 1600, 1200)
    assert he.v is None and "infinity" in he.reason


def test_vertical_horizon_from_a_solve_is_reported_without_a_trace():
    cam = default_camera(roll=90.0, pitch=10.0, width=1200, height=1600, cx=590.0, cy=812.0)
    sol = solve_scene(make_scene(cam, point_specs=FLOOR_ONLY, measurements=[]))
    assert sol.camera is not None
    he = sol.camera.horizon_edges
    assert he.v is None and "vertical" in he.reason
    json.dumps(sol.as_dict(), allow_nan=False)


def test_nearly_vertical_horizon_within_its_uncertainty_gets_no_sigma():
    vals = np.array([-5000.0, 9000.0, 0.01])
    cov = np.diag([100.0, 100.0, (2 * MAX_RELATIVE_SIGMA_DY * 0.01) ** 2])
    he = horizon_edges(vals, cov, 640, 480)
    np.testing.assert_allclose(he.v, vals[:2])
    assert he.cov is None and he.sigma is None and "could be vertical" in he.reason
    ok = horizon_edges(
        vals, np.diag([100.0, 100.0, (0.5 * MAX_RELATIVE_SIGMA_DY * 0.01) ** 2]), 640, 480
    )
    assert ok.cov is not None and ok.reason is None


def test_horizon_off_the_image_keeps_its_heights_and_sigma():
    cam = default_camera(pitch=45.0)  # looking well down: the horizon is above the photo
    he = solve_scene(make_scene(cam, point_specs=FLOOR_ONLY, measurements=[])).camera.horizon_edges
    assert he.position == "above the image" and np.all(he.v < 0)
    assert he.sigma is not None and np.all(np.isfinite(he.sigma)) and he.reason is None
    up = horizon_edges(np.array([900.0, 1000.0, 0.9]), np.eye(3) * 1e-6, 640, 480)
    assert up.position == "below the image"


def test_non_finite_or_missing_covariance_is_a_reason():
    vals = np.array([100.0, 120.0, -0.9])
    he = horizon_edges(vals, np.full((3, 3), np.nan), 640, 480)
    assert he.v is not None and he.cov is None and "not finite" in he.reason
    he = horizon_edges(vals, None, 640, 480, "no camera")
    assert he.cov is None and he.reason == "no camera"
    assert horizon_edges(None, None, 640, 480).reason


# --- Monte Carlo: propagated σ against the scatter of repeated noisy solves -------------


def _mc_check(v, s, truth, what):
    """v, s: (TRIALS, 2) heights and σ; ``s2`` below: the reported σ's RMS over the trials."""
    mc = v.std(axis=0, ddof=1)
    reported = np.sqrt(np.mean(s**2, axis=0))
    ratio = reported / mc
    assert np.all((ratio > 0.85) & (ratio < 1.15)), (what, ratio.round(3))
    inside = np.abs(v - truth) <= Z95 * s
    assert 0.91 <= inside.mean() <= 0.98, (what, inside.mean(axis=0))
    assert np.all(inside.mean(axis=0) >= 0.90), (what, inside.mean(axis=0))
    z = (v.mean(axis=0) - truth) / (mc / np.sqrt(len(v)))
    assert np.all(np.abs(z) < 4), (what, z.round(2))  # unbiased to first order
    return ratio, inside.mean(axis=0)


@pytest.mark.slow
@pytest.mark.parametrize(
    "kw,trials,n_lines",
    [
        (dict(roll=10.0, pitch=20.0), TRIALS, N_LINES),
        (dict(k1=-0.05), 250, 25),
    ],  # the undistortion is dear
    ids=["rolled", "distorted"],
)
def test_solve_sigma_of_edge_heights_matches_monte_carlo(kw, trials, n_lines):
    cam = default_camera(**kw)
    rng = np.random.default_rng(2026)
    v, s, m2 = [], [], []
    for _ in range(trials):
        sol = solve_scene(
            make_scene(
                cam,
                rng=rng,
                line_noise=1.0,
                n_lines=n_lines,
                point_specs=FLOOR_ONLY,
                measurements=[],
            )
        )
        he = sol.camera.horizon_edges
        v.append(he.v)
        s.append(he.sigma)
        d = he.v - true_heights(cam)
        m2.append(d @ np.linalg.solve(he.cov, d))
    _mc_check(np.array(v), np.array(s), true_heights(cam), kw)
    # the joint 95 % region of both heights (chi2, 2 dof)
    joint = np.mean(np.array(m2) <= CHI2_2DOF_95)
    assert 0.90 <= joint <= 0.98, joint


@pytest.mark.slow
def test_calibration_sigma_of_edge_heights_matches_monte_carlo():
    """The automatic pipeline's source: VPs fitted to noisy segments -> calibrate()."""
    cam = default_camera(roll=-6.0, pitch=25.0, yaw=35.0)
    lines = make_lines(cam, N_LINES, np.random.default_rng(12345), 0.0)
    rng = np.random.default_rng(7)
    v, s = [], []
    for _ in range(TRIALS):
        vps = {
            a: vanishing_point_from_segments(
                x + rng.normal(0.0, 1.0, x.shape),
                cam.width,
                cam.height,
                weighting="uniform",
                robust=True,
                sigma_px=1.0,
            )
            for a, x in lines.items()
        }
        cal = calibrate(vps, cam.width, cam.height)
        assert cal.mode == "3vp"
        he = horizon_edges(cal.horizon_values, cal.cov_horizon, cam.width, cam.height)
        v.append(he.v)
        s.append(he.sigma)
    _mc_check(np.array(v), np.array(s), true_heights(cam), "calibration")


def test_automatic_result_without_camera_gives_reasons_not_traces():
    from sv3dvision.core.auto import AutoResult

    r = AutoResult(width=640, height=480)
    assert r.horizon_edges.v is None and "unknown" in r.horizon_edges.reason
    r.horizon = np.array([1.0, 0.0, -300.0])  # a vertical line (the X-Y fallback, no camera)
    he = r.horizon_edges
    assert he.v is None and "vertical" in he.reason
    r.horizon = np.array([0.0, -1.0, 200.0])
    he = r.horizon_edges
    np.testing.assert_allclose(he.v, [200.0, 200.0])
    assert he.cov is None and "could not be calibrated" in he.reason
    json.dumps(finite(he.as_dict()), allow_nan=False)
