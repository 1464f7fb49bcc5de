"""The horizon's model errors (core.auto_horizon): directions taken as level are level only to
about HORIZONTAL_ELEVATION_SIGMA_DEG, the vertical is plumb only to VERTICAL_SIGMA_DEG.

Checked on exact geometry (the derivatives of a VP with respect to those angles) and by Monte
Carlo on synthetic scenes drawn from that very model: the reported 95 % ellipse of the edge
heights must hold the true horizon about 95 % of the time, and without the model errors it
does not (what ECD's street photos showed: 19 % of half A)."""

from types import SimpleNamespace

import numpy as np
import pytest

import sv3dvision.core.auto_horizon as ah
from sv3dvision.core.auto import AutoResult
from sv3dvision.core.calibration import Calibration, calibrate
from sv3dvision.core.frames import unit
from sv3dvision.core.vanishing import vanishing_point_from_segments

from .synthetic import look_rotation

W, H = 1200, 900
PP = np.array([(W - 1) / 2.0, (H - 1) / 2.0])


def _K(f=900.0):
    return np.array([[f, 0, PP[0]], [0, f, PP[1]], [0, 0, 1.0]])


def _level(deg):
    a = np.radians(deg)
    return np.array([np.cos(a), np.sin(a), 0.0])


def _rotate(d, axis, angle):
    """``d`` turned by ``angle`` (rad) about unit ``axis`` (Rodrigues)."""
    k = unit(np.asarray(axis, float))
    return d * np.cos(angle) + np.cross(k, d) * np.sin(angle) + k * (k @ d) * (1 - np.cos(angle))


def _aligned(h, ref):
    h = unit(h)
    return h if h @ ref >= 0 else -h


def test_elevation_and_lean_derivatives_match_the_geometry():
    K, R = _K(), look_rotation(30.0, 12.0, 2.0)
    z = R[:, 2]
    res = SimpleNamespace(
        calibration=None, frame=SimpleNamespace(f=900.0), vps={"Z": SimpleNamespace(h=K @ z)}
    )
    eps = 1e-6
    for deg in (0.0, 50.0, 100.0):
        d = R @ _level(deg)
        h0 = unit(K @ d)
        (J,) = ah.elevation_jacobians(res, [SimpleNamespace(h=h0)], PP)
        # elevation towards the vertical: d -> d + e z (to first order, d cos e + z sin e)
        h1 = _aligned(K @ (d * np.cos(eps) + z * np.sin(eps)), h0)
        np.testing.assert_allclose(J, (h1 - h0) / eps, atol=1e-5 * np.linalg.norm(J))
    Jz = ah.lean_jacobians(res, PP)
    hz = unit(K @ z)
    # a lean of the vertical about any axis orthogonal to it moves h within the span of Jz
    for axis in (R @ _level(0.0), R @ _level(70.0)):
        dz = _aligned(K @ _rotate(z, axis, eps), hz) - hz
        coef, *_ = np.linalg.lstsq(Jz, dz / eps, rcond=None)
        np.testing.assert_allclose(Jz @ coef, dz / eps, atol=1e-4 * np.linalg.norm(dz / eps))
        assert np.linalg.norm(coef) == pytest.approx(1.0, rel=1e-3)  # unit rate: an angle


def _segments(K, R, d, rng, n=40, noise_px=0.3):
    """(n, 4) image segments of 3-D lines along world direction ``d`` inside the photo."""
    out = []
    C = np.array([0.0, 0.0, 1.5])
    while len(out) < n:
        P = np.array([rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(0.0, 8.0)])
        Xc = R @ (np.stack([P, P + d * rng.uniform(1.0, 4.0)]) - C).T
        if np.any(Xc[2] < 1.0):
            continue
        uv = (K @ Xc)[:2] / (K @ Xc)[2]
        if np.any(uv < 5) or np.any(uv[0] > W - 5) or np.any(uv[1] > H - 5):
            continue
        if np.hypot(*(uv[:, 1] - uv[:, 0])) >= 80:
            out.append(uv.T.ravel())
    return np.array(out) + rng.normal(0.0, noise_px, (n, 4))


def _draw(rng, elevation_deg, lean_deg):
    """One scene: X, Y elevated by N(0, elevation_deg), the vertical leaning by N(0, lean_deg)
    about two horizontal axes; the result's horizon edges (as the module's model errors say)
    and the true ones (of the true vertical: the image of the plane orthogonal to it)."""
    K = _K(rng.uniform(800.0, 1100.0))
    R = look_rotation(rng.uniform(10, 80), rng.uniform(5, 15), rng.uniform(-3, 3))
    se, sv = np.radians(elevation_deg), np.radians(lean_deg)
    z = np.array([0.0, 0.0, 1.0])
    dirs = {
        "X": _rotate(_level(0.0), _level(90.0), -rng.normal(0.0, se)),
        "Y": _rotate(_level(90.0), _level(0.0), rng.normal(0.0, se)),
        "Z": _rotate(_rotate(z, _level(0.0), rng.normal(0.0, sv)), _level(90.0), rng.normal(0, sv)),
    }
    vps = {
        a: vanishing_point_from_segments(_segments(K, R, d, rng), W, H, sigma_px=0.5)
        for a, d in dirs.items()
    }
    cal = calibrate(vps, W, H)
    assert isinstance(cal, Calibration)
    res = AutoResult(width=W, height=H, vps=vps, calibration=cal)
    res.horizon = ah.reported_horizon(res)
    e = res.horizon_edges
    h = np.linalg.inv(K).T @ R[:, 2]
    truth = np.array([-(h[0] * u + h[2]) / h[1] for u in e.u])
    return e, truth


def _coverage(n, elevation_deg, lean_deg):
    """Share of ``n`` scenes (seeded) whose true edge heights are in the 95 % ellipse."""
    rng = np.random.default_rng(1)
    inside = []
    for _ in range(n):
        e, truth = _draw(rng, elevation_deg, lean_deg)
        assert e.cov is not None, e.reason
        d = e.v - truth
        inside.append(float(d @ np.linalg.solve(e.cov, d)) <= 5.991)
    return float(np.mean(inside))


def test_the_horizon_ellipse_holds_the_truth_under_its_model_errors():
    se, sv = ah.HORIZONTAL_ELEVATION_SIGMA_DEG, ah.VERTICAL_SIGMA_DEG
    assert se > 0 and sv > 0
    assert _coverage(60, se, sv) >= 0.85  # 0.92 with this seed (first order; 0 without)


def test_without_the_model_errors_the_ellipse_misses(monkeypatch):
    se, sv = ah.HORIZONTAL_ELEVATION_SIGMA_DEG, ah.VERTICAL_SIGMA_DEG
    monkeypatch.setattr(ah, "HORIZONTAL_ELEVATION_SIGMA_DEG", 0.0)
    monkeypatch.setattr(ah, "VERTICAL_SIGMA_DEG", 0.0)
    assert _coverage(60, se, sv) < 0.3
