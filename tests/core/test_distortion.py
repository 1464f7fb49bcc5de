"""Radial distortion from the straight edges of a rendered room."""

import numpy as np
import pytest

from sv3dvision.core.clustering import find_manhattan_frame
from sv3dvision.core.distortion import estimate_radial_distortion
from sv3dvision.core.frames import undistort_pixels
from sv3dvision.core.merging import default_tolerances, merge_collinear
from sv3dvision.core.segments import detect_segments
from tests.fixtures.auto import box_room


def _evidence(room, W, H):
    ss = detect_segments(room.image)
    tol = default_tolerances(W, H)
    mr = merge_collinear(ss.segments, **tol)
    pts = [np.vstack([ss.points[i] for i in g]) for g in mr.groups]
    return mr.segments, pts


@pytest.fixture(scope="module")
def barrel_room():
    return box_room.render(width=480, height=360, f=380.0, k1=-0.12, ss=3, seed=2)


def test_k1_recovered_with_sigma(barrel_room):
    room = barrel_room
    segs, pts = _evidence(room, 480, 360)
    # assignment from the true camera (this test isolates the distortion stage)
    fr = find_manhattan_frame(
        np.column_stack(
            [
                undistort_pixels(segs[:, :2], 380, 239.5, 179.5, -0.12, 0),
                undistort_pixels(segs[:, 2:], 380, 239.5, 179.5, -0.12, 0),
            ]
        ),
        480,
        360,
        focal_px=380.0,
        principal_point=(239.5, 179.5),
    )
    d = estimate_radial_distortion(
        pts, fr.labels, 380.0, 239.5, 179.5, lengths=np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    )
    assert d.applied
    assert d.k1 == pytest.approx(-0.12, abs=0.01)
    assert 0 < d.sigma_k1 < 0.01
    assert abs(d.k1 + 0.12) < 4 * d.sigma_k1 + 0.003


def test_no_distortion_gives_zero():
    room = box_room.render(width=480, height=360, f=380.0, k1=0.0, ss=3, seed=3)
    segs, pts = _evidence(room, 480, 360)
    fr = find_manhattan_frame(segs, 480, 360)
    d = estimate_radial_distortion(pts, fr.labels, fr.f, fr.cx, fr.cy)
    assert abs(d.k1_fit) < 0.01
    assert abs(d.k1) < 0.01


def test_weak_evidence_leaves_zero_with_reason():
    pts = [np.column_stack([np.linspace(0, 50, 10), np.full(10, 5.0 * i)]) for i in range(4)]
    d = estimate_radial_distortion(pts, np.array([0, 0, 1, 1]), 500.0, 320.0, 240.0)
    assert not d.applied and d.k1 == 0.0 and "too little evidence" in d.reason


def test_plumb_line_k1_from_straightness_alone(barrel_room):
    # no directions, no frame: the curvature of the longest edges measures k1 by itself
    from sv3dvision.core.distortion import estimate_plumb_line

    segs, pts = _evidence(barrel_room, 480, 360)
    L = np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    d = estimate_plumb_line(pts, L, 380.0, 239.5, 179.5, 480)
    assert d.applied and "straightness" in d.reason
    assert d.k1 == pytest.approx(-0.12, abs=0.02)
    assert 0 < d.sigma_k1 < 0.01


def test_plumb_line_leaves_straight_edges_alone():
    from sv3dvision.core.distortion import estimate_plumb_line

    room = box_room.render(width=480, height=360, f=380.0, k1=0.0, ss=3, seed=3)
    segs, pts = _evidence(room, 480, 360)
    L = np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    d = estimate_plumb_line(pts, L, 380.0, 239.5, 179.5, 480)
    assert abs(d.k1_fit) < 0.01
    assert abs(d.k1) < 0.01


def test_robust_newton_matches_the_soft_l1_optimum_and_halves_bad_steps():
    # a nearly linear residual with outliers: the same minimiser as scipy's soft-L1 solver;
    # a region where the residual is NaN (a diverged undistortion) is never stepped into
    from scipy.optimize import least_squares

    from sv3dvision.core.distortion import _robust_newton

    rng = np.random.default_rng(3)
    t = np.linspace(-1, 1, 400)
    y = 0.03 * t + 0.4 * t**2 * 0.03**2 + rng.normal(0, 0.5, t.size) * 1e-3
    y[::25] += 0.05  # outliers

    def resid(x):
        return (y - x[0] * t - x[1] * t**2) * 1e3

    ref = least_squares(resid, np.zeros(2), loss="soft_l1", f_scale=1.0, xtol=1e-12, ftol=1e-12).x
    x, r, J = _robust_newton(resid, 2, xtol=1e-9, max_iter=60)
    assert np.allclose(x, ref, atol=1e-6) and np.allclose(r, resid(x))

    def resid_nan(x):  # undefined beyond 0.02: the first full step (to 0.03) lands there
        out = resid(x)
        return out if x[0] <= 0.02 else np.full_like(out, np.nan)

    x2, r2, _ = _robust_newton(resid_nan, 2)
    assert np.all(np.isfinite(r2)) and x2[0] <= 0.02


