"""Manhattan-frame clustering on exact synthetic segments and a rendered room."""

import numpy as np
import pytest

from sv3dvision.core.clustering import assign_segments, find_manhattan_frame
from sv3dvision.core.problems import GeometryError
from sv3dvision.core.segments import detect_segments
from tests.fixtures.auto import box_room


def synthetic_segments(K, R, n_per_axis=25, n_out=15, noise=0.2, seed=0, W=640, H=480):
    """Segments of 3-D lines along X, Y, Z (and random outliers) projected by K R."""
    rng = np.random.default_rng(seed)
    segs, labels = [], []
    C = np.zeros(3)
    for a in range(3):
        k = 0
        while k < n_per_axis:
            P = rng.uniform([-3, -3, 2], [3, 3, 8]) @ R  # a world point in front (R^T x_cam)
            Q = P + rng.uniform(0.5, 2.0) * np.eye(3)[a]
            p, q = (K @ R @ (P - C)), (K @ R @ (Q - C))
            if p[2] <= 0 or q[2] <= 0:
                continue
            s = np.r_[p[:2] / p[2], q[:2] / q[2]]
            if np.hypot(*(s[2:] - s[:2])) < 25 or not (
                0 <= s.min() and s[[0, 2]].max() < W and s[[1, 3]].max() < H
            ):
                continue
            segs.append(s + rng.normal(0, noise, 4))
            labels.append(a)
            k += 1
    for _ in range(n_out):
        c = rng.uniform([50, 50], [W - 50, H - 50])
        ang = rng.uniform(0, np.pi)
        d = 30 * np.array([np.cos(ang), np.sin(ang)])
        segs.append(np.r_[c - d, c + d])
        labels.append(-1)
    return np.array(segs), np.array(labels)


K0 = np.array([[500.0, 0, 319.5], [0, 500.0, 239.5], [0, 0, 1]])


@pytest.mark.parametrize("yaw,pitch,roll", [(35, -15, 0), (50, -25, 4), (20, -8, -3)])
def test_recovers_directions_and_focal(yaw, pitch, roll):
    R = box_room.rotation(yaw, pitch, roll)
    segs, lab = synthetic_segments(K0, R, seed=yaw)
    fr = find_manhattan_frame(segs, 640, 480)
    Kinv = np.linalg.inv(K0)
    for a in range(3):
        assert min(box_room.angle_deg(Kinv @ fr.vp_h(a), R[:, b]) for b in range(3)) < 0.3
    assert abs(fr.f - 500.0) / 500.0 < 0.03
    # Z is the vertical direction
    assert box_room.angle_deg(fr.dirs[:, 2], R[:, 2]) < 0.3
    # the assignment matches the truth for the true lines; most outliers are flagged
    truth_of = {}
    for a in range(3):
        truth_of[a] = int(np.argmax([abs(fr.dirs[:, b] @ R[:, a]) for b in range(3)]))
    inl = lab >= 0
    assert np.mean(fr.labels[inl] == np.array([truth_of[a] for a in lab[inl]])) > 0.95
    assert np.mean(fr.labels[~inl] == -1) > 0.6


def test_known_focal_prior_is_kept():
    R = box_room.rotation(40, -20)
    segs, _ = synthetic_segments(K0, R, seed=3)
    fr = find_manhattan_frame(segs, 640, 480, focal_px=500.0)
    assert fr.f == pytest.approx(500.0)
    assert box_room.angle_deg(fr.dirs[:, 2], R[:, 2]) < 0.3


def test_level_camera_two_vps():
    # pitch 0: the vertical VP is at infinity; the principal point prior carries the solve
    R = box_room.rotation(30, 0.0)
    segs, _ = synthetic_segments(K0, R, seed=5)
    fr = find_manhattan_frame(segs, 640, 480)
    h = fr.vp_h(2)
    assert abs(h[2]) < 1e-2  # Z VP at (or very near) infinity
    assert abs(fr.f - 500.0) / 500.0 < 0.03


