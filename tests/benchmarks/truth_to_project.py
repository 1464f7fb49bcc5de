"""Turn a scenegen ``truth.json`` into an sv3dvision project (issue-2 format), as a user would.

A scene's truth (``../shared/scenes/*/truth.json``, written by ``tools/scenegen``) holds the
named 3-D points with their image positions, the ground-truth segments per axis, one
reference distance and about 24 test measurements. This module builds from it what a user
would give the program:

* vanishing lines: the ground-truth segments of each axis (``segments_gt``), as
  ``[u1, v1, u2, v2]`` in distorted pixels (the image as displayed);
* points: every point of the reference and of the measurements, each with the constraint
  that makes it 3-D, chained to the floor (see :func:`assign_constraints`); measurements
  whose points cannot be chained are left out and counted;
* the reference distance and the measurements asked for;
* the camera's k1, k2 from the truth (known distortion), focal length and principal point
  unknown (``null``), so the solver self-calibrates.

Optionally, seeded Gaussian pixel noise is added to the clicked points (not to the lines).

It is a dev tool for the benchmark (``bench_measure.py``) and the sample maker
(``resources/samples/make_sample.py``); only the standard library and numpy are used.

Usage as a script (prints the project JSON and a summary on stderr)::

    python tests/benchmarks/truth_to_project.py ../shared/scenes/bedroom_1920/truth.json
"""

from __future__ import annotations

import hashlib
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}
# Two world coordinates closer than this (m) are "the same plane"; truth coordinates are
# exact to ~1e-12, plane labels are rounded to 5-6 decimals, so we compare world values.
PLANE_TOL_M = 1e-6
MIN_BORDER_PX = 8.0  # scenegen's own rule for measurement points


@dataclass
class Conversion:
    """The result of a conversion.

    project : the project dict (issue-2 format, schema_version 1).
    truth_values : {measurement id: true value} (m, m², degrees) of the measurements kept.
    units : {measurement id: unit string from the truth}.
    skipped : [(measurement id, reason)] for the measurements left out.
    helpers : names of extra truth points added only to chain others to the floor.
    """

    project: dict
    truth_values: dict[str, float] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    skipped: list[tuple[str, str]] = field(default_factory=list)
    helpers: list[str] = field(default_factory=list)


def load_truth(path: str | Path) -> dict:
    """Read a truth.json file."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def sha256_file(path: str | Path) -> str:
    """Lower-case hex SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


# ----------------------------------------------------------------------------- lines


def segment_xyxy(seg: dict) -> list[float]:
    """[u1, v1, u2, v2] of a ground-truth segment, distorted pixels."""
    (u1, v1), (u2, v2) = seg["distorted_px"]
    return [float(u1), float(v1), float(u2), float(v2)]


def gt_lines(truth: dict, min_length_px: float = 20.0) -> dict[str, list[list[float]]]:
    """All ground-truth segments per axis at least ``min_length_px`` long (distorted px).

    Very short segments carry almost no direction information; users do not draw them.
    """
    out: dict[str, list[list[float]]] = {}
    for axis in ("X", "Y", "Z"):
        segs = truth["segments_gt"].get(axis, [])
        out[axis] = [segment_xyxy(s) for s in segs if s["length_px"] >= min_length_px]
    return out


def long_distinct_lines(
    truth: dict, per_axis: int = 6, min_gap_px: float = 60.0, min_length_px: float = 150.0
) -> dict[str, list[list[float]]]:
    """A few long, well-separated segments per axis: what a user would draw by hand.

    Greedy by length; a segment is kept when its midpoint is at least ``min_gap_px`` from the
    infinite image lines of the segments already kept, so two edges of one thin board do
    not count twice.
    """
    out: dict[str, list[list[float]]] = {}
    for axis in ("X", "Y", "Z"):
        segs = sorted(truth["segments_gt"].get(axis, []), key=lambda s: -s["length_px"])
        kept: list[list[float]] = []
        for s in segs:
            if s["length_px"] < min_length_px or len(kept) >= per_axis:
                break
            xy = segment_xyxy(s)
            mid = np.array([(xy[0] + xy[2]) / 2, (xy[1] + xy[3]) / 2])
            if all(_point_line_distance(mid, k) >= min_gap_px for k in kept):
                kept.append(xy)
        out[axis] = kept
    return out