def test_k1_and_its_sigma_do_not_depend_on_arbitrary_signs(barrel_room, monkeypatch):
    # an SVD null vector (a direction's VP) and a TLS normal have no sign of their own; a sign
    # that flips between two trial k flipped a whole direction's residuals and the finite-
    # difference Jacobian saw 2 r / h (bedroom_1920: σ(k1) 4e-6 instead of 6e-4, k1 -0.021
    # instead of -0.025). Here the signs are flipped at random on every evaluation.
    import sv3dvision.core.distortion as dist

    room = barrel_room
    segs, pts = _evidence(room, 480, 360)
    fr = find_manhattan_frame(
        np.column_stack(
            [
                undistort_pixels(segs[:, :2], 380, 239.5, 179.5, -0.12, 0),
                undistort_pixels(segs[:, 2:], 380, 239.5, 179.5, -0.12, 0),
            ]
        ),
        480,
        360,
        focal_px=380.0,
        principal_point=(239.5, 179.5),
    )
    L = np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    ref = estimate_radial_distortion(pts, fr.labels, 380.0, 239.5, 179.5, lengths=L)
    ref_p = dist.estimate_plumb_line(pts, L, 380.0, 239.5, 179.5, 480)
    rng = np.random.default_rng(0)
    svd, scatter = np.linalg.svd, dist._segment_scatter

    def random_sign_svd(a, *args, **kw):
        u, w, vt = svd(a, *args, **kw)
        return u, w, vt * rng.choice([-1.0, 1.0], size=(len(vt), 1))

    def random_sign_scatter(*args):
        c, d, sxx, syy, ang = scatter(*args)
        return c, d, sxx, syy, ang + np.pi * rng.integers(0, 2, size=ang.shape)  # the same lines

    monkeypatch.setattr(dist.np.linalg, "svd", random_sign_svd)
    monkeypatch.setattr(dist, "_segment_scatter", random_sign_scatter)
    got = estimate_radial_distortion(pts, fr.labels, 380.0, 239.5, 179.5, lengths=L)
    assert got.k1 == pytest.approx(ref.k1, abs=1e-6) and got.sigma_k1 == pytest.approx(
        ref.sigma_k1, rel=1e-3
    )
    got_p = dist.estimate_plumb_line(pts, L, 380.0, 239.5, 179.5, 480)
    assert got_p.k1_fit == pytest.approx(ref_p.k1_fit, abs=1e-6)
    assert got_p.sigma_k1 == pytest.approx(ref_p.sigma_k1, rel=1e-3)


def test_k2_held_at_0_keeps_an_honest_sigma(barrel_room):
    # k2 not told apart from 0 is held at 0 but not as exact: σ(k2) covers the two-term fit's
    # k2 and its σ, and σ(k1) the shift holding k2 makes; significance uses the one-term σ
    room = barrel_room  # true k1 = -0.12, k2 = 0
    segs, pts = _evidence(room, 480, 360)
    fr = find_manhattan_frame(
        np.column_stack(
            [
                undistort_pixels(segs[:, :2], 380, 239.5, 179.5, -0.12, 0),
                undistort_pixels(segs[:, 2:], 380, 239.5, 179.5, -0.12, 0),
            ]
        ),
        480,
        360,
        focal_px=380.0,
        principal_point=(239.5, 179.5),
    )
    L = np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    one = estimate_radial_distortion(pts, fr.labels, 380.0, 239.5, 179.5, lengths=L, with_k2=False)
    two = estimate_radial_distortion(
        pts, fr.labels, 380.0, 239.5, 179.5, lengths=L, with_k2=True, min_lines_k2=12
    )
    assert two.applied and two.k2 == 0.0 and "held at 0" in two.reason
    assert np.isfinite(two.sigma_k2) and two.sigma_k2 > 0
    assert two.k1 == one.k1 and two.sigma_k1_fit == pytest.approx(one.sigma_k1)
    assert two.sigma_k1 > one.sigma_k1  # the k1 kept is also uncertain by what k2 could be
    assert abs(two.k1 + 0.12) < 2.5 * two.sigma_k1
