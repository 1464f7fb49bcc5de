"""The report's figures, as PNG bytes (OpenCV drawing, no Qt).

* :func:`overview_png` -- the photo with what the numbers were computed from: the points
  used with their names, the reference distances in their own style (magenta, dashed), the
  measurements (orange, labelled with value and σ), and the vanishing lines that were kept,
  thin and faint in their axis colour (rejected ones are only in the appendix figures).
* :func:`crop_png` -- a zoomed crop round one measurement, large enough to check where each
  point was placed (a thin cross at the exact pixel).
* :func:`direction_png` -- one vanishing direction: all its lines, numbered as in the
  residual table, kept ones in the axis colour and rejected ones in grey.

Labels are placed by the canvas's placer (:func:`sv3dvision.core.label_layout.place_labels`)
with the point markers as obstacles; a label that would still overlap another label or a
point is left out (its name is in the tables), so none overlaps anything.

Coordinates: pixels of the photo as displayed (distorted, origin at the centre of the
top-left pixel, y down), scaled by ``s`` into the figure.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from ..core.label_layout import leader_end, place_labels
from ..model.project import Project
from .presentation import axis_bgr

MEASURE_BGR = (0, 150, 255)  # orange
REFERENCE_BGR = (220, 40, 220)  # magenta
POINT_BGR = (255, 255, 255)
REJECTED_BGR = (150, 150, 150)
FONT = cv2.FONT_HERSHEY_DUPLEX
BGR = tuple[int, int, int]


@dataclass
class Label:
    """A text to place at ``anchor`` (figure pixels), drawn in ``color`` (BGR)."""

    text: str
    anchor: tuple[float, float]
    color: tuple[int, int, int] = (255, 255, 255)


def _png(img: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", img)
    if not ok:  # pragma: no cover - OpenCV encodes any uint8 image
        raise ValueError("the figure could not be encoded")
    return buf.tobytes()


def _scaled(image_bgr: np.ndarray, width: int) -> tuple[np.ndarray, float]:
    """The photo at ``width`` pixels (a small photo enlarged, so that lines and labels are
    as fine on it as on a large one) and the scale."""
    s = width / image_bgr.shape[1]
    if abs(s - 1.0) < 1e-9:
        return image_bgr.copy(), 1.0
    interp = cv2.INTER_AREA if s < 1 else cv2.INTER_CUBIC
    return cv2.resize(image_bgr, None, fx=s, fy=s, interpolation=interp), s


def _to_fig(
    xy: Sequence[float], s: float, origin: Sequence[float] = (0.0, 0.0)
) -> tuple[float, float]:
    """Photo pixel -> figure pixel (pixel centres kept: (x + 0.5) s - 0.5)."""
    return ((xy[0] - origin[0] + 0.5) * s - 0.5, (xy[1] - origin[1] + 0.5) * s - 0.5)


def _ip(p: Sequence[float] | np.ndarray) -> tuple[int, int]:
    return (int(round(p[0])), int(round(p[1])))


def _text_size(text: str, scale: float, thick: int) -> tuple[int, int, int]:
    (w, h), base = cv2.getTextSize(text, FONT, scale, thick)
    return w, h, base


def draw_labels(
    img: np.ndarray, labels: list[Label], obstacles: list[list[float]], scale: float
) -> list[str]:
    """Place and draw ``labels`` on ``img`` (each on a dark box, with a leader line when put
    away from its anchor); returns the texts left out because every place overlapped."""
    if not labels:
        return []
    thick = max(1, int(round(scale * 1.6)))
    pad = max(2, int(round(3 * scale)))
    sizes = []
    for lab in labels:
        w, h, base = _text_size(lab.text, scale, thick)
        sizes.append((w + 2 * pad, h + base + 2 * pad))
    H, W = img.shape[:2]
    obst = np.asarray(obstacles, float).reshape(-1, 4)
    boxes, leader = place_labels(
        [lab.anchor for lab in labels],
        sizes,
        (0, 0, W, H),
        obst,
        gap=6.0 * scale,
        rings=tuple(r * scale for r in (0, 16, 36, 64)),
    )
    kept: list[np.ndarray] = []
    left_out = []
    for lab, box, lead in zip(labels, boxes, leader):
        hits_label = any(_overlap(box, k) for k in kept)
        if hits_label or any(_overlap(box, o) for o in obst):
            left_out.append(lab.text)
            continue
        kept.append(box)
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        if lead:
            end = leader_end(lab.anchor, box)
            cv2.line(img, _ip(lab.anchor), _ip(end), (0, 0, 0), thick + 2, cv2.LINE_AA)
            cv2.line(img, _ip(lab.anchor), _ip(end), lab.color, max(1, thick - 1), cv2.LINE_AA)
        roi = img[max(y0, 0) : max(y1, 0), max(x0, 0) : max(x1, 0)]
        if roi.size:
            roi[:] = (roi.astype(np.float32) * 0.25).astype(np.uint8)  # a dark box, see-through
        _, h, base = _text_size(lab.text, scale, thick)
        cv2.putText(
            img, lab.text, (x0 + pad, y0 + pad + h), FONT, scale, lab.color, thick, cv2.LINE_AA
        )
    return left_out


def _overlap(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray) -> bool:
    return bool(min(a[2], b[2]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[1], b[1]))


def _dashed(
    img: np.ndarray, p0: Sequence[float], q0: Sequence[float], color: BGR, thick: int, dash: float
) -> None:
    p, q = np.asarray(p0, float), np.asarray(q0, float)
    n = max(1, int(np.linalg.norm(q - p) / dash))
    for k in range(0, n, 2):
        a, b = p + (q - p) * k / n, p + (q - p) * min(k + 1, n) / n
        cv2.line(img, _ip(a), _ip(b), color, thick, cv2.LINE_AA)


def measurement_pairs(kind: str, ids: list[str]) -> list[tuple[str, str]]:
    """The segments drawn for a measurement: an area's polygon closed, an angle's two
    segments, otherwise the chain of its points."""
    if kind == "area":
        return [(ids[k], ids[(k + 1) % len(ids)]) for k in range(len(ids))]
    if kind == "angle" and len(ids) == 4:
        return [(ids[0], ids[1]), (ids[2], ids[3])]
    return list(zip(ids[:-1], ids[1:]))


def _faint_line(
    img: np.ndarray, p: Sequence[float], q: Sequence[float], color: BGR, alpha: float, thick: int
) -> None:
    layer = img.copy()
    cv2.line(layer, _ip(p), _ip(q), color, thick, cv2.LINE_AA)
    cv2.addWeighted(layer, alpha, img, 1.0 - alpha, 0.0, dst=img)


def _point_marker(img: np.ndarray, p: Sequence[float], r: int, thick: int) -> list[float]:
    cv2.circle(img, _ip(p), r, (0, 0, 0), thick + 2, cv2.LINE_AA)
    cv2.circle(img, _ip(p), r, POINT_BGR, thick, cv2.LINE_AA)
    return [p[0] - r - thick, p[1] - r - thick, p[0] + r + thick, p[1] + r + thick]


def overview_png(
    image_bgr: np.ndarray,
    project: Project,
    kept: dict[str, np.ndarray],
    measurement_labels: dict[str, str],
    reference_labels: list[str],
    max_width: int = 1600,
) -> tuple[bytes, list[str]]:
    """The photo with the kept vanishing lines (faint), the references, the measurements and
    the points used, labelled. ``kept`` is {axis: (N,) bool} per line of
    ``project.vanishing_lines`` (absent: all kept); ``measurement_labels`` {id: text};
    ``reference_labels`` one text per reference. Returns the PNG and the labels left out."""
    img, s = _scaled(image_bgr, max_width)
    scale = max(0.45, img.shape[1] / 1600 * 0.62)
    thick = max(1, int(round(img.shape[1] / 800)))
    lines = np.zeros_like(img)
    mask = np.zeros(img.shape[:2], np.uint8)
    for axis, segs in project.vanishing_lines.items():
        keep = kept.get(axis)
        for i, (u1, v1, u2, v2) in enumerate(segs):
            if keep is not None and i < len(keep) and not keep[i]:
                continue
            a, b = _ip(_to_fig((u1, v1), s)), _ip(_to_fig((u2, v2), s))
            cv2.line(lines, a, b, axis_bgr(axis), max(1, thick - 1), cv2.LINE_AA)
            cv2.line(mask, a, b, 255, max(1, thick - 1), cv2.LINE_AA)
    alpha = (mask.astype(np.float32) / 255.0 * 0.6)[..., None]  # faint: 60 % at most
    img = np.asarray(img * (1 - alpha) + lines * alpha).astype(np.uint8)
    # a point another photo marks (no position in this one) is not drawn
    pts = {k: _to_fig(p.xy, s) for k, p in project.points.items() if p.xy is not None}
    labels: list[Label] = []
    for m in project.measurements:
        ids = [i for i in m.points if i in pts]
        for p, q in measurement_pairs(m.kind, ids):
            cv2.line(img, _ip(pts[p]), _ip(pts[q]), (0, 0, 0), thick + 4, cv2.LINE_AA)
            cv2.line(img, _ip(pts[p]), _ip(pts[q]), MEASURE_BGR, thick + 2, cv2.LINE_AA)
        if ids:
            c = np.mean([pts[i] for i in ids], axis=0)
            labels.append(Label(measurement_labels.get(m.id, m.id), (c[0], c[1]), MEASURE_BGR))
    for r, text in zip(project.references, reference_labels):
        if all(i in pts for i in r.points):
            ra, rb = pts[r.points[0]], pts[r.points[1]]
            _dashed(img, ra, rb, (0, 0, 0), thick + 4, 10 * thick)
            _dashed(img, ra, rb, REFERENCE_BGR, thick + 2, 10 * thick)
            c = 0.5 * (np.asarray(ra) + np.asarray(rb))
            labels.append(Label(text, (c[0], c[1]), REFERENCE_BGR))
    used = _used_points(project)
    obstacles = [_point_marker(img, pts[k], thick + 3, thick) for k in used if k in pts]
    labels += [Label(k, pts[k], POINT_BGR) for k in used if k in pts]
    left_out = draw_labels(img, labels, obstacles, scale)
    return _png(img), left_out


def _used_points(project: Project) -> list[str]:
    """Points in the order a reader meets them: measurements, references, then the rest."""
    order: list[str] = []
    for m in project.measurements:
        order += [i for i in m.points if i not in order]
    for r in project.references:
        order += [i for i in r.points if i not in order]
    order += [k for k in project.points if k not in order]
    return order


def point_tile(
    image_bgr: np.ndarray,
    project: Project,
    pid: str,
    segments: Sequence[tuple[str, str]],
    half: int = 48,
    zoom: int = 3,
) -> np.ndarray:
    """A ``2 half`` × ``2 half`` pixel window of the photo round point ``pid``, enlarged
    ``zoom`` times (pixels kept square: nearest neighbour, so the placement can be judged
    against the photo's own pixels), the measurement's ``segments`` [(a, b), ...] thin, the
    point a thin cross at its exact position and its name in the corner. Outside the photo
    is black."""
    H, W = image_bgr.shape[:2]
    xy = project.points[pid].xy
    if xy is None:
        raise ValueError(f'point "{pid}" has no position in this photo')
    u, v = xy
    x0, y0 = int(np.floor(u)) - half, int(np.floor(v)) - half
    tile: np.ndarray = np.zeros((2 * half, 2 * half, 3), np.uint8)
    sx0, sy0, sx1, sy1 = max(x0, 0), max(y0, 0), min(x0 + 2 * half, W), min(y0 + 2 * half, H)
    if sx1 > sx0 and sy1 > sy0:
        tile[sy0 - y0 : sy1 - y0, sx0 - x0 : sx1 - x0] = image_bgr[sy0:sy1, sx0:sx1]
    tile = np.asarray(
        cv2.resize(tile, None, fx=zoom, fy=zoom, interpolation=cv2.INTER_NEAREST), np.uint8
    )
    ends = {q for seg in segments for q in seg}
    pts = {k: _to_fig(at, zoom, (x0, y0)) for k in ends if (at := project.points[k].xy) is not None}
    pts[pid] = _to_fig((u, v), zoom, (x0, y0))
    for a, b in segments:
        cv2.line(tile, _ip(pts[a]), _ip(pts[b]), MEASURE_BGR, 1, cv2.LINE_AA)
    x, y = pts[pid]
    r = 3 * zoom
    for c, t in (((0, 0, 0), 3), (POINT_BGR, 1)):
        cv2.line(tile, _ip((x - r, y)), _ip((x - 2, y)), c, t, cv2.LINE_AA)
        cv2.line(tile, _ip((x + 2, y)), _ip((x + r, y)), c, t, cv2.LINE_AA)
        cv2.line(tile, _ip((x, y - r)), _ip((x, y - 2)), c, t, cv2.LINE_AA)
        cv2.line(tile, _ip((x, y + 2)), _ip((x, y + r)), c, t, cv2.LINE_AA)
    w, h, base = _text_size(pid, 0.45, 1)
    tile[: h + base + 6, : w + 8] //= 4
    cv2.putText(tile, pid, (4, h + 3), FONT, 0.45, POINT_BGR, 1, cv2.LINE_AA)
    return tile


def crop_png(
    image_bgr: np.ndarray, project: Project, measurement_id: str, half: int = 48, zoom: int = 3
) -> tuple[bytes, int] | None:
    """A zoomed view of each point of one measurement, side by side (see
    :func:`point_tile`), as PNG with the number of tiles; None when none of its points
    exists. Tiles rather than one crop: the points of a door's height are a photo apart,
    yet each must be checked at the pixel."""
    m = next(x for x in project.measurements if x.id == measurement_id)
    ids = [i for i in m.points if i in project.points]
    if not ids:
        return None
    segs = measurement_pairs(m.kind, ids)
    gap = np.full((2 * half * zoom, 6, 3), 255, np.uint8)
    row: list[np.ndarray] = []
    for pid in dict.fromkeys(ids):  # a point named twice is shown once
        if row:
            row.append(gap)
        row.append(point_tile(image_bgr, project, pid, segs, half, zoom))
    return _png(np.hstack(row)), len(dict.fromkeys(ids))


def direction_png(
    image_bgr: np.ndarray,
    segments: Sequence[Sequence[float]],
    axis: str,
    inliers: Sequence[bool] | np.ndarray | None,
    max_width: int = 1400,
) -> bytes:
    """All lines of one vanishing direction on the photo (greyed): kept lines in the axis
    colour, rejected ones dashed grey, numbered 1..N as in the residual table."""
    img, s = _scaled(image_bgr, max_width)
    grey = cv2.cvtColor(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY), cv2.COLOR_GRAY2BGR)
    img = (grey * 0.6 + 100).astype(np.uint8)
    thick = max(1, int(round(img.shape[1] / 700)))
    labels = []
    for k, (u1, v1, u2, v2) in enumerate(segments):
        p, q = _to_fig((u1, v1), s), _to_fig((u2, v2), s)
        ok = inliers is None or k >= len(inliers) or bool(inliers[k])
        if ok:
            cv2.line(img, _ip(p), _ip(q), axis_bgr(axis), thick + 1, cv2.LINE_AA)
        else:
            _dashed(img, p, q, REJECTED_BGR, thick, 6 * thick)
        mid = 0.5 * (np.asarray(p) + np.asarray(q))
        labels.append(
            Label(f"{axis}{k + 1}", (mid[0], mid[1]), axis_bgr(axis) if ok else REJECTED_BGR)
        )
    draw_labels(img, labels, [], max(0.5, img.shape[1] / 1400 * 0.8))
    return _png(img)


def placeholder_png(text: str) -> bytes:
    """A grey box stating why a figure is missing (the photo cannot be read)."""
    ph = np.full((300, 533, 3), 200, np.uint8)
    cv2.putText(ph, text, (40, 155), FONT, 0.8, (0, 0, 0), 1, cv2.LINE_AA)
    return _png(ph)
