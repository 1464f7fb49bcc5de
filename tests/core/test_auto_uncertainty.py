"""The uncertainty model of automatically found VPs (sv3dvision.core.auto_uncertainty)."""

import numpy as np
import pytest

from sv3dvision.core.auto import AutoParams, analyze_image
from sv3dvision.core.auto_uncertainty import (
    N_INDEPENDENT,
    angular_error,
    direction_covariance,
    effective_number,
    with_independence_cap,
)
from sv3dvision.core.vanishing import vanishing_point_from_segments
from tests.fixtures.auto import box_room

W, H = 1600, 1200
K = np.array([[1400.0, 0, 799.5], [0, 1400.0, 599.5], [0, 0, 1.0]])


def segments_through(vp_xy, n, rng, noise):
    """n segments of 150-500 px whose lines pass through the pixel point vp_xy, endpoint noise."""
    m = np.column_stack([rng.uniform(100, W - 100, n), rng.uniform(100, H - 100, n)])
    d = vp_xy - m
    d /= np.linalg.norm(d, axis=1)[:, None]
    L = rng.uniform(150, 500, n)[:, None]
    s = np.hstack([m - d * L / 2, m + d * L / 2])
    return s + rng.normal(0, noise, s.shape)


def fit(n, seed=0, noise=0.7, vp_xy=(2600.0, 400.0)):
    rng = np.random.default_rng(seed)
    return vanishing_point_from_segments(
        segments_through(np.array(vp_xy), n, rng, noise),
        W,
        H,
        weighting="length",
        robust=True,
        sigma_px=0.5,
    )


def sigma_deg(vp):
    return float(np.degrees(np.sqrt(np.trace(direction_covariance(vp, K)[2]) / 2)))


def test_sigma_does_not_shrink_with_the_number_of_segments():
    formal = [sigma_deg(fit(n)) for n in (20, 200, 2000)]
    capped = [sigma_deg(with_independence_cap(fit(n))) for n in (20, 200, 2000)]
    # the formal σ falls like 1/sqrt(N) (the behaviour being corrected) ...
    assert formal[2] < 0.2 * formal[0]
    # ... the capped one settles at the σ of N_INDEPENDENT average segments
    assert capped[2] > 0.5 * capped[0]
    assert capped[1] > 0.5 * capped[0]
    assert all(c >= f for c, f in zip(capped, formal))


def test_cap_formula_and_unchanged_estimate():
    vp = fit(200)
    out = with_independence_cap(vp)
    k = effective_number(vp.weights) / N_INDEPENDENT
    assert k > 10
    np.testing.assert_allclose(out.cov_tangent, k * vp.cov_tangent, rtol=1e-12)
    np.testing.assert_array_equal(out.v, vp.v)
    # no more segments than N_INDEPENDENT (Kish n_eff <= n): nothing to cap
    few = fit(int(N_INDEPENDENT))
    np.testing.assert_array_equal(with_independence_cap(few).cov_tangent, few.cov_tangent)
    assert with_independence_cap(vp, float("inf")) is vp
    with pytest.raises(ValueError):
        with_independence_cap(vp, 0.0)


def test_effective_number():
    assert effective_number(np.ones(7)) == pytest.approx(7.0)
    assert effective_number(np.array([1.0, 0, 0, 0])) == pytest.approx(1.0)
    assert effective_number(np.zeros(3)) == 0.0


def test_ordering_between_directions_is_kept():
    # same number of segments, more endpoint noise: larger σ before and after
    vps = [fit(300, seed=s, noise=nz) for s, nz in ((1, 0.3), (2, 0.8), (3, 2.0))]
    before = [sigma_deg(v) for v in vps]
    after = [sigma_deg(with_independence_cap(v)) for v in vps]
    assert before == sorted(before)
    assert after == sorted(after)