def _point_line_distance(p: np.ndarray, seg: list[float]) -> float:
    """Distance (px) of image point p from the infinite line through segment seg."""
    a = np.array(seg[:2])
    d = np.array(seg[2:]) - a
    n = np.hypot(*d)
    return float(abs(d[0] * (p[1] - a[1]) - d[1] * (p[0] - a[0])) / n)


# ----------------------------------------------------------------------------- points


def _planes_of(tp: dict) -> set[str]:
    """Axes ("X", "Y", "Z") of the principal planes a truth point physically lies on."""
    return {lab.split("=")[0] for lab in tp.get("planes", []) if lab[:1] in AXIS_INDEX}


def _clickable(tp: dict | None) -> bool:
    """A user can click it: clear, in frame, away from the border, with a pixel position."""
    return (
        tp is not None
        and tp.get("clear")
        and tp.get("in_frame")
        and tp.get("distorted_px") is not None
        and (tp.get("border_margin_px") or 0.0) >= MIN_BORDER_PX
    )


def _same(a: dict, b: dict, axis: str) -> bool:
    i = AXIS_INDEX[axis]
    return abs(a["world"][i] - b["world"][i]) <= PLANE_TOL_M


def _directly_above(top: dict, foot: dict) -> bool:
    return _same(top, foot, "X") and _same(top, foot, "Y") and abs(foot["world"][2]) <= PLANE_TOL_M


def _on_floor(tp: dict) -> bool:
    return abs(tp["world"][2]) <= PLANE_TOL_M


def _plane_options(tp: dict, axis: str, resolved: dict[str, dict], truth_pts: dict):
    """Constraints putting ``tp`` on its plane ``axis`` = const through a chained point, as
    (tier, constraint): tier 0 through a floor point (shortest chain), 1 through any."""
    for q in resolved:
        qp = truth_pts[q]
        if not _same(tp, qp, axis):
            continue
        if axis == "Z":  # any point fixes the height of the plane Z = c
            yield (0 if _on_floor(qp) else 1), {"on": "horizontal", "through": q}
        elif axis in _planes_of(qp):  # q physically on the same wall
            yield (0 if _on_floor(qp) else 1), {"on": axis, "through": q}


def _constraint_for(
    tp: dict,
    planes: set[str],
    main_planes: set[str],
    resolved: dict[str, dict],
    truth_pts: dict,
    height_foot: str | None,
) -> tuple[int, dict] | None:
    """The best constraint for a point given the already chained points, as (rank, dict).

    tp : the truth point; planes : axes of all principal planes it lies on; main_planes :
    axes of the planes of the measurements it belongs to (the user's natural choice);
    height_foot : the foot, if the point is the top of a height measurement.
    Ranks, from the most to the least direct chain to the floor:
      0 on the floor (Z = 0);
      1 top of a height measurement: on the vertical line through its foot;
      2 exactly above a chained floor point: on the vertical line through it;
      3-4 on the plane of its measurement (a table top Z = c: horizontal; a wall X|Y = c:
        that plane) through a chained floor point (3) or any chained point (4);
      5-6 the same with any other principal plane it lies on.
    None when nothing chained yet supports it.
    """
    if _on_floor(tp):
        return 0, {"on": "floor"}
    if height_foot is not None and height_foot in resolved:
        return 1, {"on": "vertical_line", "through": height_foot}
    for q in resolved:
        if _on_floor(truth_pts[q]) and _directly_above(tp, truth_pts[q]):
            return 2, {"on": "vertical_line", "through": q}
    best: tuple[int, dict] | None = None
    for base, axes in ((3, main_planes & planes), (5, planes - main_planes)):
        for axis in sorted(axes, key="ZXY".index):
            for tier, c in _plane_options(tp, axis, resolved, truth_pts):
                if best is None or base + tier < best[0]:
                    best = (base + tier, c)
        if best is not None:
            return best
    return best


def _helper_for(
    tp: dict, planes: set[str], truth_pts: dict, taken: set[str], resolved: dict[str, dict]
) -> tuple[str, dict] | None:
    """A clickable truth point that can be chained now and would let ``tp`` be chained.

    Preference: a floor point directly below ``tp``; a floor point at the foot of its wall;
    any other chainable point on its wall (e.g. a ceiling corner of two walls, chained to
    the floor through the other wall). Returns (name, constraint) or None.
    """
    best: tuple[int, str, dict] | None = None
    for q, qp in truth_pts.items():
        if q in taken or not _clickable(qp):
            continue
        if _on_floor(qp) and _directly_above(tp, qp):
            rank = 0
        elif any(a in planes and a in _planes_of(qp) and _same(tp, qp, a) for a in ("X", "Y")):
            rank = 1 if _on_floor(qp) else 2
        else:
            continue
        if best is not None and rank >= best[0]:
            continue
        c = _constraint_for(qp, _planes_of(qp), set(), resolved, truth_pts, None)
        if c is not None:
            best = (rank, q, c[1])
    return None if best is None else (best[1], best[2])


