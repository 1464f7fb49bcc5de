"""Chessboard calibration (core.chessboard): corners on rendered photos, the calibration and
its covariance against a Monte-Carlo spread."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sv3dvision.core.chessboard import (
    BoardView,
    board_points,
    calibrate_from_views,
    find_chessboard,
)
from sv3dvision.core.problems import GeometryError

from . import chessboard_synthetic as cs

DIST = np.array([cs.K1_TRUE, cs.K2_TRUE, 0, 0, 0.0])


def _projected(poses):
    obj = board_points(cs.PATTERN, cs.SQUARE)
    return [cv2.projectPoints(obj, r, t, cs.K_TRUE, DIST)[0].reshape(-1, 2) for r, t in poses]


def test_board_points_are_row_major_in_metres():
    p = board_points((3, 2), 0.5)
    assert p.shape == (6, 3)
    assert p[1].tolist() == [0.5, 0.0, 0.0] and p[3].tolist() == [0.0, 0.5, 0.0]


def test_corners_found_on_a_rendered_photo_to_a_tenth_of_a_pixel_rms():
    ((r, t),) = cs.poses(1, seed=3)
    view = find_chessboard(cs.render_board(r, t), cs.PATTERN)
    assert view is not None and view.corners.shape == (54, 2)
    truth = _projected([(r, t)])[0]
    # OpenCV may start from either end of the board (a 180-degree symmetric pattern)
    d = min((view.corners - truth, view.corners[::-1] - truth), key=lambda d: np.abs(d).sum())
    assert np.sqrt(np.mean(d**2)) < 0.1 and np.abs(d).max() < 0.35


def test_no_board_is_none():
    assert find_chessboard(np.full((120, 160), 128, np.uint8), cs.PATTERN) is None


def test_calibration_recovers_the_camera_and_its_sigma_matches_the_spread():
    clean = _projected(cs.poses(8))
    rng = np.random.default_rng(0)
    est, sig = [], None
    for _ in range(30):
        views = [BoardView(p + rng.normal(0.0, 0.3, p.shape), *cs.SIZE) for p in clean]
        e = calibrate_from_views(views, cs.PATTERN, cs.SQUARE)
        est.append([e.f, e.K[0, 2], e.K[1, 2], e.k1, e.k2])
        sig = e.sigmas
        assert 0.35 < e.rms_px < 0.5  # RMS of a corner's 2-D error: 0.3 px x sqrt(2)
    est = np.array(est)
    truth = np.array([cs.K_TRUE[0, 0], cs.K_TRUE[0, 2], cs.K_TRUE[1, 2], cs.K1_TRUE, cs.K2_TRUE])
    spread = est.std(axis=0, ddof=1)
    assert np.all(np.abs(est.mean(axis=0) - truth) < 3 * spread / np.sqrt(len(est)) + 1e-9)
    assert np.all((sig / spread > 0.7) & (sig / spread < 1.4)), (sig, spread)


def test_the_covariance_has_the_correlations_opencv_leaves_out():
    views = [BoardView(p, *cs.SIZE) for p in _projected(cs.poses(8))]
    views = [
        BoardView(v.corners + np.random.default_rng(1).normal(0, 0.2, v.corners.shape), *cs.SIZE)
        for v in views
    ]
    e = calibrate_from_views(views, cs.PATTERN, cs.SQUARE)
    corr = e.cov / np.outer(e.sigmas, e.sigmas)
    assert abs(corr[3, 4]) > 0.5  # k1 and k2 are strongly (anti-)correlated
    assert np.allclose(e.cov, e.cov.T) and np.linalg.eigvalsh(e.cov).min() > 0


def test_too_few_views_and_mixed_sizes_are_errors():
    clean = _projected(cs.poses(3))
    with pytest.raises(GeometryError, match="at least two"):
        calibrate_from_views([BoardView(clean[0], *cs.SIZE)], cs.PATTERN, cs.SQUARE)
    with pytest.raises(GeometryError, match="one size"):
        calibrate_from_views(
            [BoardView(clean[0], 640, 480), BoardView(clean[1], 480, 640)], cs.PATTERN, cs.SQUARE
        )


def test_charuco_corners_and_a_calibration_from_partial_boards():
    from sv3dvision.core.chessboard import find_charuco

    tex, texel, x0 = cs.charuco_texture()
    centre = np.array([0.105, 0.075, 0.0])
    views = []
    rng = np.random.default_rng(4)
    for _ in range(6):
        R, _ = cv2.Rodrigues(rng.uniform(-0.5, 0.5, 3) * [1, 1, 0.3])
        t = np.array([rng.uniform(-0.04, 0.04), rng.uniform(-0.03, 0.03), 0.33]) - R @ centre
        img = cs.render_plane(tex, texel, x0, cv2.Rodrigues(R)[0], t)
        v = find_charuco(img, (7, 5), 0.03, 0.022)
        assert v is not None and len(v.corners) >= 8
        truth = cv2.projectPoints(v.object_points, cv2.Rodrigues(R)[0], t, cs.K_TRUE, DIST)[0]
        assert np.sqrt(np.mean((v.corners - truth.reshape(-1, 2)) ** 2)) < 0.15
        views.append(v)
    e = calibrate_from_views(views, None, 0.03)
    assert abs(e.f / cs.K_TRUE[0, 0] - 1) < 0.02 and abs(e.k1 - cs.K1_TRUE) < 0.05
    with pytest.raises(ValueError, match="unknown ArUco dictionary"):
        find_charuco(img, (7, 5), 0.03, 0.022, "DICT_NONE")
