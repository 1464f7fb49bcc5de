"""Joining collinear pieces of one edge into a single segment.

Segments ``(N, 4)`` in pixels. LSD breaks a long edge wherever the gradient weakens
(occlusions, texture, slight curvature from lens distortion); the pieces of one edge fix a
vanishing point better once joined, because the direction error of a segment falls with its
length.

Two segments are joined when
* their directions differ by less than ``angle_tol_deg``;
* both endpoints of each lie within ``dist_tol_px`` of the other's line (orthogonal
  distance);
* the gap between them along the line is below ``gap_tol_px``.
Compatible pairs are linked into connected components; each component becomes one segment,
the total-least-squares line of the pieces' endpoints (weighted by piece length), spanning
their extreme projections and oriented as its pieces
(:func:`~sv3dvision.core.segments.span_segments`). Defaults adapt to the image size (see
:func:`default_tolerances`).

Pieces shorter than ``mini_length_px`` are not merged: they are returned apart (index list)
for the distortion step, where many short straight pieces of a curved edge are the evidence.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .segments import segment_lengths, span_segments


def connected_components(n: int, ii: np.ndarray, jj: np.ndarray) -> tuple[int, np.ndarray]:
    """Connected components of the undirected graph on ``n`` nodes with edges ``(ii, jj)``.

    Returns ``(count, labels (n,))``, components numbered in the order of their smallest
    node, as ``scipy.sparse.csgraph.connected_components`` numbers them. Minimum-label
    propagation with pointer jumping (a few passes: merge chains are short), in numpy: the
    pipeline runs on a worker thread of the GUI, where a first, lazy import of scipy.sparse
    was seen to deadlock with the 3-D view's rendering on the main thread.
    """
    lab = np.arange(n)
    ii, jj = np.asarray(ii, np.intp), np.asarray(jj, np.intp)
    while len(ii):
        m = np.minimum(lab[ii], lab[jj])
        new = lab.copy()
        np.minimum.at(new, ii, m)
        np.minimum.at(new, jj, m)
        new = new[new]  # pointer jumping: a label is a node of the same component, not larger
        if np.array_equal(new, lab):
            break
        lab = new
    uniq, comp = np.unique(lab, return_inverse=True)
    return len(uniq), comp.reshape(-1)


@dataclass
class MergeResult:
    """segments : (M, 4) merged segments; groups : list of M index arrays into the input;
    mini : indices of the input pieces kept apart as mini-segments (not in ``segments``)."""

    segments: np.ndarray
    groups: list[np.ndarray]
    mini: np.ndarray


def default_tolerances(width: int, height: int) -> dict[str, float]:
    """Tolerances that scale with the image: ~0.1 % of the diagonal for the orthogonal
    distance (>= 1 px), 2 % for gaps, 1 deg of direction, mini-segments < 1 % of the
    diagonal (>= 8 px)."""
    diag = float(np.hypot(width, height))
    return {
        "angle_tol_deg": 1.0,
        "dist_tol_px": max(1.0, 0.001 * diag),
        "gap_tol_px": max(5.0, 0.02 * diag),
        "mini_length_px": max(8.0, 0.01 * diag),
    }


def merge_collinear(
    segments: np.ndarray,
    *,
    angle_tol_deg: float,
    dist_tol_px: float,
    gap_tol_px: float,
    mini_length_px: float,
) -> MergeResult:
    """Join compatible pairs (see the module docstring) into groups (connected components),
    each fitted by one TLS line. Pair tests are vectorised over all pairs of candidate
    segments (a few thousand at most, after the length filter)."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    L = segment_lengths(segs)
    mini = np.flatnonzero(L < mini_length_px)
    idx = np.flatnonzero(L >= mini_length_px)
    n = len(idx)
    if n == 0:
        return MergeResult(np.zeros((0, 4)), [], mini)
    S = segs[idx]
    Ls = L[idx]
    t = (S[:, 2:4] - S[:, 0:2]) / Ls[:, None]
    nrm = np.column_stack([-t[:, 1], t[:, 0]])
    off = np.sum(nrm * S[:, 0:2], axis=1)  # line i: nrm_i . p = off_i
    # candidate pairs: directions within the tolerance (angle-sorted band, wrapping at pi)
    ang = np.arctan2(t[:, 1], t[:, 0]) % np.pi
    tol = np.radians(angle_tol_deg)
    o = np.argsort(ang)
    a_s = np.concatenate([ang[o], ang[o] + np.pi])
    o2 = np.concatenate([o, o])
    hi = np.searchsorted(a_s, ang[o] + tol, side="right")
    cnt = hi - np.arange(n) - 1
    cnt = np.clip(cnt, 0, n - 1)
    ii = np.repeat(o, cnt)
    start = np.repeat(np.arange(n) + 1, cnt)
    k = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    jj = o2[start + k]
    keep = ii != jj
    ii, jj = ii[keep], jj[keep]
    # orthogonal distance of j's endpoints to i's line, then (for the pairs still close) of
    # i's endpoints to j's line; on 1-D coordinate arrays (gathers of 2-D rows cost 3x)
    nx, ny = nrm[:, 0].copy(), nrm[:, 1].copy()
    x1, y1, x2, y2 = (S[:, c].copy() for c in range(4))

    def dist(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Largest distance of b's endpoints to a's line."""
        na, ma, oa = nx[a], ny[a], off[a]
        d1, d2 = np.abs(na * x1[b] + ma * y1[b] - oa), np.abs(na * x2[b] + ma * y2[b] - oa)
        return np.asarray(np.maximum(d1, d2))

    close = dist(ii, jj) < dist_tol_px
    ii, jj = ii[close], jj[close]
    close = dist(jj, ii) < dist_tol_px
    ii, jj = ii[close], jj[close]
    # gap along i's direction between the two intervals
    s0 = np.sum(t[ii] * (S[jj, 0:2] - S[ii, 0:2]), 1)
    s1 = np.sum(t[ii] * (S[jj, 2:4] - S[ii, 0:2]), 1)
    gap = np.maximum(np.minimum(s0, s1) - Ls[ii], -np.maximum(s0, s1))
    g = gap < gap_tol_px
    ii, jj = ii[g], jj[g]
    ncomp, comp = connected_components(n, ii, jj)
    order = np.argsort(comp, kind="stable")
    bounds = np.flatnonzero(np.diff(comp[order])) + 1
    # one TLS line per component (singletons stay as they are), all components at once
    size = np.bincount(comp, minlength=ncomp)
    out = S[order[np.r_[0, bounds]]].copy()  # each component's first piece
    multi = size[comp] > 1
    if multi.any():
        gid = np.cumsum(size > 1) - 1  # component -> index among the multi-piece ones
        fitted = span_segments(S[multi], gid[comp[multi]], int((size > 1).sum()))
        out[size > 1] = fitted
    members = idx[order]
    cut = [0] + bounds.tolist() + [len(members)]
    groups = [members[a:b] for a, b in zip(cut[:-1], cut[1:])]  # slices: np.split is 10x slower
    return MergeResult(out, groups, mini)