def assign_constraints(
    truth: dict, names: list[str], height_feet: dict[str, str], extra_planes: dict[str, set[str]]
) -> tuple[dict[str, dict], list[str]]:
    """Give every point in ``names`` a constraint that chains it to the floor.

    names : points wanted, in order of preference (reference first).
    height_feet : {top: foot} from the height measurements.
    extra_planes : {point: axes} of the planes of the measurements it belongs to.
    Greedy: at each step the pending point with the best-ranked constraint (see
    :func:`_constraint_for`) is chained, so floor points and heights come first and every
    'through' refers to a point chained earlier (no cycles by construction).
    Returns ({name: {"on": ..., "through": ...}}, helpers) in chaining order; ``helpers`` are
    extra clickable points of the truth that were added only to chain others. Points that
    cannot be chained are absent from the result.
    """
    truth_pts = truth["points"]
    resolved: dict[str, dict] = {}
    helpers: list[str] = []
    pending = [n for n in dict.fromkeys(names) if _clickable(truth_pts.get(n))]
    while pending:
        best = None
        for n in pending:
            main = extra_planes.get(n, set())
            c = _constraint_for(
                truth_pts[n],
                _planes_of(truth_pts[n]) | main,
                main,
                resolved,
                truth_pts,
                height_feet.get(n),
            )
            if c is not None and (best is None or c[0] < best[0]):
                best = (c[0], n, c[1])
        if best is not None:
            resolved[best[1]] = best[2]
            pending.remove(best[1])
            continue
        # Stuck: add one helper point that unblocks a pending one, then retry.
        taken = set(resolved) | set(pending)
        for n in pending:
            planes = _planes_of(truth_pts[n]) | extra_planes.get(n, set())
            h = _helper_for(truth_pts[n], planes, truth_pts, taken, resolved)
            if h is not None:
                resolved[h[0]] = h[1]
                helpers.append(h[0])
                break
        else:
            break
    return resolved, helpers


def measurement_points(m: dict) -> tuple[str, list[str]]:
    """(kind, point list) of a truth measurement in the project's convention.

    An angle whose two segments share their first point becomes the 3-point form
    [P, Q, R] (angle at Q); otherwise the 4-point form [P1, P2, P3, P4].
    """
    t = m["type"]
    if t == "distance":
        return t, [m["p1"], m["p2"]]
    if t == "height":
        return t, [m["foot"], m["top"]]
    if t == "area":
        return t, list(m["points"])
    if t == "angle":
        (a, b), (c, d) = m["segment1"], m["segment2"]
        if a == c:
            return t, [b, a, d]
        return t, [a, b, c, d]
    raise ValueError(f"unknown measurement type {t!r}")


def _plane_axis(m: dict) -> str | None:
    plane = m.get("plane") or m.get("foot_plane")
    return plane.get("axis") if plane else None


# ----------------------------------------------------------------------------- project


