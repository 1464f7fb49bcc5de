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
The joined segment is the total-least-squares line of the pieces' endpoints (weighted by
piece length), spanning their extreme projections. Defaults adapt to the image size (see
:func:`default_tolerances`).

Pieces shorter than ``mini_length_px`` are not merged: they are returned apart (index list)
for the distortion step, where many short straight pieces of a curved edge are the evidence.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .segments import segment_lengths


@dataclass
class MergeResult:
    """segments : (M, 4) merged segments; groups : list of M index arrays into the input;
    mini : indices of the input pieces kept apart as mini-segments (not in ``segments``)."""

    segments: np.ndarray
    groups: list
    mini: np.ndarray


def default_tolerances(width: int, height: int) -> dict:
    """Tolerances that scale with the image: ~0.1 % of the diagonal for the orthogonal
    distance (>= 1 px), 2 % for gaps, 1 deg of direction, mini-segments < 1 % of the
    diagonal (>= 8 px)."""
    diag = float(np.hypot(width, height))
    return {"angle_tol_deg": 1.0, "dist_tol_px": max(1.0, 0.001 * diag),
            "gap_tol_px": max(5.0, 0.02 * diag), "mini_length_px": max(8.0, 0.01 * diag)}


def merge_collinear(segments: np.ndarray, *, angle_tol_deg: float, dist_tol_px: float,
                    gap_tol_px: float, mini_length_px: float) -> MergeResult:
    """Greedy merging, longest segment first; see the module docstring."""
    segs = np.asarray(segments, float).reshape(-1, 4)
    L = segment_lengths(segs)
    mini = np.flatnonzero(L < mini_length_px)
    idx = np.flatnonzero(L >= mini_length_px)
    idx = idx[np.argsort(-L[idx])]
    ang = np.arctan2(segs[:, 3] - segs[:, 1], segs[:, 2] - segs[:, 0]) % np.pi
    tol = np.radians(angle_tol_deg)
    used = np.zeros(len(segs), bool)
    out, groups = [], []
    for i in idx:
        if used[i]:
            continue
        group = [i]
        used[i] = True
        cur = segs[i].copy()
        changed = True
        while changed:
            changed = False
            c_ang = np.arctan2(cur[3] - cur[1], cur[2] - cur[0]) % np.pi
            cand = idx[~used[idx]]
            if len(cand) == 0:
                break
            da = np.abs(ang[cand] - c_ang)
            da = np.minimum(da, np.pi - da)
            cand = cand[da < tol]
            if len(cand) == 0:
                break
            t = np.array([cur[2] - cur[0], cur[3] - cur[1]])
            Lc = np.linalg.norm(t)
            t = t / Lc
            nrm = np.array([-t[1], t[0]])
            a1 = (segs[cand, 0:2] - cur[0:2]) @ nrm
            a2 = (segs[cand, 2:4] - cur[0:2]) @ nrm
            s1 = (segs[cand, 0:2] - cur[0:2]) @ t
            s2 = (segs[cand, 2:4] - cur[0:2]) @ t
            lo, hi = np.minimum(s1, s2), np.maximum(s1, s2)
            gap = np.maximum(lo - Lc, -hi)
            ok = (np.abs(a1) < dist_tol_px) & (np.abs(a2) < dist_tol_px) & (gap < gap_tol_px)
            if np.any(ok):
                for j in cand[ok]:
                    # symmetric test: the current line's endpoints near the piece's line
                    tj = segs[j, 2:4] - segs[j, 0:2]
                    nj = np.array([-tj[1], tj[0]]) / np.linalg.norm(tj)
                    if abs((cur[0:2] - segs[j, 0:2]) @ nj) > dist_tol_px * max(1.0, Lc / L[j]) or \
                       abs((cur[2:4] - segs[j, 0:2]) @ nj) > dist_tol_px * max(1.0, Lc / L[j]):
                        continue
                    group.append(j)
                    used[j] = True
                    changed = True
                if changed:
                    cur = _fit(segs[group], L[group])
        out.append(cur)
        groups.append(np.array(group))
    merged = np.array(out) if out else np.zeros((0, 4))
    return MergeResult(merged, groups, mini)


def _fit(pieces: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """TLS line through the pieces' endpoints (weights = piece length), extreme extent."""
    P = np.vstack([pieces[:, 0:2], pieces[:, 2:4]])
    w = np.concatenate([lengths, lengths])
    c = np.average(P, axis=0, weights=w)
    Q = P - c
    C = (Q * w[:, None]).T @ Q
    _, V = np.linalg.eigh(C)
    d = V[:, 1]
    s = Q @ d
    return np.concatenate([c + s.min() * d, c + s.max() * d])
