"""Segment extraction on exact synthetic edges."""
import importlib.util
import os
import sys

import cv2
import numpy as np
import pytest

from sv3dvision.core.segments import detect_segments, lsd_segments, pyramid_scale

_spec = importlib.util.spec_from_file_location(
    "box_room", os.path.join(os.path.dirname(__file__), "..", "fixtures", "auto", "box_room.py"))
box_room = sys.modules.setdefault("box_room", importlib.util.module_from_spec(_spec))
_spec.loader.exec_module(box_room)


def edge_image(W, H, a, b, c, ss=8, noise=1.0, seed=0):
    """Anti-aliased step edge along the line a u + b v + c = 0 (pixel centres at integers)."""
    yy, xx = np.mgrid[0:H * ss, 0:W * ss]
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
