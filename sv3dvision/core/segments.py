"""Straight edge segments of a grey image, with sub-pixel endpoints.

Output arrays follow the core conventions: ``(N, 4)`` rows ``(u1, v1, u2, v2)`` in
*distorted* pixels of the full-resolution image (origin at the centre of the top-left pixel).

Method (chosen by measurement, see ``tests/benchmarks``):

1. OpenCV's LSD (``cv2.createLineSegmentDetector``, no refinement) finds segments. On a large
   image it runs on a pyramid level whose longer side is at most ``max_side`` pixels: LSD's
   cost grows with the pixel count (0.47 s at 3008x2000 on the 2-core reference machine,
   0.06 s at half size) while the long segments that fix vanishing points survive the
   down-sampling.
2. Every segment is then refined on the *full-resolution* image: the intensity profile across
   the segment is sampled (bilinear) at stations along it, the gradient peak of each profile is
   located to sub-pixel precision (parabola through the three samples around the maximum), and
   a weighted total-least-squares line is fitted to those edge points. This removes LSD's
   ~0.15 px bias and the pyramid's quantisation. The edge points are kept: they are the
   evidence for the straightness (plumb-line) distortion estimate.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

# Half-width of the cross profile (px) and its sampling step (px).
PROFILE_HALF = 3.0
PROFILE_STEP = 0.5
# Spacing of the refinement stations along a segment (px) and their maximum number.
STATION_SPACING = 4.0
MAX_STATIONS = 48
# LSD's internal Gaussian down-sampling (see detect_segments)
LSD_SCALE = 0.8


@dataclass
class SegmentSet:
    """Segments with their edge points.

    segments : (N, 4) endpoints, distorted full-resolution px.
    rms_px : (N,) RMS orthogonal distance of the edge points to the fitted line, px
        (NaN when a segment could not be refined and kept LSD's endpoints).
    points : list of N arrays (M_i, 2) of sub-pixel edge points, distorted px.
    scale : pyramid scale the detector ran at (1.0 = full resolution).
    """

    segments: np.ndarray
    rms_px: np.ndarray
    points: list = field(default_factory=list)
    scale: float = 1.0

    def __len__(self) -> int:
        return len(self.segments)

    @property
    def lengths(self) -> np.ndarray:
        return segment_lengths(self.segments)


def segment_lengths(segments: np.ndarray) -> np.ndarray:
    s = np.asarray(segments, float).reshape(-1, 4)
    return np.hypot(s[:, 2] - s[:, 0], s[:, 3] - s[:, 1])


def to_gray_float(image: np.ndarray) -> np.ndarray:
    """(H, W) or (H, W, 3) image -> (H, W) float32 grey in [0, 255]."""
    a = np.asarray(image)
    if a.ndim == 3:
        if a.shape[2] == 4:
            a = a[:, :, :3]
        a = cv2.cvtColor(a.astype(np.float32), cv2.COLOR_BGR2GRAY)
    a = a.astype(np.float32)
    if a.size and float(np.nanmax(a)) <= 1.0 + 1e-6:
        a = a * 255.0  # float images in [0, 1]
    return np.nan_to_num(a)


def lsd_segments(gray_u8: np.ndarray, scale: float = 0.8) -> np.ndarray:
    """Raw LSD segments ``(N, 4)`` in the pixel frame of ``gray_u8``.

    OpenCV 4 returns ``(N, 1, 4)``, OpenCV 5 ``(N, 4)``, and ``None`` when nothing is found;
    all are normalised to ``(N, 4)`` float64. ``scale`` is LSD's own Gaussian
    down-sampling (OpenCV default 0.8).
    """
    lsd = cv2.createLineSegmentDetector(cv2.LSD_REFINE_NONE, scale)
    out = lsd.detect(gray_u8)
    lines = out[0] if isinstance(out, tuple) else out
    if lines is None:
        return np.zeros((0, 4))
    return np.asarray(lines, np.float64).reshape(-1, 4)


def pyramid_scale(width: int, height: int, max_side: int | None) -> float:
    """Power-of-two down-scaling factor (<= 1) that brings the longer side to <= max_side."""
    if not max_side:
        return 1.0
    s = 1.0
    while max(width, height) * s > max_side:
        s *= 0.5
    return s


def detect_segments(gray: np.ndarray, *, min_length: float = 10.0, max_side: int | None = 1600,
                    refine: bool = True, lsd_scale: float = LSD_SCALE) -> SegmentSet:
    """Segments of a grey image, sub-pixel, in full-resolution distorted pixels.

    gray : (H, W) uint8 or float image (float in [0, 1] or [0, 255]).
    min_length : shortest segment kept, full-resolution px.
    max_side : LSD runs on the pyramid level whose longer side is <= max_side (None: full).
    refine : fit each segment to the full-resolution gradient (see module docstring).
    lsd_scale : LSD's internal down-sampling; 0.5 instead of OpenCV's 0.8 runs 2.4x faster
        and drops texture fragments, and the refinement restores the sub-pixel positions.
    """
    g = to_gray_float(gray)
    H, W = g.shape
    s = pyramid_scale(W, H, max_side)
    g8 = np.clip(g + 0.5, 0, 255).astype(np.uint8)
    small = g8 if s == 1.0 else cv2.resize(g8, (max(1, round(W * s)), max(1, round(H * s))),
                                            interpolation=cv2.INTER_AREA)
    raw = lsd_segments(small, lsd_scale)
    if s != 1.0 and len(raw):
        # pixel centres: full = (small + 0.5) / s - 0.5
        raw = (raw + 0.5) / s - 0.5
    raw = raw[segment_lengths(raw) >= min_length]
    if not refine or len(raw) == 0:
        return SegmentSet(raw, np.full(len(raw), np.nan), [np.zeros((0, 2))] * len(raw), s)
    segs, rms, pts = refine_segments(g, raw)
    keep = segment_lengths(segs) >= min_length
    return SegmentSet(segs[keep], rms[keep], [p for p, k in zip(pts, keep) if k], s)


def refine_segments(gray_f: np.ndarray, segments: np.ndarray):
    """Refine segments on the gradient of the full-resolution image.

    Returns ``(segments (N, 4), rms_px (N,), points list of (M_i, 2))``. A segment whose
    profiles show no clear edge keeps its input endpoints (rms NaN).
    """
    segs = np.asarray(segments, float).reshape(-1, 4)
    n = len(segs)
    p1, p2 = segs[:, 0:2], segs[:, 2:4]
    d = p2 - p1
    L = np.hypot(d[:, 0], d[:, 1])
    t = d / L[:, None]
    nrm = np.column_stack([-t[:, 1], t[:, 0]])
    m = np.clip(np.ceil(L / STATION_SPACING).astype(int), 3, MAX_STATIONS)
    seg_id = np.repeat(np.arange(n), m)
    # station positions in (0, 1), avoiding the ends where edges bend into corners
    start = np.concatenate([[0], np.cumsum(m)[:-1]])
    k = np.arange(seg_id.size) - start[seg_id]
    frac = (k + 0.5) / m[seg_id]
    frac = 0.04 + 0.92 * frac
    centres = p1[seg_id] + frac[:, None] * d[seg_id]
    offs = np.arange(-PROFILE_HALF, PROFILE_HALF + 1e-9, PROFILE_STEP)
    nn = nrm[seg_id]
    mapx = (centres[:, 0:1] + offs[None, :] * nn[:, 0:1]).astype(np.float32)
    mapy = (centres[:, 1:2] + offs[None, :] * nn[:, 1:2]).astype(np.float32)
    prof = _remap_rows(gray_f, mapx, mapy)
    der = np.abs(np.diff(prof, axis=1))  # derivative at offs[:-1] + step/2
    j = np.argmax(der, axis=1)
    rows = np.arange(len(j))
    jc = np.clip(j, 1, der.shape[1] - 2)
    ym, y0, yp = der[rows, jc - 1], der[rows, jc], der[rows, jc + 1]
    den = ym - 2 * y0 + yp
    sub = np.where(np.abs(den) > 1e-9, 0.5 * (ym - yp) / np.where(np.abs(den) > 1e-9, den, 1.0), 0.0)
    sub = np.clip(sub, -0.5, 0.5)
    pos = offs[0] + PROFILE_STEP * (jc + 0.5 + sub)
    peak = y0
    # a station counts when its peak is interior and clearly above the profile's background
    bg = np.median(der, axis=1)
    ok = (j >= 1) & (j <= der.shape[1] - 2) & (peak > 2.0 * bg + 1.0)
    pts_all = centres + pos[:, None] * nn
    w = np.where(ok, peak, 0.0)
    c, dirv, res, wsum = _tls_lines_grouped(pts_all, w, start, n)
    # robust second pass: drop edge points more than 3 weighted-RMS off the line
    r_rms = np.sqrt(np.add.reduceat(w * res ** 2, start) / np.maximum(wsum, 1e-300))
    w = np.where(np.abs(res) <= 3.0 * r_rms[seg_id] + 0.1, w, 0.0)
    c, dirv, res, wsum = _tls_lines_grouped(pts_all, w, start, n)
    n_ok = np.add.reduceat((w > 0).astype(float), start)
    normal = np.column_stack([-dirv[:, 1], dirv[:, 0]])
    e1 = np.sum((p1 - c) * normal, axis=1)
    e2 = np.sum((p2 - c) * normal, axis=1)
    # enough clear stations, and the fitted line close to the detected one (else another
    # edge was caught and LSD's endpoints are kept)
    good = (n_ok >= 3) & (n_ok >= 0.5 * m) & (np.abs(e1) <= 1.5) & (np.abs(e2) <= 1.5)
    out = segs.copy()
    out[good, 0:2] = (p1 - e1[:, None] * normal)[good]
    out[good, 2:4] = (p2 - e2[:, None] * normal)[good]
    rms = np.where(good, np.sqrt(np.add.reduceat(w * res ** 2, start) / np.maximum(wsum, 1e-300)), np.nan)
    keep_pt = (w > 0) & good[seg_id]
    bounds = np.concatenate([start, [seg_id.size]])
    split = np.split(np.arange(seg_id.size), bounds[1:-1])
    points = [pts_all[ix[keep_pt[ix]]] for ix in split]
    return out, rms, points


def _tls_lines_grouped(P: np.ndarray, w: np.ndarray, start: np.ndarray, n: int):
    """Weighted TLS line of each group of consecutive points (groups begin at ``start``).

    Returns centroids (n, 2), unit directions (n, 2), per-point residuals, weight sums (n,).
    The 2x2 scatter's principal axis is in closed form: angle = atan2(2 Sxy, Sxx - Syy) / 2.
    """
    gid = np.repeat(np.arange(n), np.diff(np.concatenate([start, [len(P)]])))
    ws = np.add.reduceat(w, start)
    wsafe = np.maximum(ws, 1e-300)
    cx = np.add.reduceat(w * P[:, 0], start) / wsafe
    cy = np.add.reduceat(w * P[:, 1], start) / wsafe
    dx, dy = P[:, 0] - cx[gid], P[:, 1] - cy[gid]
    sxx = np.add.reduceat(w * dx * dx, start)
    syy = np.add.reduceat(w * dy * dy, start)
    sxy = np.add.reduceat(w * dx * dy, start)
    ang = 0.5 * np.arctan2(2 * sxy, sxx - syy)
    dirv = np.column_stack([np.cos(ang), np.sin(ang)])
    res = -dx * dirv[gid, 1] + dy * dirv[gid, 0]
    return np.column_stack([cx, cy]), dirv, res, ws


def _remap_rows(img: np.ndarray, mapx: np.ndarray, mapy: np.ndarray) -> np.ndarray:
    """Bilinear samples of ``img`` at (mapx, mapy) (any 2-D shape; cv2.remap limits rows)."""
    out = np.empty(mapx.shape, np.float32)
    step = 30000
    for a in range(0, mapx.shape[0], step):
        out[a:a + step] = cv2.remap(img, mapx[a:a + step], mapy[a:a + step], cv2.INTER_LINEAR,
                                    borderMode=cv2.BORDER_REPLICATE)
    return out.astype(np.float64)