def test_rendered_room_assignment_and_frame():
    room = box_room.render(width=480, height=360, f=380.0, ss=3, seed=3)
    ss = detect_segments(room.image)
    fr = find_manhattan_frame(ss.segments, 480, 360)
    Kinv = np.linalg.inv(room.K)
    for a in range(3):
        # the joint fit (orthogonality enforced, pp prior) is the clustering's by-product;
        # the final per-direction VPs are checked in test_auto
        assert min(box_room.angle_deg(Kinv @ fr.vp_h(a), room.R[:, b]) for b in range(3)) < 0.6
    assert box_room.angle_deg(fr.dirs[:, 2], room.R[:, 2]) < 0.3  # Z is the vertical
    assert abs(fr.f - 380.0) / 380.0 < 0.02
    lab = assign_segments(ss.segments, 480, 360, fr)
    assert np.array_equal(lab, fr.labels)


def test_too_few_and_no_orthogonal_lines_raise_geometry_error():
    with pytest.raises(GeometryError) as e:
        find_manhattan_frame(np.array([[0, 0, 10, 10.0]] * 3), 640, 480)
    assert e.value.problem.code == "too_few_lines"
    # all segments parallel in the image: only one direction
    segs = np.array([[100.0 + 10 * i, 100, 100 + 10 * i, 300] for i in range(20)])
    with pytest.raises(GeometryError) as e:
        find_manhattan_frame(segs, 640, 480)
    assert e.value.problem.code == "no_orthogonal_triplet"


def test_minimal_hypotheses_contain_the_true_triplet():
    # exact lines of the three directions (no noise, no outliers) and the true fc in the grid:
    # some hypothesis must be the true frame to within the histogram's resolution
    from sv3dvision.core.clustering import _seg_geometry, minimal_hypotheses, vp_angle_errors
    from sv3dvision.core.frames import conditioning_matrix
    from sv3dvision.core.vanishing import condition_segments, segment_lines

    R = box_room.rotation(35, -15, 0)
    segs, _ = synthetic_segments(K0, R, n_out=0, noise=0.0, seed=11)
    T = conditioning_matrix(640, 480)
    s = 1.0 / T[0, 0]
    sc = condition_segments(segs, T)
    mids, tdir, Lc = _seg_geometry(sc)
    order = np.argsort(-Lc)
    lines = segment_lines(sc[order])
    thr = np.full(len(order), np.radians(0.5))

    def vps_score(v):
        e = vp_angle_errors(v.T[None], mids[order], tdir[order])[0]
        return np.clip(1 - (e / np.sin(thr)) ** 2, 0, None) @ (Lc[order] * s), e < np.sin(thr)

    fc_true = 500.0 / s
    D, F = minimal_hypotheses(
        lines, Lc[order] * s, vps_score, np.array([0.8 * fc_true, fc_true, 1.25 * fc_true])
    )
    assert len(D) > 0 and D.shape[1:] == (3, 3)
    # every hypothesis is orthonormal
    assert np.allclose(np.einsum("hji,hjk->hik", D, D), np.eye(3), atol=1e-9)
    at_true = D[np.isclose(F, fc_true)]
    # worst axis error (sign- and permutation-invariant) of the best hypothesis
    err = [
        np.degrees(np.arccos(np.clip(np.min(np.max(np.abs(d.T @ R), axis=0)), 0, 1)))
        for d in at_true
    ]
    assert min(err) < 1.0


def test_search_is_deterministic_and_seed_free_by_default():
    R = box_room.rotation(50, -25, 4)
    segs, _ = synthetic_segments(K0, R, seed=50)
    a = find_manhattan_frame(segs, 640, 480, n_samples=0, seed=1)
    b = find_manhattan_frame(segs, 640, 480, n_samples=0, seed=2)
    assert np.array_equal(a.labels, b.labels) and a.f == b.f
