"""Where to put text labels so they do not cover one another (pure numpy, no Qt).

Everything is in device pixels of the view (x right, y down), so labels keep their screen
size at any zoom: an anchor is the device position of what a label names (a point, the
middle of a measurement, a vanishing point), a size is the label's box ``(w, h)``, and a
rectangle is ``(x0, y0, x1, y1)`` with ``x0 <= x1``, ``y0 <= y1``.

:func:`place_labels` is a greedy placement: labels are placed one after the other (so
earlier ones get the better places); each tries candidate boxes round its anchor -- beside
it to the upper right (the usual place), lower right, upper left, lower left, above,
below, right, left -- first touching the anchor, then further out on rings (those are drawn
with a thin leader line back to the anchor). Each candidate is shifted inside the viewport.
The first candidate that meets no box already placed, no obstacle (the point markers,
so a label never hides a point it could avoid) and not its own anchor is taken; when every
candidate collides, the one that covers the least area is. Cost: the candidates are tested
in order against the boxes near them (a grid of cells), so a label costs a few µs unless
every candidate collides.
:func:`replace_labels` updates a placement when only some anchors moved (a point dragged):
the others keep their boxes.
"""

from __future__ import annotations

import numpy as np

# (dx, dy) of the candidate directions, in order of preference: +1 right / below the
# anchor, -1 left / above, 0 centred on it
DIRECTIONS = ((1, -1), (1, 1), (-1, -1), (-1, 1), (0, -1), (0, 1), (1, 0), (-1, 0))
RINGS_PX = (0.0, 16.0, 36.0, 64.0)  # extra distance of each ring of candidates


def candidate_boxes(
    anchors, sizes, viewport, gap: float = 6.0, rings=RINGS_PX
) -> tuple[np.ndarray, np.ndarray]:
    """Candidate rectangles ``(N, K, 4)`` for labels of ``sizes`` (N, 2) at ``anchors``
    (N, 2), in order of preference, shifted inside ``viewport`` ``(x0, y0, x1, y1)``, and
    the ring index ``(K,)`` of each candidate (0: touching the anchor)."""
    anchors = np.asarray(anchors, float).reshape(-1, 2)
    sizes = np.asarray(sizes, float).reshape(-1, 2)
    ax, ay = anchors[:, :1], anchors[:, 1:]
    w, h = sizes[:, :1], sizes[:, 1:]
    d = np.array(DIRECTIONS, float)
    r = np.repeat(np.asarray(rings, float), len(d))[None, :]
    dx, dy = np.tile(d[:, 0], len(rings))[None, :], np.tile(d[:, 1], len(rings))[None, :]
    off = gap + r
    x0 = np.where(dx > 0, ax + off, np.where(dx < 0, ax - off - w, ax - 0.5 * w))
    y0 = np.where(dy > 0, ay + off, np.where(dy < 0, ay - off - h, ay - 0.5 * h))
    vx0, vy0, vx1, vy1 = (float(v) for v in viewport)
    # inside the viewport (a label wider than it starts at its left edge)
    x0 = np.maximum(np.minimum(x0, vx1 - w), vx0)
    y0 = np.maximum(np.minimum(y0, vy1 - h), vy0)
    boxes = np.stack([x0, y0, x0 + w, y0 + h], axis=-1)
    return boxes, np.repeat(np.arange(len(rings)), len(d))


