"""Straight edge segments of a grey image, with sub-pixel endpoints.

Output arrays follow the core conventions: ``(N, 4)`` rows ``(u1, v1, u2, v2)`` in
*distorted* pixels of the full-resolution image (origin at the centre of the top-left pixel).

Method (chosen by measurement, see ``tests/benchmarks``):

1. OpenCV's LSD (``cv2.createLineSegmentDetector``, no refinement) finds segments. On a large
   image it runs on a pyramid level whose longer side is at most ``max_side`` pixels: LSD's
   cost grows with the pixel count (0.47 s at 3008x2000 on the 2-core reference machine,
   0.06 s at half size) while the long segments that fix vanishing points survive the
   down-sampling. LSD runs on two overlapping horizontal bands of that level in two threads
   (OpenCV releases the GIL: ~0.6x the time of one call on two cores). Away from the seam a
   band's segments are the whole image's (the bands start on LSD's resampling grid); the
   segments of the two bands that follow one edge through the overlap are stitched into one
   (from the versions clear of a band's cut rows when there are such), all others are
   clipped to the half their band owns (:func:`lsd_segments_banded`). Near the seam 98 % of
   the whole-image segments are found again within 1.5 px (YUD). The number of bands is fixed
   (not the machine's core count): a photo gives the same segments on every machine; small
   images use one band.
2. Every segment is then refined on the *full-resolution* image: the intensity profile across
   the segment is sampled (bilinear) at stations along it, the gradient peak of each profile is
   located to sub-pixel precision (parabola through the three samples around the maximum), and
   a weighted total-least-squares line is fitted to those edge points. This removes LSD's
   ~0.15 px bias and the pyramid's quantisation. The edge points are kept: they are the
   evidence for the straightness (plumb-line) distortion estimate.
"""

from __future__ import annotations

import os
import threading
from concurrent.futures import ThreadPoolExecutor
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
# LSD runs on this many overlapping horizontal bands in parallel threads (see
# lsd_segments_banded), each at least MIN_BAND_PIXELS large, overlapping by BAND_MARGIN rows
LSD_BANDS = 2
MIN_BAND_PIXELS = 60_000
BAND_MARGIN = 20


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
    points: list[np.ndarray] = field(default_factory=list)
    scale: float = 1.0

    def __len__(self) -> int:
        return len(self.segments)

    @property
    def lengths(self) -> np.ndarray:
        return segment_lengths(self.segments)


def segment_lengths(segments: np.ndarray) -> np.ndarray:
    s = np.asarray(segments, float).reshape(-1, 4)
    return np.asarray(np.hypot(s[:, 2] - s[:, 0], s[:, 3] - s[:, 1]), float)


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
    return a if np.isfinite(a).all() else np.nan_to_num(a)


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


def lsd_grid_quantum(scale: float) -> int:
    """Smallest row count q with ``q * scale`` an integer (5 for 0.8; 1 if none up to 64).

    A band starting at a multiple of q is resampled by LSD on the same grid as the whole
    image, so its segments away from the band's edges are the whole image's, bit for bit.
    """
    for q in range(1, 65):
        if abs(q * scale - round(q * scale)) < 1e-9:
            return q
    return 1


def band_layout(
    height: int, n_bands: int, margin: int, quantum: int = 1
) -> list[tuple[int, int, float, float]]:
    """Horizontal bands for a banded LSD: ``(row0, row1, own_lo, own_hi)`` per band.

    Band k reads rows ``[row0, row1)`` and owns the segment parts with ``own_lo <= v <
    own_hi`` (v in pixel-centre coordinates; the seams lie half-way between two rows). The
    seams are multiples of ``quantum`` (see :func:`lsd_grid_quantum`); the bands overlap the
    seams by ``margin`` rows (a multiple of ``quantum`` as well) on both sides.
    """
    m = int(np.ceil(margin / quantum)) * quantum
    seams = [int(round(height * k / n_bands / quantum)) * quantum for k in range(1, n_bands)]
    lo = [-np.inf] + [s - 0.5 for s in seams]
    hi = [s - 0.5 for s in seams] + [np.inf]
    rows0 = [0] + [max(0, s - m) for s in seams]
    rows1 = [min(height, s + m) for s in seams] + [height]
    return list(zip(rows0, rows1, lo, hi))