@pytest.mark.parametrize("vp_xy", [(2600.0, 400.0), (-500.0, 9000.0), (800.0, -300.0)])
def test_covariance_stays_symmetric_positive_semidefinite(vp_xy):
    vp = with_independence_cap(fit(150, vp_xy=vp_xy))
    C = vp.cov_tangent
    np.testing.assert_array_equal(C, C.T)
    assert np.linalg.eigvalsh(C).min() >= 0.0
    Cd = direction_covariance(vp, K)[2]
    assert np.linalg.eigvalsh(0.5 * (Cd + Cd.T)).min() >= 0.0


def test_angular_error_of_the_truth_is_zero_and_scales():
    vp = fit(50, noise=0.0)
    d_true = np.linalg.inv(K) @ np.array([2600.0, 400.0, 1.0])
    ang, m = angular_error(vp, K, d_true)
    assert ang < 1e-6 and m < 1e-3
    ang2, _ = angular_error(vp, K, -d_true)  # sign-free
    assert ang2 == pytest.approx(ang, abs=1e-9)


@pytest.fixture(scope="module")
def room():
    # an off-centre camera, pitched and rolled: all three VPs finite (3-VP calibration)
    return box_room.render(
        width=640, height=480, f=480.0, yaw=40.0, pitch=-18.0, roll=4.0, noise=2.0, seed=5
    )


def test_analyze_image_focal_interval_covers_truth(room):
    r = analyze_image(room.image)
    assert r.ok, r.problems
    cal = r.calibration
    s = float(np.sqrt(cal.cov_intrinsics[0, 0]))
    assert s > 0
    assert abs(cal.f - 480.0) <= 1.96 * s, (cal.f, s, cal.mode)
    # the model widened the formal σ (many segments per direction here)
    formal = analyze_image(room.image, params=AutoParams(vp_independent_segments=float("inf")))
    assert s > 1.5 * np.sqrt(formal.calibration.cov_intrinsics[0, 0])


def test_sigma0_floor_scales_only_below_the_floor():
    from sv3dvision.core.auto_uncertainty import with_sigma0_floor

    vp = fit(200, noise=0.05)  # clean segments: a-posteriori σ0 well below 0.35 px
    assert 0 < vp.sigma0_px < 0.2
    out = with_sigma0_floor(vp, 0.5 / np.sqrt(2))
    np.testing.assert_allclose(
        out.cov_tangent, (0.5 / np.sqrt(2) / vp.sigma0_px) ** 2 * vp.cov_tangent, rtol=1e-12
    )
    np.testing.assert_array_equal(out.v, vp.v)
    assert out.sigma0_px == vp.sigma0_px
    # at or above the floor, or with the floor off: unchanged
    noisy = fit(200, noise=2.0)
    assert noisy.sigma0_px > 0.5
    np.testing.assert_array_equal(
        with_sigma0_floor(noisy, 0.5 / np.sqrt(2)).cov_tangent, noisy.cov_tangent
    )
    np.testing.assert_array_equal(with_sigma0_floor(vp, 0.0).cov_tangent, vp.cov_tangent)


def test_sigma0_floor_option_is_off_by_default_and_widens_when_on():
    # a clean render: the a-posteriori σ0 of its edges falls below the 0.35 px floor
    img = box_room.render(
        width=640, height=480, f=480.0, yaw=40.0, pitch=-18.0, roll=4.0, noise=0.0, seed=5
    ).image
    off = analyze_image(img)
    on = analyze_image(img, params=AutoParams(vp_sigma0_floor=True))
    assert off.params["vp_sigma0_floor"] is False and on.params["vp_sigma0_floor"] is True
    assert set(off.vps) == set(on.vps) and len(off.vps) == 3
    floor = 0.5 / np.sqrt(2)
    widened = 0
    for ax, vp in off.vps.items():
        np.testing.assert_allclose(on.vps[ax].v, vp.v, atol=1e-12)  # estimate unchanged
        if vp.sigma0_px < floor:
            assert np.trace(on.vps[ax].cov_tangent) > np.trace(vp.cov_tangent) * 1.01
            widened += 1
        else:
            np.testing.assert_allclose(on.vps[ax].cov_tangent, vp.cov_tangent, rtol=1e-9)
    assert widened >= 1, [vp.sigma0_px for vp in off.vps.values()]