def overlap_area(boxes: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Total area ``(K,)`` of each of ``boxes`` (K, 4) covered by ``others`` (M, 4)."""
    if not len(others):
        return np.zeros(len(boxes))
    w = np.minimum(boxes[:, None, 2], others[None, :, 2]) - np.maximum(
        boxes[:, None, 0], others[None, :, 0]
    )
    h = np.minimum(boxes[:, None, 3], others[None, :, 3]) - np.maximum(
        boxes[:, None, 1], others[None, :, 1]
    )
    return (np.clip(w, 0.0, None) * np.clip(h, 0.0, None)).sum(axis=1)


def place_labels(
    anchors, sizes, viewport, obstacles=None, gap: float = 6.0, rings=RINGS_PX, pad: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """Boxes for labels ``sizes`` (N, 2) at ``anchors`` (N, 2) inside ``viewport``.

    obstacles : (M, 4) rectangles no label should cover (point markers), or None.
    gap : distance between an anchor and a label beside it. pad : space kept between labels.
    Returns ``(boxes (N, 4), leader (N,) bool)``; ``leader`` marks the labels put away from
    their anchor (draw a line back to it). Labels are placed in the order given.
    """
    anchors = np.asarray(anchors, float).reshape(-1, 2)
    sizes = np.asarray(sizes, float).reshape(-1, 2)
    obstacles = (
        np.zeros((0, 4)) if obstacles is None else np.asarray(obstacles, float).reshape(-1, 4)
    )
    n = len(anchors)
    cands, ring = candidate_boxes(anchors, sizes, viewport, gap, rings)
    grown = cands + np.array([-pad, -pad, pad, pad])
    # a candidate the viewport's edge pushed over its own anchor would hide what it names
    r = max(gap - pad - 1.0, 0.5)
    own = np.hstack([anchors - r, anchors + r])[:, None, :]
    ow = np.minimum(grown[..., 2], own[..., 2]) - np.maximum(grown[..., 0], own[..., 0])
    oh = np.minimum(grown[..., 3], own[..., 3]) - np.maximum(grown[..., 1], own[..., 1])
    own_cost = np.clip(ow, 0.0, None) * np.clip(oh, 0.0, None)  # (N, K)
    boxes = np.zeros((n, 4))
    leader = np.zeros(n, bool)
    taken = np.zeros((len(obstacles) + n, 4))
    taken[: len(obstacles)] = obstacles
    m = len(obstacles)
    grid = _Grid()
    for j, b in enumerate(obstacles.tolist()):
        grid.add(j, b)
    taken_list = obstacles.tolist()
    grown_list, own_free = grown.tolist(), (own_cost <= 0.0).tolist()
    for i in range(n):
        # the first free candidate, tested in plain Python against the boxes near it (most
        # labels find one among their first few); numpy only for the rare crowded label
        k = next(
            (
                k
                for k, g in enumerate(grown_list[i])
                if own_free[i][k] and not grid.hits(g, taken_list)
            ),
            None,
        )
        if k is None:
            k = int(np.argmin(overlap_area(grown[i], taken[:m]) + own_cost[i]))
        boxes[i] = cands[i, k]
        # far from the anchor (an outer ring, or pushed there by the viewport's edge)
        leader[i] = ring[k] > 0 or _distance(anchors[i], boxes[i]) > 2.0 * gap
        taken[m] = boxes[i]
        box = boxes[i].tolist()
        taken_list.append(box)
        grid.add(m, box)
        m += 1
    return boxes, leader


def replace_labels(
    anchors,
    sizes,
    viewport,
    obstacles=None,
    previous=None,
    gap: float = 6.0,
    rings=RINGS_PX,
    pad: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`place_labels` after a change that moved few anchors (a point dragged).

    previous : for each label, ``(box (4,), leader)`` of its last placement when its anchor
    has not moved since, else None. Such a label keeps its place, its box resized to its
    size now on the same side of the anchor (a live value's text grows or shrinks), unless
    it then leaves the viewport or meets an obstacle or a label kept before it; the other
    labels are placed, in order, round the boxes kept (the kept ones do not move for them,
    so labels do not jump about while one point moves). Same returns as place_labels.
    """
    anchors = np.asarray(anchors, float).reshape(-1, 2)
    sizes = np.asarray(sizes, float).reshape(-1, 2)
    obstacles = (
        np.zeros((0, 4)) if obstacles is None else np.asarray(obstacles, float).reshape(-1, 4)
    )
    n = len(anchors)
    previous = [None] * n if previous is None else list(previous)
    boxes = np.zeros((n, 4))
    leader = np.zeros(n, bool)
    vx0, vy0, vx1, vy1 = (float(v) for v in viewport)
    grid = _Grid()
    for j, b in enumerate(obstacles.tolist()):
        grid.add(j, b)
    kept, rest = [], []
    for i in range(n):
        prev = previous[i]
        if prev is None:
            rest.append(i)
            continue
        (x0, y0, x1, y1), lead = prev
        (ax, ay), (w, h) = anchors[i], sizes[i]
        # the side of the anchor the box is on stays (left edge, right edge or centre)
        if x0 >= ax:
            nx0 = x0
        elif x1 <= ax:
            nx0 = x1 - w
        else:
            nx0 = 0.5 * (x0 + x1) - 0.5 * w
        ny0 = y0 if y0 >= ay else (y1 - h if y1 <= ay else 0.5 * (y0 + y1) - 0.5 * h)
        box = [nx0, ny0, nx0 + w, ny0 + h]
        inside = (
            box[0] >= vx0 - 1e-9
            and box[1] >= vy0 - 1e-9
            and box[2] <= vx1 + 1e-9
            and box[3] <= vy1 + 1e-9
        )
        if not inside or grid.hits([box[0] - pad, box[1] - pad, box[2] + pad, box[3] + pad]):
            rest.append(i)
            continue
        boxes[i] = box
        leader[i] = bool(lead)
        grid.add(len(obstacles) + len(kept), box)
        kept.append(i)
    if rest:
        rest.sort()
        fixed = np.vstack([obstacles, boxes[kept].reshape(-1, 4)])
        b, lead = place_labels(anchors[rest], sizes[rest], viewport, fixed, gap, rings, pad)
        boxes[rest] = b
        leader[rest] = lead
    return boxes, leader


class _Grid:
    """Boxes bucketed in horizontal bands of the viewport, to test a candidate against its
    neighbours only (labels are wide and low: bands cut the list the most per test)."""

    BAND = 24.0

    def __init__(self):
        self.bands: dict[int, list] = {}

    def add(self, index: int, box) -> None:
        for g in range(int(box[1] // self.BAND), int(box[3] // self.BAND) + 1):
            self.bands.setdefault(g, []).append(box)

    def hits(self, box, boxes=None) -> bool:
        """Does ``box`` overlap (with a positive area) a box added?"""
        x0, y0, x1, y1 = box
        bands = self.bands
        for g in range(int(y0 // self.BAND), int(y1 // self.BAND) + 1):
            for b in bands.get(g, ()):
                if x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1:
                    return True
        return False


def _distance(p, box) -> float:
    """Distance from point ``p`` to rectangle ``box`` (0 inside)."""
    dx = max(box[0] - p[0], 0.0, p[0] - box[2])
    dy = max(box[1] - p[1], 0.0, p[1] - box[3])
    return float(np.hypot(dx, dy))


def leader_end(p, box) -> tuple[float, float]:
    """The point of ``box`` nearest to ``p`` (where a leader line from ``p`` meets it)."""
    return (float(min(max(p[0], box[0]), box[2])), float(min(max(p[1], box[1]), box[3])))


def polyline_boxes(polylines, half: float = 4.0, step: float = 10.0) -> np.ndarray:
    """Small squares ``(M, 4)`` of half-size ``half`` every ``step`` px along each polyline
    of ``polylines`` (a list of (K, 2) arrays, device px; a closed one repeats its first
    vertex): obstacles that keep a label off a drawn line, not only off its ends."""
    out = []
    for line in polylines:
        pts = np.asarray(line, float).reshape(-1, 2)
        if len(pts) == 1:
            out.append(pts)
        for a, b in zip(pts[:-1], pts[1:]):
            n = max(1, int(np.ceil(np.hypot(*(b - a)) / step)))
            t = np.linspace(0.0, 1.0, n + 1)[:, None]
            out.append(a + t * (b - a))
    if not out:
        return np.zeros((0, 4))
    c = np.vstack(out)
    return np.hstack([c - half, c + half])


def central_box(rect, fraction: float = 1.0 / 3.0) -> tuple[float, float, float, float]:
    """The middle of ``rect`` ``(x0, y0, x1, y1)``: a box of ``fraction`` of its width and
    height about its centre (where the subject of a photo usually is)."""
    x0, y0, x1, y1 = (float(v) for v in rect)
    mx, my = 0.5 * (1.0 - fraction) * (x1 - x0), 0.5 * (1.0 - fraction) * (y1 - y0)
    return (x0 + mx, y0 + my, x1 - mx, y1 - my)