def truth_to_project(
    truth: dict,
    image_path: str,
    image_sha256: str | None = None,
    *,
    lines: dict[str, list[list[float]]] | None = None,
    measurement_ids: list[str] | None = None,
    point_sigma_px: float = 1.0,
    reference_sigma: float = 0.0,
    noise_px: float = 0.0,
    seed: int | None = None,
    noise_exclude: set[str] | frozenset = frozenset(),
    line_weighting: str = "uniform",
) -> Conversion:
    """Build a project dict from a scene truth.

    image_path : as written into the project (relative to the project file, or absolute).
    lines : vanishing lines per axis (default: :func:`gt_lines`).
    measurement_ids : keep only these truth measurements (default: all).
    reference_sigma : σ (m) given to the truth reference distance.
    noise_px, seed : σ (px) of Gaussian noise added to each clicked coordinate, and its seed.
    noise_exclude : points left exact (a diagnostic, e.g. the reference's two points, to
        separate the scale error of a short reference from the rest).
    """
    if lines is None:
        lines = gt_lines(truth)
    ref = truth["reference"]
    wanted = [
        m for m in truth["measurements"] if measurement_ids is None or m["id"] in measurement_ids
    ]

    names = [ref["p1"], ref["p2"]]
    height_feet: dict[str, str] = {}
    extra_planes: dict[str, set[str]] = {}
    for m in wanted:
        kind, pts = measurement_points(m)
        names += pts
        if kind == "height":
            height_feet[pts[1]] = pts[0]
        axis = _plane_axis(m)
        if axis and kind != "height":
            for p in pts:
                extra_planes.setdefault(p, set()).add(axis)
    constraints, helpers = assign_constraints(truth, names, height_feet, extra_planes)

    conv = Conversion(project={}, helpers=helpers)
    if ref["p1"] not in constraints or ref["p2"] not in constraints:
        raise ValueError("the reference points cannot be chained to the floor")
    measurements = []
    for m in wanted:
        kind, pts = measurement_points(m)
        missing = [p for p in pts if p not in constraints]
        if missing:
            conv.skipped.append((m["id"], "not chained to the floor: " + ", ".join(missing)))
            continue
        measurements.append({"id": m["id"], "kind": kind, "points": pts})
        conv.truth_values[m["id"]] = float(m["value"])
        conv.units[m["id"]] = m["unit"]

    used = {ref["p1"], ref["p2"]} | {p for m in measurements for p in m["points"]}
    # Keep every point a kept point depends on (its 'through' chain), in chaining order.
    needed: set[str] = set()
    stack = list(used)
    while stack:
        p = stack.pop()
        if p in needed:
            continue
        needed.add(p)
        thr = constraints[p].get("through")
        stack += [thr] if isinstance(thr, str) else list(thr or [])

    rng = np.random.default_rng(seed)
    points = {}
    for p in constraints:  # insertion order = chaining order: dependencies first
        if p not in needed:
            continue
        xy = np.array(truth["points"][p]["distorted_px"], dtype=float)
        if noise_px > 0:
            dxy = rng.normal(0.0, noise_px, size=2)  # drawn for every point: same stream
            if p not in noise_exclude:
                xy = xy + dxy
        points[p] = {"xy": [float(xy[0]), float(xy[1])], **constraints[p]}

    cam = truth["camera"]
    conv.project = {
        "schema": "sv3dvision.project",
        "schema_version": 1,
        "generator": "tests/benchmarks/truth_to_project.py",
        "image": {
            "path": image_path,
            "sha256": image_sha256,
            "width": int(truth["image"]["width"]),
            "height": int(truth["image"]["height"]),
        },
        "camera": {
            "focal_px": None,
            "principal_point": None,
            "k1": float(cam["k1"]),
            "k2": float(cam["k2"]),
            "mode": "auto",
        },
        "point_sigma_px": float(point_sigma_px),
        "line_weighting": line_weighting,
        "vanishing_lines": {
            a: [list(map(float, s)) for s in lines.get(a, [])] for a in ("X", "Y", "Z")
        },
        "points": points,
        "references": [
            {
                "points": [ref["p1"], ref["p2"]],
                "length": float(ref["value"]),
                "sigma": float(reference_sigma),
            }
        ],
        "measurements": measurements,
    }
    return conv


def scene_to_project(scene_dir: str | Path, **kw) -> Conversion:
    """Convenience: a scene folder (image.jpg + truth.json) to a project with an absolute
    image path and the image's SHA-256."""
    scene_dir = Path(scene_dir).resolve()
    truth = load_truth(scene_dir / "truth.json")
    img = scene_dir / truth["image"].get("jpeg", "image.jpg")
    return truth_to_project(truth, str(img), sha256_file(img), **kw)


def _main(argv: list[str]) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("truth", help="a scene's truth.json (image.jpg beside it)")
    ap.add_argument("--noise", type=float, default=0.0, help="pixel noise σ on the points")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)
    conv = scene_to_project(Path(a.truth).parent, noise_px=a.noise, seed=a.seed)
    json.dump(conv.project, sys.stdout, indent=1)
    print(file=sys.stdout)
    p = conv.project
    print(
        f"{len(p['points'])} points ({len(conv.helpers)} helpers), "
        f"{len(p['measurements'])} measurements, {len(conv.skipped)} skipped, lines "
        + " ".join(f"{k}:{len(v)}" for k, v in p["vanishing_lines"].items()),
        file=sys.stderr,
    )
    for mid, why in conv.skipped:
        print(f"  skipped {mid}: {why}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
