"""The whole automatic pipeline on a rendered room, and bad images."""

import numpy as np
import pytest

from sv3dvision.core.auto import AutoParams, analyze_image
from sv3dvision.core.scene import CameraPrior
from tests.fixtures.auto import box_room


@pytest.fixture(scope="module")
def room():
    return box_room.render()  # 640x480, f = 520, centred principal point, no distortion


@pytest.fixture(scope="module")
def result(room):
    return analyze_image(room.image)


def test_vps_camera_and_horizon_match_truth(room, result):
    assert result.ok, result.problems
    Kinv = np.linalg.inv(room.K)
    for ax in ("X", "Y", "Z"):
        d = Kinv @ result.vps[ax].h
        err = min(box_room.angle_deg(d, room.R[:, b]) for b in range(3))
        assert err < 0.05, (ax, err)
    assert box_room.angle_deg(Kinv @ result.vps["Z"].h, room.R[:, 2]) < 0.05
    cal = result.calibration
    assert cal is not None and cal.mode == "3vp"
    assert abs(cal.f - 520.0) / 520.0 < 0.005
    assert np.hypot(cal.cx - 319.5, cal.cy - 239.5) < 2.0
    h_true = np.linalg.inv(room.K).T @ room.R[:, 2]
    h_true = h_true / np.hypot(h_true[0], h_true[1])
    h = result.horizon
    for u in (0.0, 639.0):
        y_est = -(h[0] * u + h[2]) / h[1]
        y_true = -(h_true[0] * u + h_true[2]) / h_true[1]
        assert abs(y_est - y_true) < 1.0
    assert result.k1 == 0.0  # no distortion in the image: none applied


def test_result_bookkeeping(result):
    n = len(result.segments)
    assert result.segments.shape == (n, 4) and len(result.labels) == n and len(result.is_mini) == n
    assert set(result.labels) <= {"X", "Y", "Z", "outlier"}
    c = result.counts
    assert c["X"] + c["Y"] + c["Z"] + c["outlier"] == n
    for stage in ("segments", "merging", "clustering", "distortion", "vps", "calibration", "total"):
        assert result.timings[stage] >= 0.0
    # every automatic choice is reported
    p = result.params
    assert all(
        p[k] is not None
        for k in ("min_length_px", "merge_dist_px", "inlier_sigma_px", "mini_length_px")
    )


def test_hand_set_params_are_used(room):
    r = analyze_image(room.image, params=AutoParams(min_length_px=60.0, distortion=False))
    assert r.params["min_length_px"] == 60.0
    L = np.hypot(*(r.segments[~r.is_mini, 2:] - r.segments[~r.is_mini, :2]).T)
    assert L.min() >= 60.0 - 1e-6


def test_known_focal_prior(room):
    r = analyze_image(room.image, prior=CameraPrior(focal_px=520.0))
    assert r.ok
    assert r.calibration.f == pytest.approx(520.0)


def test_barrel_distortion_estimated_and_removed():
    rm = box_room.render(width=480, height=360, f=380.0, k1=-0.12, seed=2)
    r = analyze_image(rm.image)
    assert r.ok, r.problems
    assert r.distortion.applied
    assert r.k1 == pytest.approx(-0.12, abs=0.015)
    assert abs(r.calibration.f - 380.0) / 380.0 < 0.02


def test_given_distortion_is_applied_with_the_camera_found():
    # k1, k2 given (a calibration) but f unknown: k is on coordinates normalised by the true
    # f, so the undistortion must use the camera found, not a first guess of it
    rm = box_room.render(width=480, height=360, f=300.0, k1=-0.12, seed=2)
    r = analyze_image(rm.image, CameraPrior(k1=-0.12))
    assert r.ok, r.problems
    assert r.k1 == -0.12 and r.distortion.reason == "given"
    assert abs(r.calibration.f - 300.0) / 300.0 < 0.01


