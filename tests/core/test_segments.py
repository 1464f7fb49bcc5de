"""Segment extraction on exact synthetic edges."""

import os
import signal
import time

import cv2
import numpy as np
import pytest

from sv3dvision.core.segments import detect_segments, lsd_segments, pyramid_scale
from tests.fixtures.auto import box_room


def edge_image(W, H, a, b, c, ss=8, noise=1.0, seed=0):
    """Anti-aliased step edge along the line a u + b v + c = 0 (pixel centres at integers)."""
    yy, xx = np.mgrid[0 : H * ss, 0 : W * ss]
    u = (xx + 0.5) / ss - 0.5
    v = (yy + 0.5) / ss - 0.5
    img = (((a * u + b * v + c) > 0) * 150.0 + 50.0).reshape(H, ss, W, ss).mean(axis=(1, 3))
    img = cv2.GaussianBlur(img, (0, 0), 0.7)
    img = img + np.random.default_rng(seed).normal(0, noise, img.shape)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


@pytest.mark.parametrize("theta", [0.3, 1.2, 2.4])
def test_subpixel_endpoints_on_exact_edge(theta):
    a, b = np.cos(theta), np.sin(theta)
    c = -(a * 320 + b * 240) + 0.37  # passes near the centre, sub-pixel offset
    img = edge_image(640, 480, a, b, c)
    ss = detect_segments(img, max_side=None)
    s = ss.segments[np.argmax(ss.lengths)]
    d = [a * s[0] + b * s[1] + c, a * s[2] + b * s[3] + c]
    assert ss.lengths.max() > 300
    assert np.max(np.abs(d)) < 0.08  # LSD alone is ~0.15 px off; the refinement fixes it
    raw = lsd_segments(img)
    r = raw[np.argmax(np.hypot(raw[:, 2] - raw[:, 0], raw[:, 3] - raw[:, 1]))]
    d_raw = [a * r[0] + b * r[1] + c, a * r[2] + b * r[3] + c]
    assert np.max(np.abs(d)) < np.max(np.abs(d_raw))


def test_pyramid_keeps_accuracy_and_full_resolution_frame():
    theta = 0.7
    a, b = np.cos(theta), np.sin(theta)
    c = -(a * 600 + b * 400) - 0.21
    img = edge_image(1200, 800, a, b, c, ss=4)
    ss = detect_segments(img, max_side=600)
    assert ss.scale == 0.5
    s = ss.segments[np.argmax(ss.lengths)]
    assert ss.lengths.max() > 500
    assert max(abs(a * s[0] + b * s[1] + c), abs(a * s[2] + b * s[3] + c)) < 0.1


def test_pyramid_scale():
    assert pyramid_scale(640, 480, 1600) == 1.0
    assert pyramid_scale(3008, 2000, 1600) == 0.5
    assert pyramid_scale(6000, 4000, 1600) == 0.25
    assert pyramid_scale(3008, 2000, None) == 1.0


def test_room_segments_lie_on_true_lines():
    room = box_room.render(width=320, height=240, f=260.0, ss=3)
    ss = detect_segments(room.image)
    long = ss.lengths > 40
    assert long.sum() >= 10
    # every long segment points at one of the three true VPs to within ~0.2 deg
    vps = np.array([room.vp_h(i) for i in range(3)])
    S = ss.segments[long]
    mid = np.column_stack([0.5 * (S[:, 0:2] + S[:, 2:4]), np.ones(len(S))])
    p1 = np.column_stack([S[:, 0:2], np.ones(len(S))])
    best = []
    for i in range(len(S)):
        g = np.cross(mid[i], vps)  # lines through the midpoint and each VP
        dist = np.abs(g @ p1[i]) / np.hypot(g[:, 0], g[:, 1])
        best.append(dist.min())
    assert np.median(best) < 0.1


def test_blank_and_tiny_images_give_no_segments():
    assert len(detect_segments(np.full((100, 100), 128, np.uint8))) == 0
    assert len(detect_segments(np.zeros((5, 5), np.uint8))) == 0


def test_float_and_colour_input():
    img = edge_image(200, 150, 1.0, 0.2, -100.0, ss=4)
    g1 = detect_segments(img)
    g2 = detect_segments(img.astype(np.float32) / 255.0)
    g3 = detect_segments(cv2.cvtColor(img, cv2.COLOR_GRAY2BGR))
    assert len(g1) >= 1 and len(g2) == len(g1) and len(g3) == len(g1)
    np.testing.assert_allclose(g2.segments, g1.segments, atol=0.05)


# --- LSD on overlapping bands (two threads), stitched at the seams -------------------------

