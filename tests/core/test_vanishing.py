import numpy as np
import pytest

from sv3dvision.core.frames import conditioning_matrix, unit
from sv3dvision.core.problems import GeometryError
from sv3dvision.core.vanishing import danish_weight, vanishing_point_from_segments

W, H = 1600, 1200


def segments_through(vp_h, n, rng, noise=0.0, length=(150, 500)):
    """Segments whose lines pass through the homogeneous pixel point vp_h."""
    segs = []
    while len(segs) < n:
        m = np.array([rng.uniform(100, W - 100), rng.uniform(100, H - 100)])
        if abs(vp_h[2]) > 1e-12:
            d = vp_h[:2] / vp_h[2] - m
        else:
            d = vp_h[:2].copy()
        d = d / np.linalg.norm(d)
        L = rng.uniform(*length)
        segs.append(np.concatenate([m - d * L / 2, m + d * L / 2]))
    s = np.array(segs)
    return s + rng.normal(0, noise, s.shape) if noise else s


@pytest.mark.parametrize(
    "vp",
    [
        np.array([2500.0, 300.0, 1.0]),
        np.array([-900.0, 8000.0, 1.0]),
        np.array([1.0, 0.2, 0.0]),
        np.array([0.0, 1.0, 0.0]),
    ],
)
def test_exact_segments_give_exact_vp(vp):
    rng = np.random.default_rng(0)
    s = segments_through(vp, 10, rng)
    est = vanishing_point_from_segments(s, W, H)
    assert abs(abs(unit(est.h) @ unit(vp)) - 1) < 1e-12
    assert est.finite == (vp[2] != 0)
    if vp[2] == 0:
        assert est.xy is None and est.cov_xy is None
    assert np.all(np.isfinite(est.cov_h))
    assert np.abs(est.residuals_px).max() < 1e-6


def test_outlier_is_rejected_by_danish_irls():
    rng = np.random.default_rng(3)
    vp = np.array([2600.0, 250.0, 1.0])
    s = segments_through(vp, 20, rng, noise=0.5)
    bad = np.array([[200.0, 200.0, 600.0, 900.0], [1200.0, 100.0, 1100.0, 900.0]])
    est = vanishing_point_from_segments(
        np.vstack([s, bad]), W, H, weighting="uniform", sigma_px=0.5
    )
    assert not est.inliers[-1] and not est.inliers[-2]
    assert est.inliers[:20].sum() >= 18
    assert np.linalg.norm(est.xy - vp[:2]) < 30


def test_covariance_matches_monte_carlo_spread():
    """The reported 2x2 VP covariance agrees with the scatter over noisy trials."""
    vp = np.array([2300.0, 320.0, 1.0])
    base = segments_through(vp, 15, np.random.default_rng(7))
    rng = np.random.default_rng(11)
    xs, covs = [], []
    for _ in range(400):
        est = vanishing_point_from_segments(
            base + rng.normal(0, 1.0, base.shape),
            W,
            H,
            weighting="uniform",
            sigma_px=1.0,
            robust=False,
        )
        xs.append(est.xy)
        covs.append(est.cov_xy)
    xs = np.array(xs)
    mc = np.cov(xs.T)
    rep = np.median(np.array(covs), axis=0)
    ratio = np.sqrt(np.diag(rep) / np.diag(mc))
    assert np.all((ratio > 0.8) & (ratio < 1.2)), ratio


def test_degenerate_inputs_raise_geometry_errors():
    with pytest.raises(GeometryError) as e:
        vanishing_point_from_segments(np.array([[0, 0, 10, 10]]), W, H)
    assert e.value.problem.code == "too_few_lines"
    with pytest.raises(GeometryError) as e:
        vanishing_point_from_segments(np.array([[0, 0, 10, 10], [20, 20, 30, 30]]), W, H)
    assert e.value.problem.code == "collinear_lines"
    with pytest.raises(GeometryError) as e:
        vanishing_point_from_segments(np.array([[5, 5, 5, 5], [20, 20, 30, 35]]), W, H)
    assert e.value.problem.code == "zero_length_line"


def test_danish_weight_shape():
    u = np.array([0.0, 1.0, 2.5, 3.0, 6.0, 20.0])
    w = danish_weight(u)
    assert np.all(w[:3] == 1.0)
    assert np.all(np.diff(w) <= 0) and w[-1] < 1e-20


def test_conditioning_centres_image():
    T = conditioning_matrix(W, H)
    c = T @ np.array([(W - 1) / 2, (H - 1) / 2, 1.0])
    assert np.allclose(c, [0, 0, 1])
    corner = T @ np.array([-0.5, -0.5, 1.0])
    assert np.all(np.abs(corner[:2]) <= 1.0)