@pytest.mark.parametrize(
    "img,code",
    [
        (np.full((240, 320), 120, np.uint8), "blank_image"),
        (np.zeros((10, 12), np.uint8), "image_too_small"),
        (np.zeros((0,), np.uint8), "bad_image"),
    ],
)
def test_bad_images_give_clear_problems(img, code):
    r = analyze_image(img)
    assert not r.ok
    assert r.problems[0].code == code and r.problems[0].message


def test_noise_only_image_ends_with_a_reason():
    noise = np.random.default_rng(0).integers(0, 256, (240, 320)).astype(np.uint8)
    r = analyze_image(noise)
    assert not r.ok
    assert {p.code for p in r.problems} & {
        "too_few_lines",
        "no_orthogonal_triplet",
        "calibration_failed",
        "too_few_directions",
    }


def test_one_direction_only_is_an_error_not_an_exception():
    img = np.full((240, 320), 60, np.uint8)
    for x in range(20, 300, 25):
        img[:, x : x + 10] = 200  # vertical stripes only
    r = analyze_image(img)
    assert not r.ok
    assert r.problems and all(p.message for p in r.problems)


def test_stray_direction_falls_back_to_the_frame_with_a_widened_sigma():
    # a direction whose own lines point 5 deg away from the orthogonal frame: the frame's VP
    # is used, a warning says so, and the stated sigma covers the gap
    from sv3dvision.core.auto import _consistent_vp
    from sv3dvision.core.clustering import ManhattanFrame
    from sv3dvision.core.frames import unit
    from sv3dvision.core.problems import Problems
    from sv3dvision.core.vanishing import vanishing_point_from_segments

    K = np.array([[500.0, 0, 319.5], [0, 500.0, 239.5], [0, 0, 1]])
    R = box_room.rotation(30, -20)
    fr = ManhattanFrame(labels=np.zeros(0, int), dirs=R.copy(), f=500.0, cx=319.5, cy=239.5)
    import cv2

    tilt = cv2.Rodrigues(np.radians(5.0) * R[:, 1])[0] @ R[:, 0]  # the X lines: 5 deg off the frame
    rng = np.random.default_rng(0)
    segs = []
    for _ in range(30):
        P = rng.uniform([-2, -2, 4], [2, 2, 8])
        p, q = K @ P, K @ (P + tilt)
        segs.append(np.r_[p[:2] / p[2], q[:2] / q[2]])
    vp = vanishing_point_from_segments(np.array(segs), 640, 480)
    probs = Problems()
    out = _consistent_vp(vp, fr, 0, np.array(segs), 640, 480, probs, "X")
    Ki = np.linalg.inv(K)
    assert box_room.angle_deg(unit(Ki @ out.h), R[:, 0]) < 1e-6
    assert [p.code for p in probs.items] == ["vp_from_frame"]
    gap = np.arccos(abs(out.v @ vp.v))
    assert np.sqrt(np.linalg.eigvalsh(out.cov_tangent)[-1]) >= 0.999 * gap
    # a consistent direction is left alone (same estimate, same σ, no warning)
    probs2 = Problems()
    same = _consistent_vp(
        vp,
        ManhattanFrame(
            labels=np.zeros(0, int),
            dirs=np.column_stack([unit(tilt), R[:, 1], R[:, 2]]),
            f=500.0,
            cx=319.5,
            cy=239.5,
        ),
        0,
        np.array(segs),
        640,
        480,
        probs2,
        "X",
    )
    assert np.allclose(same.v, vp.v, atol=1e-12) and np.allclose(
        same.cov_tangent, vp.cov_tangent, rtol=1e-6
    )
    assert not probs2.items
    # a small disagreement (1 deg, below the fallback limit) keeps the own fit, without a
    # warning, but its σ widens to cover the gap to the frame's direction
    near = cv2.Rodrigues(np.radians(1.0) * R[:, 1])[0] @ unit(tilt)
    probs3 = Problems()
    kept = _consistent_vp(
        vp,
        ManhattanFrame(
            labels=np.zeros(0, int),
            dirs=np.column_stack([near, R[:, 1], R[:, 2]]),
            f=500.0,
            cx=319.5,
            cy=239.5,
        ),
        0,
        np.array(segs),
        640,
        480,
        probs3,
        "X",
    )
    assert np.allclose(kept.v, vp.v, atol=1e-12) and not probs3.items
    gap1 = np.arccos(abs(unit(vp.T @ K @ near) @ vp.v))
    assert np.sqrt(np.linalg.eigvalsh(vp.cov_tangent)[-1]) < 0.5 * gap1  # the test needs a real gap
    assert np.sqrt(np.linalg.eigvalsh(kept.cov_tangent)[-1]) >= 0.999 * gap1