from sv3dvision.core.segments import (  # noqa: E402
    band_layout,
    lsd_grid_quantum,
    segment_lengths,
    span_segments,
    stitch_bands,
)


def test_lsd_grid_quantum():
    assert lsd_grid_quantum(0.8) == 5
    assert lsd_grid_quantum(0.5) == 2
    assert lsd_grid_quantum(1.0) == 1


def test_band_layout_covers_the_image_and_owns_each_row_once():
    lay = band_layout(480, 2, 20, 5)
    assert len(lay) == 2
    (a0, a1, alo, ahi), (b0, b1, blo, bhi) = lay
    assert a0 == 0 and b1 == 480 and alo == -np.inf and bhi == np.inf
    assert ahi == blo and (blo + 0.5) % 5 == 0  # one seam, on LSD's resampling grid
    assert a1 - (ahi + 0.5) == 20 and (blo + 0.5) - b0 == 20 and b0 % 5 == 0
    assert band_layout(480, 1, 20, 5) == [(0, 480, -np.inf, np.inf)]


def _endpoint_distance(s, t):
    """Largest endpoint distance between two segments (either orientation)."""
    d1 = max(np.hypot(*(s[0:2] - t[0:2])), np.hypot(*(s[2:4] - t[2:4])))
    d2 = max(np.hypot(*(s[0:2] - t[2:4])), np.hypot(*(s[2:4] - t[0:2])))
    return min(d1, d2)


def _angle_deg(s, t):
    a, b = s[2:4] - s[0:2], t[2:4] - t[0:2]
    return np.degrees(np.arccos(min(1.0, abs(a @ b) / np.hypot(*a) / np.hypot(*b))))


@pytest.mark.parametrize("theta", [0.05, 0.6, 1.2, 1.45])
def test_segment_across_the_seam_is_one_segment_equal_to_the_untiled_one(theta):
    # the normal (a, b) = (cos, sin) theta: theta = 0.05 is a steep line crossing the seam
    # almost at right angles, theta = 1.45 a shallow one running along it
    a, b = np.cos(theta), np.sin(theta)
    seam = band_layout(480, 2, 20, 5)[0][3]
    c = -(a * 330 + b * seam) + 0.29
    img = edge_image(640, 480, a, b, c, ss=4)
    one = detect_segments(img, max_side=None, n_bands=1)
    two = detect_segments(img, max_side=None, n_bands=2)
    s1 = one.segments[np.argmax(one.lengths)]
    s2 = two.segments[np.argmax(two.lengths)]
    assert min(s2[1], s2[3]) < seam - 30 < seam + 30 < max(s2[1], s2[3])  # really crosses
    assert _endpoint_distance(s1, s2) < 0.1
    assert _angle_deg(s1, s2) < 0.05
    # nothing duplicated: the edge gives as many segments as without bands, and no second
    # segment lies on it
    assert len(two) == len(one)
    others = np.delete(two.segments, np.argmax(two.lengths), axis=0)
    on_line = [np.max(np.abs(a * o[0::2] + b * o[1::2] + c)) < 1.0 for o in others]
    assert not any(on_line)


def test_banded_room_matches_the_untiled_segments():
    room = box_room.render(width=640, height=480, f=520.0, ss=2)
    one = detect_segments(room.image, n_bands=1)
    two = detect_segments(room.image, n_bands=2)
    seam = band_layout(480, 2, 20, 5)[0][3]
    long1 = one.segments[one.lengths > 40]
    # every long untiled segment is found again; those away from the seam as they were (to
    # LSD's float32 output: a band's origin is shifted)
    far = (np.minimum(long1[:, 1], long1[:, 3]) > seam + 25) | (
        np.maximum(long1[:, 1], long1[:, 3]) < seam - 25
    )
    d = np.array([min(_endpoint_distance(s, t) for t in two.segments) for s in long1])
    assert far.sum() > 10 and (~far).sum() >= 3
    assert np.all(d[far] < 1e-3)
    assert np.median(d[~far]) < 0.1 and np.mean(d < 1.5) > 0.95
    # no duplicates: no two long banded segments lie on each other
    S = two.segments[two.lengths > 20]
    for i in range(len(S)):
        for j in range(i + 1, len(S)):
            if _angle_deg(S[i], S[j]) < 1.0:
                t = (S[i, 2:4] - S[i, 0:2]) / np.hypot(*(S[i, 2:4] - S[i, 0:2]))
                nrm = np.array([-t[1], t[0]])
                off = max(abs(nrm @ (S[j, 0:2] - S[i, 0:2])), abs(nrm @ (S[j, 2:4] - S[i, 0:2])))
                s0, s1 = sorted([t @ (S[j, 0:2] - S[i, 0:2]), t @ (S[j, 2:4] - S[i, 0:2])])
                shared = min(np.hypot(*(S[i, 2:4] - S[i, 0:2])), s1) - max(0.0, s0)
                assert not (off < 1.0 and shared > 2.0), (S[i], S[j])


