"""The lens of hand-drawn lines from the photo's own segments (core.distortion)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sv3dvision.core.chessboard import board_points
from sv3dvision.core.distortion import (
    UNKNOWN_LENS_SIGMA_K1,
    lens_for_drawn_lines,
    segments_along_drawn_lines,
)
from sv3dvision.core.segments import detect_segments

from . import chessboard_synthetic as cs

# the board large in the photo and off its centre, tilted: where a lens shows
POSE = (np.array([0.35, -0.25, 0.1]), np.array([-0.07, -0.06, 0.32]))


def _photo(k1: float):
    r, t = POSE
    gray = cs.render_board(r, t, k1=k1, k2=0.0)
    obj = board_points(cs.PATTERN, cs.SQUARE)
    xy = cv2.projectPoints(obj, r, t, cs.K_TRUE, np.array([k1, 0, 0, 0, 0.0]))[0].reshape(
        cs.PATTERN[1], cs.PATTERN[0], 2
    )
    # two-point lines through the end corners of every row and column, as drawn by hand
    lines = {
        "X": np.array([[*xy[j, 0], *xy[j, -1]] for j in range(cs.PATTERN[1])]),
        "Y": np.array([[*xy[0, i], *xy[-1, i]] for i in range(cs.PATTERN[0])]),
    }
    return gray, lines


def _estimate(k1: float):
    gray, lines = _photo(k1)
    ss = detect_segments(gray, min_length=4.0)
    K = cs.K_TRUE
    return (
        lens_for_drawn_lines(
            ss.segments, ss.points, lines, K[0, 0], K[0, 2], K[1, 2], max(cs.SIZE)
        ),
        ss,
        lines,
    )


def test_segments_along_the_drawn_lines_are_labelled_by_their_axis():
    lines = {"X": np.array([[0.0, 100.0, 300.0, 100.0]]), "Y": np.array([[50.0, 0.0, 50.0, 200.0]])}
    segs = np.array(
        [
            [100.0, 101.0, 140.0, 101.5],  # along X
            [49.0, 60.0, 49.5, 90.0],  # along Y
            [100.0, 150.0, 140.0, 150.0],  # parallel to X but far from it
            [100.0, 100.0, 120.0, 120.0],  # on X's line, 45 degrees off
            [400.0, 100.0, 440.0, 100.0],
        ]
    )  # beyond X's end
    assert segments_along_drawn_lines(segs, lines, ["X", "Y"], 640).tolist() == [0, 1, -1, -1, -1]


def test_a_strong_barrel_lens_is_estimated_with_an_honest_sigma():
    est, ss, _ = _estimate(-0.25)
    assert est.applied and est.n_segments > 40
    assert abs(est.k1 - -0.25) < max(3 * est.sigma_k1, 0.02), (est.k1, est.sigma_k1)
    assert est.sigma_k1 < 0.05 and np.isfinite(est.sigma_k2)
    assert "significant" in est.reason and "segments of the photo" in est.reason


@pytest.mark.parametrize("k1", [0.0, -0.1])
def test_a_weaker_or_no_distortion_is_estimated_with_a_sigma_never_as_exact(k1):
    est, _, _ = _estimate(k1)
    assert abs(est.k1 - k1) < max(3 * est.sigma_k1, 0.01)
    assert 0 < est.sigma_k1 < UNKNOWN_LENS_SIGMA_K1


def test_a_photo_with_nothing_along_the_lines_gets_the_unknown_lens_prior():
    # two lines per direction and no segment of the photo: too little to tell k1
    _, lines = _photo(-0.25)
    few = {a: v[[0, -1]] for a, v in lines.items()}
    est = lens_for_drawn_lines(np.zeros((0, 4)), [], few, 520.0, 319.5, 239.5, 640)
    assert est.k1 == 0.0 and est.sigma_k1 == UNKNOWN_LENS_SIGMA_K1
    assert "unknown" in est.reason


def test_the_drawn_lines_themselves_tell_the_lens_by_their_concurrence():
    # no segment of the photo, but 6 + 9 two-point lines whose undistorted ends must meet
    # in their VPs (the old fit used the photo's segments only: the unknown-lens prior)
    _, lines = _photo(-0.25)
    K = cs.K_TRUE
    est = lens_for_drawn_lines(np.zeros((0, 4)), [], lines, K[0, 0], K[0, 2], K[1, 2], 640)
    assert est.sigma_k1 < 0.01 and abs(est.k1 - -0.25) < max(3 * est.sigma_k1, 0.005)
    assert "drawn lines" in est.reason
