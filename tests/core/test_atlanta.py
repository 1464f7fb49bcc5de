"""Atlanta world: extra horizontal directions and the horizon fitted to all horizontal VPs,
checked on exact truth (synthetic segments, and a rendered room whose floor tiles are turned
by 60 deg: horizontal directions at 0, 60, 90 and 150 deg)."""

import json
import os

import cv2
import numpy as np
import pytest

from sv3dvision.core.atlanta import (
    find_horizontal_directions,
    fit_horizon,
    heights_agreement,
    horizon_scatter,
    plane_angle_deg,
)
from sv3dvision.core.auto import analyze_image
from sv3dvision.core.clustering import find_manhattan_frame
from sv3dvision.core.problems import GeometryError

from .synthetic import look_rotation

FIXTURE = os.path.join(os.path.dirname(__file__), "..", "fixtures", "auto")


def _camera(yaw=25.0, pitch=8.0, roll=3.0, f=900.0, pp=(652.0, 470.0)):
    K = np.array([[f, 0, pp[0]], [0, f, pp[1]], [0, 0, 1.0]])
    return K, look_rotation(yaw, pitch, roll)


def _horizontal(deg):
    a = np.radians(deg)
    return np.array([np.cos(a), np.sin(a), 0.0])


def _true_horizon(K, R):
    h = np.linalg.inv(K).T @ R[:, 2]
    h = h / np.hypot(h[0], h[1])
    return h if h[1] <= 0 else -h


def _heights(h, us):
    return np.array([-(h[0] * u + h[2]) / h[1] for u in us])


def _segments(K, R, directions, n_per, rng, noise_px=0.0, W=1300, H=950, C=(0.0, 0.0, 1.5)):
    """Image segments (N, 4) of 3-D lines along each world direction, inside the image."""
    out = []
    for d in directions:
        segs = []
        while len(segs) < n_per:
            P = np.array([rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(0.0, 6.0)])
            Q = P + d * rng.uniform(1.0, 4.0)
            Xc = R @ (np.stack([P, Q]) - np.asarray(C)).T
            if np.any(Xc[2] < 1.0):
                continue
            uv = (K @ Xc)[:2] / (K @ Xc)[2]
            if np.any(uv < 5) or np.any(uv[0] > W - 5) or np.any(uv[1] > H - 5):
                continue
            if np.hypot(*(uv[:, 1] - uv[:, 0])) < 60:
                continue
            segs.append(uv.T.ravel())
        out.append(np.array(segs))
    S = np.vstack(out)
    return S + rng.normal(0.0, noise_px, S.shape) if noise_px else S


def test_fit_horizon_exact_vps_give_the_exact_horizon():
    K, R = _camera()
    vz = K @ R[:, 2]
    vps = [K @ R @ _horizontal(a) for a in (0.0, 70.0, 115.0, 160.0)]
    covs = [np.eye(3) * 1e-8 * s for s in (1.0, 4.0, 0.5, 2.0)]
    line, w = fit_horizon(vz, K[:2, 2], vps, covs)
    us = (0.0, 1299.0)
    np.testing.assert_allclose(_heights(line, us), _heights(_true_horizon(K, R), us), atol=1e-6)
    assert np.all(w == 1.0)


def _px_cov(p, sigma_px):
    """Covariance of the unit homogeneous h = p / |p| of a finite pixel VP p = (x, y, 1) with an
    isotropic σ (px): a pixel step moves p by (dx, dy, 0), h by its part orthogonal to h, / |p|."""
    h = p / np.linalg.norm(p)
    P = (np.eye(3) - np.outer(h, h)) @ np.diag([1.0, 1.0, 0.0])
    return P @ P.T * (sigma_px / np.linalg.norm(p)) ** 2


def test_fit_horizon_weights_by_covariance_and_ignores_a_vp_along_it():
    K, R = _camera()
    vz = K @ R[:, 2]
    nrm = _true_horizon(K, R)[:2]
    good = K @ R @ _horizontal(30.0)
    good = good / good[2]
    # a second VP 20 px off the horizon with a 10x larger σ: the fit moves by ~20 / 101 px
    # (weights 1 / σ^2), not by the 10 px of an unweighted mean
    off = K @ R @ _horizontal(100.0)
    off = off / off[2] + np.r_[20.0 * nrm, 0.0]
    line, _ = fit_horizon(
        vz,
        K[:2, 2],
        [good / np.linalg.norm(good), off / np.linalg.norm(off)],
        [_px_cov(good, 1.0), _px_cov(off, 10.0)],
        robust=False,
    )
    us = (0.0, 1299.0)
    shift = np.abs(_heights(line, us) - _heights(_true_horizon(K, R), us))
    assert np.all((shift > 0.05) & (shift < 0.5)), shift
    # a VP at infinity along the horizon does not fix its height: alone it is refused ...
    along = np.r_[-nrm[1], nrm[0], 0.0]
    with pytest.raises(GeometryError):
        fit_horizon(vz, K[:2, 2], [along], [np.eye(3) * 1e-6])
    # ... and beside a finite one it changes nothing
    line2, _ = fit_horizon(
        vz, K[:2, 2], [good / np.linalg.norm(good), along], [_px_cov(good, 1.0), np.eye(3) * 1e-6]
    )
    np.testing.assert_allclose(_heights(line2, us), _heights(_true_horizon(K, R), us), atol=1e-6)