def test_stitch_joins_pieces_clips_the_rest_and_keeps_orientation():
    lay = band_layout(200, 2, 20, 5)  # seam at v = 99.5, band rows [0, 120) and [80, 200)
    top = np.array(
        [
            [50.0, 10.0, 60.0, 119.0],  # crosses the seam, cut at the band's end
            [10.0, 90.0, 40.0, 90.0],  # horizontal, in the overlap, own half
            [150.0, 95.0, 150.0, 110.0],
        ]
    )  # a stub the bottom band does not see
    x_at = lambda v: 50.0 + 10.0 * (v - 10.0) / 109.0  # noqa: E731  (the first segment's line)
    bottom = np.array(
        [
            [x_at(81.0), 81.0, x_at(199.0), 199.0],  # its continuation, from row 80
            [10.0, 90.0, 40.0, 90.0],  # the same horizontal segment
            [300.0, 150.0, 300.0, 190.0],
        ]
    )
    out = stitch_bands([top, bottom], lay)
    assert len(out) == 4
    joined = out[np.argmax(segment_lengths(out))]
    np.testing.assert_allclose(joined, [50.0, 10.0, x_at(199.0), 199.0], atol=1e-9)
    assert sum(np.allclose(o, [10.0, 90.0, 40.0, 90.0]) for o in out) == 1
    assert any(np.allclose(o, [150.0, 95.0, 150.0, 99.5]) for o in out)  # clipped at the seam
    assert any(np.allclose(o, [300.0, 150.0, 300.0, 190.0]) for o in out)


def test_span_segments_fits_each_group():
    rng = np.random.default_rng(3)
    p, q = np.array([10.0, 20.0]), np.array([310.0, 120.0])
    t = np.sort(rng.uniform(0, 1, 6))
    pieces_a = np.column_stack([p + t[0::2, None] * (q - p), p + t[1::2, None] * (q - p)])
    pieces_b = np.array([[400.0, 5.0, 400.0, 50.0], [400.0, 60.0, 400.0, 90.0]])[:, [2, 3, 0, 1]]
    out = span_segments(np.vstack([pieces_a, pieces_b]), np.array([0, 0, 0, 1, 1]), 2)
    np.testing.assert_allclose(out[0], np.r_[p + t[0] * (q - p), p + t[-1] * (q - p)], atol=1e-9)
    np.testing.assert_allclose(out[1], [400.0, 90.0, 400.0, 5.0], atol=1e-9)  # orientation kept


def test_stitch_prefers_the_version_clear_of_a_band_cut():
    lay = band_layout(200, 2, 20, 5)  # band rows [0, 120) and [80, 200)
    # the top band's version reaches its cut row (119) and grew longer there; the bottom
    # band sees the whole segment well inside its rows: that version is the untiled one
    top = np.array([[200.0, 105.0, 260.0, 119.0]])
    bottom = np.array([[200.0, 105.0, 240.0, 105.0 + 40.0 * 14.0 / 60.0]])
    out = stitch_bands([top, bottom], lay)
    assert len(out) == 1
    np.testing.assert_allclose(out[0], bottom[0], atol=1e-9)


@pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")
def test_banded_lsd_works_in_a_forked_child():
    # the parent's worker threads do not exist in a forked child: it must not wait on them
    img = edge_image(640, 480, 0.2, 1.0, -260.0, ss=2)
    parent = detect_segments(img, max_side=None, n_bands=2).segments
    # let OpenCV's own worker pool go idle first: a fork while one of its workers holds the
    # pool's mutex (its active wait after a parallel_for) deadlocks the child inside OpenCV,
    # not in our code (opencv/opencv#5150); seen once in a loaded full run
    time.sleep(0.5)
    pid = os.fork()
    if pid == 0:  # child: exit 0 when the result is the parent's; killed if it hangs
        signal.alarm(30)
        try:
            child = detect_segments(img, max_side=None, n_bands=2).segments
            os._exit(0 if np.array_equal(child, parent) else 1)
        except BaseException:
            os._exit(2)
    _, status = os.waitpid(pid, 0)
    how = (
        f"exit {os.WEXITSTATUS(status)} (1: other segments, 2: an exception)"
        if os.WIFEXITED(status)
        else f"killed by signal {os.WTERMSIG(status)} (14: hung for 30 s)"
    )
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0, how