def lsd_segments_banded(
    gray_u8: np.ndarray, scale: float = 0.8, n_bands: int = 2, margin: int = 20
) -> np.ndarray:
    """LSD on ``n_bands`` overlapping horizontal bands in parallel threads, stitched at the
    seams into the segments of the whole image (``(N, 4)``, frame of ``gray_u8``).

    OpenCV's LSD releases the GIL, so on two cores two bands take ~60 % of the time of the
    whole image. Stitching (:func:`stitch_bands`): the segments of two neighbouring bands
    that run along the same edge through their overlap are replaced by one segment spanning
    them; every other segment is clipped to the part its band owns, so nothing is counted
    twice. Away from the seams (more than ``margin`` rows) the segments are those of
    :func:`lsd_segments` on the whole image (to its float32 output); across a seam they agree
    to LSD's own precision, where LSD's region growing allows (the sub-pixel refinement then
    fits the whole edge).
    """
    H = gray_u8.shape[0]
    layout = band_layout(H, n_bands, margin, lsd_grid_quantum(scale))
    if len(layout) == 1:
        return lsd_segments(gray_u8, scale)
    jobs = [(gray_u8[r0:r1], scale) for r0, r1, _, _ in layout]
    ex = _executor()
    if ex is None:
        raw = [lsd_segments(*j) for j in jobs]
    else:
        raw = list(ex.map(lambda j: lsd_segments(*j), jobs))
    shifted = [r + np.array([0.0, r0, 0.0, r0]) for r, (r0, _, _, _) in zip(raw, layout)]
    return stitch_bands(shifted, layout)


_EXECUTOR = None
_EXECUTOR_LOCK = threading.Lock()


def _executor() -> ThreadPoolExecutor | None:
    """Module-wide pool of two worker threads (created on first use); None on one core."""
    global _EXECUTOR
    if _EXECUTOR is None and (os.cpu_count() or 1) >= 2:
        with _EXECUTOR_LOCK:  # two analyses started at once make one pool, not two
            if _EXECUTOR is None:
                _EXECUTOR = ThreadPoolExecutor(max_workers=2, thread_name_prefix="lsd-band")
    return _EXECUTOR


def _forget_executor() -> None:
    global _EXECUTOR, _EXECUTOR_LOCK
    _EXECUTOR = None  # a forked child has none of the parent's threads: it makes its own
    _EXECUTOR_LOCK = threading.Lock()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_executor)


# Stitching tolerances (px of the LSD image): two segments of neighbouring bands are the same
# edge when their parts inside the overlap share at least SEAM_OVERLAP_PX along the line, lie
# within SEAM_DIST_PX of each other's line and differ by less than SEAM_ANGLE_DEG.
SEAM_OVERLAP_PX = 2.0
SEAM_DIST_PX = 1.5
SEAM_ANGLE_DEG = 5.0
# LSD's Gaussian (~4 px at scale 0.8) and gradient reach this far from a band's cut rows
BAND_EDGE_PX = 5.0


def stitch_bands(
    band_segments: list[np.ndarray], layout: list[tuple[int, int, float, float]]
) -> np.ndarray:
    """Join the per-band segments (``(N_k, 4)`` each, whole-image frame) across the seams.

    ``layout`` is :func:`band_layout`'s. Segments of bands k and k+1 are linked when their
    parts inside the rows both bands read satisfy the SEAM_* tolerances; linked groups
    (connected components) become the segment through the endpoints of the group's versions
    (length-weighted total least squares, spanning their extreme projections) -- only of the
    versions clear of their band's cut rows when there are such (:func:`_near_cut`); unlinked
    segments are clipped to their band's own rows.
    """
    segs = np.vstack(band_segments) if band_segments else np.zeros((0, 4))
    band = np.repeat(np.arange(len(band_segments)), [len(b) for b in band_segments])
    n = len(segs)
    ii_all, jj_all = [], []
    for k in range(len(layout) - 1):
        z0, z1 = layout[k + 1][0], layout[k][1] - 1  # rows read by both bands k and k+1
        ia = np.flatnonzero(band == k)
        ib = np.flatnonzero(band == k + 1)
        ca, okA = _clip_rows(segs[ia], z0, z1)
        cb, okB = _clip_rows(segs[ib], z0, z1)
        ia, ca, ib, cb = ia[okA], ca[okA], ib[okB], cb[okB]
        if len(ia) == 0 or len(ib) == 0:
            continue
        # candidates: bounding boxes of the overlap parts within SEAM_DIST_PX of each other
        lo_a, hi_a = np.minimum(ca[:, 0:2], ca[:, 2:4]), np.maximum(ca[:, 0:2], ca[:, 2:4])
        lo_b, hi_b = (
            np.minimum(cb[:, 0:2], cb[:, 2:4]) - SEAM_DIST_PX,
            np.maximum(cb[:, 0:2], cb[:, 2:4]) + SEAM_DIST_PX,
        )
        near = (
            (lo_a[:, None, 0] <= hi_b[None, :, 0])
            & (hi_a[:, None, 0] >= lo_b[None, :, 0])
            & (lo_a[:, None, 1] <= hi_b[None, :, 1])
            & (hi_a[:, None, 1] >= lo_b[None, :, 1])
        )
        I, J = np.nonzero(near)
        link = _same_edge(ca[I], cb[J])
        ii_all.append(ia[I[link]])
        jj_all.append(ib[J[link]])
    ii = np.concatenate(ii_all) if ii_all else np.zeros(0, int)
    jj = np.concatenate(jj_all) if jj_all else np.zeros(0, int)
    linked = np.zeros(n, bool)
    linked[ii] = linked[jj] = True
    out = []
    for k, (_, _, lo, hi) in enumerate(layout):
        sel = np.flatnonzero((band == k) & ~linked)
        c, ok = _clip_rows(segs[sel], lo, hi)
        out.append(c[ok])
    if len(ii):
        nodes = np.flatnonzero(linked)
        pos = np.full(n, -1)
        pos[nodes] = np.arange(len(nodes))
        n_comp, comp = _components(len(nodes), pos[ii], pos[jj])
        # a version that stays clear of its band's cut rows is LSD's on the whole image: the
        # group is its clean versions when it has any (a version touching a cut may have grown
        # differently), else all of them (the edge runs through the whole overlap)
        clean = ~_near_cut(segs[nodes], band[nodes], layout)
        use = clean | (np.bincount(comp, clean, n_comp)[comp] == 0)
        out.append(span_segments(segs[nodes[use]], comp[use], n_comp))
    return np.vstack(out) if out else np.zeros((0, 4))