def _first_call_returns(monkeypatch, name, value):
    """Make ``auto.<name>`` return ``value`` on its first call, then behave normally."""
    import sv3dvision.core.auto as auto

    real, calls = getattr(auto, name), []

    def fake(*a, **k):
        calls.append(1)
        return value if len(calls) == 1 else real(*a, **k)

    monkeypatch.setattr(auto, name, fake)
    return calls


def test_correction_that_makes_the_lines_agree_less_is_rejected(room, monkeypatch):
    # a k1 fitted to wrongly assigned segments (YUD P1020845: +0.13 on a barrel lens): the
    # frame found after undistorting with it scores lower than the one before, so it is dropped
    from sv3dvision.core.distortion import DistortionEstimate

    bogus = DistortionEstimate(
        k1=0.15, sigma_k1=0.01, k1_fit=0.15, applied=True, n_segments=50, reason="estimated"
    )
    _first_call_returns(monkeypatch, "estimate_radial_distortion", bogus)
    r = analyze_image(room.image)
    assert r.ok, r.problems
    assert r.k1 == 0.0 and not r.distortion.applied
    assert "agree less" in r.distortion.reason
    assert abs(r.calibration.f - 520.0) / 520.0 < 0.005


def test_plumb_line_seed_when_the_first_labels_measure_nothing(monkeypatch):
    # the first frame's labels give no k1 (as on room_unfavorable_3008, where a strong barrel
    # distortion spoilt the first search): the straightness of the longest edges seeds the
    # correction, and the full estimate on the new frame's lines confirms and refines it
    from sv3dvision.core.distortion import DistortionEstimate

    rm = box_room.render(width=480, height=360, f=380.0, k1=-0.12, seed=2)
    _first_call_returns(
        monkeypatch, "estimate_radial_distortion", DistortionEstimate(reason="nothing measured")
    )
    r = analyze_image(rm.image)
    assert r.ok, r.problems
    assert r.distortion.applied and r.distortion.reason.startswith("estimated")
    assert r.k1 == pytest.approx(-0.12, abs=0.015)
    assert abs(r.calibration.f - 380.0) / 380.0 < 0.02


def test_plumb_line_seed_not_confirmed_is_dropped(room, monkeypatch):
    # a seed the frame's own lines do not confirm (straight edges: the full estimate after the
    # seeded search finds nothing significant) is not kept, although the seeded frame scored a
    # little higher
    import sv3dvision.core.auto as auto
    from sv3dvision.core.distortion import DistortionEstimate

    seed = DistortionEstimate(
        k1=-0.005,
        sigma_k1=0.002,
        k1_fit=-0.005,
        applied=True,
        n_segments=40,
        reason="estimated from the straightness of the longest edges alone",
    )
    _first_call_returns(
        monkeypatch, "estimate_radial_distortion", DistortionEstimate(reason="nothing measured")
    )
    monkeypatch.setattr(auto, "estimate_plumb_line", lambda *a, **k: seed)
    r = analyze_image(room.image)
    assert r.ok, r.problems
    assert r.k1 == 0.0 and not r.distortion.applied
    assert "do not confirm" in r.distortion.reason
    assert abs(r.calibration.f - 520.0) / 520.0 < 0.005