@pytest.mark.parametrize("extra_deg", [60.0, 75.0, 120.0])
def test_extra_street_direction_found_on_synthetic_segments(extra_deg):
    """X, Y, Z and one more horizontal direction at 60-120 deg from X: the extra is found
    within 0.1 deg of the truth (0.3 px endpoint noise), and nothing else."""
    rng = np.random.default_rng(int(extra_deg))
    K, R = _camera()
    dirs = [np.eye(3)[0], np.eye(3)[1], np.eye(3)[2], _horizontal(extra_deg)]
    S = _segments(K, R, dirs, 30, rng, noise_px=0.3)
    frame = find_manhattan_frame(
        S, 1300, 950, focal_px=900.0, principal_point=(652.0, 470.0), sigma_px=0.5
    )
    extra = find_horizontal_directions(
        S, 1300, 950, frame, frame.labels, sigma_px=0.5, min_angle_deg=0.5, support_length_px=60.0
    )
    assert len(extra) == 1
    d = np.linalg.solve(K, extra[0].vp.h)
    d_true = R @ _horizontal(extra_deg)
    err = np.degrees(np.arccos(min(1.0, abs(d @ d_true) / np.linalg.norm(d))))
    assert err < 0.1, err
    assert len(extra[0].segments) >= 25
    # its angle on the horizontal plane from the frame's X (whichever world axis that is)
    expected = plane_angle_deg(d_true, frame)
    gap = abs(extra[0].angle_deg - expected) % 180.0
    assert min(gap, 180.0 - gap) < 0.1
    assert 0.0 < extra[0].sigma_angle_deg < 1.0


@pytest.fixture(scope="module")
def atlanta_room():
    with open(os.path.join(FIXTURE, "atlanta_room.json")) as fh:
        truth = json.load(fh)
    img = cv2.imread(os.path.join(FIXTURE, "atlanta_room.png"), cv2.IMREAD_GRAYSCALE)
    return img, np.array(truth["K"]), np.array(truth["R"]), truth["horizontal_deg"]


def test_rendered_atlanta_room_directions_and_horizon(atlanta_room):
    img, K, R, truth_deg = atlanta_room
    r = analyze_image(img)
    assert r.ok, r.problems
    Ki = np.linalg.inv(K)
    found = []
    for vp in [r.vps["X"], r.vps["Y"]] + [e.vp for e in r.extra_vps]:
        d = R.T @ (Ki @ vp.h)
        d /= np.linalg.norm(d)
        assert abs(d[2]) < np.sin(np.radians(0.1))  # horizontal
        ang = np.degrees(np.arctan2(d[1], d[0])) % 180.0
        err = min(abs(ang - t) % 180.0 for t in truth_deg)
        err = min(err, 180.0 - err)
        assert err < 0.15, (ang, truth_deg)
        found.append(min(truth_deg, key=lambda t: min(abs(ang - t), 180 - abs(ang - t))))
    assert len(r.extra_vps) >= 1 and len(set(found)) == len(found) >= 3
    us = (0.0, r.width - 1.0)
    np.testing.assert_allclose(_heights(r.horizon, us), _heights(_true_horizon(K, R), us), atol=0.5)


def test_horizon_scatter_and_agreement_flag_a_vp_off_the_horizon():
    K, R = _camera()
    vz = K @ R[:, 2]
    nrm = _true_horizon(K, R)[:2]
    ps = [K @ R @ _horizontal(a) for a in (10.0, 80.0, 130.0)]
    ps = [p / p[2] for p in ps]
    covs = [_px_cov(p, 2.0) for p in ps]
    hs = [p / np.linalg.norm(p) for p in ps]
    line, _ = fit_horizon(vz, K[:2, 2], hs, covs)
    z2, dof, p = horizon_scatter(line, hs, covs)
    assert dof == 2 and p > 0.99 and np.all(z2 < 1e-6)
    # the third VP 40 px (20 σ) off the horizon: the scatter says so
    moved = ps[2] + np.r_[40.0 * nrm, 0.0]
    hs2 = hs[:2] + [moved / np.linalg.norm(moved)]
    line2, _ = fit_horizon(vz, K[:2, 2], hs2, covs[:2] + [_px_cov(moved, 2.0)])
    z2, dof, p = horizon_scatter(line2, hs2, covs[:2] + [_px_cov(moved, 2.0)])
    assert p < 1e-6 and int(np.argmax(z2)) == 2
    # two horizons' heights: 1 px apart under σ 3 px agree, 30 px apart do not
    C = np.eye(2) * 9.0
    assert heights_agreement(np.array([100.0, 120.0]), C, np.array([101.0, 121.0]), C)[1] > 0.9
    assert heights_agreement(np.array([100.0, 120.0]), C, np.array([130.0, 150.0]), C)[1] < 1e-6


def test_rendered_atlanta_room_not_flagged_and_its_horizon_interval_covers_truth(atlanta_room):
    img, K, R, _ = atlanta_room
    r = analyze_image(img)
    assert r.confidence is not None and r.confidence > 0.01
    assert not {"frame_inconsistent", "horizon_scatter"} & {p.code for p in r.problems}
    e = r.horizon_edges
    assert e.cov is not None
    d = e.v - _heights(_true_horizon(K, R), e.u)
    assert float(d @ np.linalg.solve(e.cov, d)) < 5.99  # inside the 95 % ellipse