def _components(n: int, ii: np.ndarray, jj: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected components of the graph on n nodes with edges (ii, jj): (count, labels),
    labelled in the order of their smallest node (as scipy's connected_components). A small
    union-find: a seam links a few dozen pairs, for which scipy.sparse costs ~10x more."""
    parent = list(range(n))

    def root(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in zip(ii.tolist(), jj.tolist()):
        ra, rb = root(a), root(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)  # the root is the component's smallest node
    roots = np.array([root(x) for x in range(n)], np.int64)
    uniq, labels = np.unique(roots, return_inverse=True)
    return len(uniq), labels.ravel()


def _near_cut(
    segs: np.ndarray, band: np.ndarray, layout: list[tuple[int, int, float, float]]
) -> np.ndarray:
    """(N,) bool: segment comes within BAND_EDGE_PX of a row where its band was cut out of the
    image (not the image's own top and bottom)."""
    r0 = np.array([b[0] for b in layout], float)[band]
    r1 = np.array([b[1] for b in layout], float)[band]
    vmin, vmax = np.minimum(segs[:, 1], segs[:, 3]), np.maximum(segs[:, 1], segs[:, 3])
    near = ((band > 0) & (vmin < r0 + BAND_EDGE_PX)) | (
        (band < len(layout) - 1) & (vmax > r1 - 1 - BAND_EDGE_PX)
    )
    return np.asarray(near, bool)


def _clip_rows(segs: np.ndarray, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """Parts of segments ``(N, 4)`` with ``lo <= v <= hi``; returns (clipped (N, 4), nonempty)."""
    s = np.asarray(segs, float).reshape(-1, 4)
    v1, v2 = s[:, 1], s[:, 3]
    dv = v2 - v1
    flat = np.abs(dv) < 1e-12
    with np.errstate(divide="ignore", invalid="ignore"):
        ta = np.where(flat, -np.inf, (lo - v1) / dv)
        tb = np.where(flat, np.inf, (hi - v1) / dv)
    t0 = np.clip(np.minimum(ta, tb), 0.0, 1.0)
    t1 = np.clip(np.maximum(ta, tb), 0.0, 1.0)
    # a horizontal segment lies wholly inside or wholly outside
    inside_flat = flat & (v1 >= lo) & (v1 <= hi)
    t0 = np.where(flat, 0.0, t0)
    t1 = np.where(flat, np.where(inside_flat, 1.0, 0.0), t1)
    d = s[:, 2:4] - s[:, 0:2]
    out = np.column_stack([s[:, 0:2] + t0[:, None] * d, s[:, 0:2] + t1[:, None] * d])
    return out, (t1 - t0) * np.hypot(d[:, 0], d[:, 1]) > 1e-9


def _same_edge(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pairwise test (rows of ``a`` against rows of ``b``) of the SEAM_* tolerances."""
    da, db = a[:, 2:4] - a[:, 0:2], b[:, 2:4] - b[:, 0:2]
    La, Lb = np.hypot(da[:, 0], da[:, 1]), np.hypot(db[:, 0], db[:, 1])
    ta, tb = da / La[:, None], db / Lb[:, None]
    cos = np.sum(ta * tb, axis=1)  # signed: LSD orients a segment by its gradient's polarity
    na = np.column_stack([-ta[:, 1], ta[:, 0]])
    nb = np.column_stack([-tb[:, 1], tb[:, 0]])
    dist = np.maximum.reduce(
        [
            np.abs(np.sum(na * (b[:, 0:2] - a[:, 0:2]), 1)),
            np.abs(np.sum(na * (b[:, 2:4] - a[:, 0:2]), 1)),
            np.abs(np.sum(nb * (a[:, 0:2] - b[:, 0:2]), 1)),
            np.abs(np.sum(nb * (a[:, 2:4] - b[:, 0:2]), 1)),
        ]
    )
    s0 = np.sum(ta * (b[:, 0:2] - a[:, 0:2]), 1)
    s1 = np.sum(ta * (b[:, 2:4] - a[:, 0:2]), 1)
    shared = np.minimum(La, np.maximum(s0, s1)) - np.maximum(0.0, np.minimum(s0, s1))
    same = (
        (cos >= np.cos(np.radians(SEAM_ANGLE_DEG)))
        & (dist <= SEAM_DIST_PX)
        & (shared >= SEAM_OVERLAP_PX)
    )
    return np.asarray(same, bool)


def span_segments(pieces: np.ndarray, group: np.ndarray, n_groups: int) -> np.ndarray:
    """One segment per group of pieces of one edge: ``(n_groups, 4)``.

    pieces : (M, 4); group : (M,) group index in ``[0, n_groups)`` (every group non-empty).
    Each group's segment lies on the length-weighted total-least-squares line through its
    pieces' endpoints (principal axis of the 2x2 scatter, in closed form), spans their extreme
    projections on it, and keeps the pieces' orientation (LSD's gradient polarity).
    """
    P = np.asarray(pieces, float).reshape(-1, 4)
    g = np.asarray(group)
    L = segment_lengths(P)
    ws = np.maximum(np.bincount(g, 2.0 * L, n_groups), 1e-300)
    cx = np.bincount(g, L * (P[:, 0] + P[:, 2]), n_groups) / ws
    cy = np.bincount(g, L * (P[:, 1] + P[:, 3]), n_groups) / ws
    a = P - np.column_stack([cx, cy, cx, cy])[g]  # endpoints about their group's centroid
    sxx = np.bincount(g, L * (a[:, 0] ** 2 + a[:, 2] ** 2), n_groups)
    syy = np.bincount(g, L * (a[:, 1] ** 2 + a[:, 3] ** 2), n_groups)
    sxy = np.bincount(g, L * (a[:, 0] * a[:, 1] + a[:, 2] * a[:, 3]), n_groups)
    ang = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    dx, dy = np.cos(ang), np.sin(ang)
    flip = np.bincount(g, (P[:, 2] - P[:, 0]) * dx[g] + (P[:, 3] - P[:, 1]) * dy[g], n_groups) < 0
    dx, dy = np.where(flip, -dx, dx), np.where(flip, -dy, dy)
    s1 = a[:, 0] * dx[g] + a[:, 1] * dy[g]
    s2 = a[:, 2] * dx[g] + a[:, 3] * dy[g]
    lo = np.full(n_groups, np.inf)
    hi = np.full(n_groups, -np.inf)
    np.minimum.at(lo, g, np.minimum(s1, s2))
    np.maximum.at(hi, g, np.maximum(s1, s2))
    return np.column_stack([cx + lo * dx, cy + lo * dy, cx + hi * dx, cy + hi * dy])


def pyramid_scale(width: int, height: int, max_side: int | None) -> float:
    """Power-of-two down-scaling factor (<= 1) that brings the longer side to <= max_side."""
    if not max_side:
        return 1.0
    s = 1.0
    while max(width, height) * s > max_side:
        s *= 0.5
    return s


def detect_segments(
    gray: np.ndarray,
    *,
    min_length: float = 10.0,
    max_side: int | None = 1600,
    refine: bool = True,
    lsd_scale: float = LSD_SCALE,
    n_bands: int | None = None,
) -> SegmentSet:
    """Segments of a grey image, sub-pixel, in full-resolution distorted pixels.

    gray : (H, W) uint8 or float image (float in [0, 1] or [0, 255]).
    min_length : shortest segment kept, full-resolution px.
    max_side : LSD runs on the pyramid level whose longer side is <= max_side (None: full).
    refine : fit each segment to the full-resolution gradient (see module docstring).
    lsd_scale : LSD's internal down-sampling; 0.5 instead of OpenCV's 0.8 runs 2.4x faster
        and drops texture fragments, and the refinement restores the sub-pixel positions.
    n_bands : horizontal bands LSD runs on in parallel (1 = the whole image at once); default
        :data:`LSD_BANDS`, or 1 when the LSD image is small (see :func:`default_bands`).
    """
    g = to_gray_float(gray)
    H, W = g.shape
    s = pyramid_scale(W, H, max_side)
    g8 = np.clip(g + 0.5, 0, 255).astype(np.uint8)
    small = (
        g8
        if s == 1.0
        else cv2.resize(
            g8, (max(1, round(W * s)), max(1, round(H * s))), interpolation=cv2.INTER_AREA
        )
    )
    nb = default_bands(*small.shape) if n_bands is None else int(n_bands)
    raw = (
        lsd_segments_banded(small, lsd_scale, nb, BAND_MARGIN)
        if nb > 1
        else lsd_segments(small, lsd_scale)
    )
    if s != 1.0 and len(raw):
        # pixel centres: full = (small + 0.5) / s - 0.5
        raw = (raw + 0.5) / s - 0.5
    raw = raw[segment_lengths(raw) >= min_length]
    if not refine or len(raw) == 0:
        return SegmentSet(raw, np.full(len(raw), np.nan), [np.zeros((0, 2))] * len(raw), s)
    segs, rms, pts = refine_segments(g, raw)
    keep = segment_lengths(segs) >= min_length
    return SegmentSet(segs[keep], rms[keep], [p for p, k in zip(pts, keep) if k], s)


def default_bands(height: int, width: int) -> int:
    """Bands for the LSD image ``(height, width)``: :data:`LSD_BANDS`, or 1 when a band would
    hold fewer than :data:`MIN_BAND_PIXELS` (the threads' overhead would eat the gain).

    Fixed, not the machine's core count, so that the segments of a photo are the same on
    every machine."""
    return (
        LSD_BANDS
        if height * width >= LSD_BANDS * MIN_BAND_PIXELS and height >= 8 * BAND_MARGIN
        else 1
    )


def refine_segments(
    gray_f: np.ndarray, segments: np.ndarray
) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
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
    sub = np.where(
        np.abs(den) > 1e-9, 0.5 * (ym - yp) / np.where(np.abs(den) > 1e-9, den, 1.0), 0.0
    )
    sub = np.clip(sub, -0.5, 0.5)
    pos = offs[0] + PROFILE_STEP * (jc + 0.5 + sub)
    peak = y0
    # a station counts when its peak is interior and clearly above the profile's background
    bg = _row_medians(der)
    ok = (j >= 1) & (j <= der.shape[1] - 2) & (peak > 2.0 * bg + 1.0)
    pts_all = centres + pos[:, None] * nn
    w = np.where(ok, peak, 0.0)
    c, dirv, res, wsum = _tls_lines_grouped(pts_all, w, start, n)
    # robust second pass: drop edge points more than 3 weighted-RMS off the line
    r_rms = np.sqrt(np.add.reduceat(w * res**2, start) / np.maximum(wsum, 1e-300))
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
    rms = np.where(
        good, np.sqrt(np.add.reduceat(w * res**2, start) / np.maximum(wsum, 1e-300)), np.nan
    )
    keep_pt = (w > 0) & good[seg_id]
    # the kept points are in segment order: one split by their counts
    P = pts_all[keep_pt]
    ends = np.cumsum(np.bincount(seg_id[keep_pt], minlength=n)).tolist()
    points = [P[a:b] for a, b in zip([0] + ends[:-1], ends)]  # slices: np.split is 10x slower
    return out, rms, points


def _row_medians(a: np.ndarray) -> np.ndarray:
    """``np.median(a, axis=1)`` of a finite (N, K) array; sorting the short rows is ~6x faster
    than the partition np.median uses."""
    k = a.shape[1]
    srt = np.sort(a, axis=1)
    return srt[:, k // 2] if k % 2 else (srt[:, k // 2 - 1] + srt[:, k // 2]) / 2.0


def _tls_lines_grouped(
    P: np.ndarray, w: np.ndarray, start: np.ndarray, n: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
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
        out[a : a + step] = cv2.remap(
            img,
            mapx[a : a + step],
            mapy[a : a + step],
            cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_REPLICATE,
        )
    return out.astype(np.float64)
