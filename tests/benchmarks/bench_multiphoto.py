"""Benchmark of several photos of one scene in one adjustment (issue 19); prints figures.

Scenes: rooms of ``../shared/tools/scenegen`` (its presets, several seeds). The scene is laid
out once from the preset's camera (photo 0); further viewpoints of the *same* scene (same
description, seed and objects) are computed by scenegen's own geometry (its ray caster:
visibility, occlusion, clear points, ground-truth segments), from other corners of the room,
with other focal lengths, principal points and radial distortion. Nothing is rendered: the
marks are the true distorted pixels plus seeded Gaussian noise (σ = 1 px, the stated
``point_sigma_px``), the lines the ground-truth segments with 0.5 px noise on each endpoint
(the stated ``line_sigma_px``), the reference length its truth plus its stated σ of 1 mm.
A point is marked in a photo only where it is clear (visible, unambiguous) and 8 px from the
border, so a photo does not see what its corner of the room hides; a point scenegen places
on the face towards each camera (``person_feet``, ``person_head``) is another 3-D point in
another view, and is marked in photo 0 only (marked in every view, data snooping flags it).
Photo 0's project is made by ``truth_to_project.py`` (constraints chained to the floor,
the reference, the measurements); every photo's k1, k2 are given (known lens), focal
length and principal point are self-calibrated per photo.

Figures:

* coverage: the share of measurements whose 95 % interval holds the truth (target 93-97 %),
  over 2 and 3 photos, and the single-photo coverage of photo 0 for comparison;
* σ ratio: a point's σ (root of the trace of its covariance) in the adjustment over its σ
  from photo 0 alone, by the number k of photos marking it (about 1/sqrt(k) expected);
* occluded: floor points hidden or out of frame in photo 0 and marked in another photo, a
  distance from the reference's first point to each: coverage and median error;
* timing: 2 photos of 3008 x 2000 px with 50 shared points (target <= 2 s).

Usage: ``python tests/benchmarks/bench_multiphoto.py [--seeds N] [-v]``
"""

from __future__ import annotations

import argparse
import copy
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
SCENEGEN = ROOT.parent.parent / "shared" / "tools" / "scenegen"
if not SCENEGEN.exists():
    SCENEGEN = Path("/work/shared/tools/scenegen")
sys.path.insert(0, str(SCENEGEN))

import scenegen as sg  # noqa: E402

from sv3dvision.app.multiphoto import solve_multiphoto  # noqa: E402
from sv3dvision.core.measurements import measure  # noqa: E402
from sv3dvision.core.solve import solve_scene  # noqa: E402
from sv3dvision.io.project import project_from_document  # noqa: E402
from sv3dvision.model.photos import photo_project  # noqa: E402
from sv3dvision.model.project import scene_inputs  # noqa: E402
from tests.benchmarks.truth_to_project import gt_lines, truth_to_project  # noqa: E402

PRESETS = ("room_favorable_3008", "livingroom_3008", "hall_1920", "office_1280")
MIN_MARGIN = 8.0
LINE_NOISE_PX = 0.5


def other_views(cfg: dict, n: int, rng) -> list[dict]:
    """Camera blocks for ``n`` further viewpoints: other corners of the room looking at its
    centre, other focal lengths, principal points and distortion."""
    room = cfg["room"]
    W, D = room["W"], room["D"]
    corners = [(0.85 * W, 0.15 * D), (0.85 * W, 0.85 * D), (0.15 * W, 0.85 * D)]
    out = []
    for i in range(n):
        x, y = corners[(i + int(rng.integers(3))) % 3]
        x, y = x + rng.uniform(-0.1, 0.1) * W, y + rng.uniform(-0.1, 0.1) * D
        yaw = np.degrees(np.arctan2(0.5 * D - y, 0.5 * W - x)) + rng.uniform(-8, 8)
        out.append(
            {
                "C": [float(x), float(y), float(rng.uniform(1.3, 1.8))],
                "yaw_deg": float(yaw),
                "pitch_deg": float(rng.uniform(12, 24)),
                "roll_deg": float(rng.uniform(-2, 2)),
                "hfov_deg": float(rng.uniform(58, 80)),
                "pp_offset": [float(rng.uniform(-0.01, 0.01)), float(rng.uniform(-0.01, 0.01))],
                "k1": float(rng.uniform(-0.08, 0.03)),
                "k2": 0.0,
            }
        )
    return out


def truth_of(cfg: dict, cam_block: dict | None = None) -> dict:
    """scenegen's truth (points, segments, reference, measurements, camera) of the scene
    ``cfg`` (objects fixed) seen by ``cam_block`` (default: the config's camera)."""
    c = copy.deepcopy(cfg)
    if cam_block is not None:
        c["camera"] = cam_block
    cam = sg.make_camera(c)
    sc = sg.build_scene(c, cam)
    rc = sg.RayCaster(sc, cam)
    pts = sg.compute_points(sc, cam, rc)
    ref = sg.select_reference(sc, pts)
    meas = sg.select_measurements(sc, pts, exclude=[(ref["p1"], ref["p2"])] if ref else [])
    segs = sg.compute_segments(sc, cam, rc)
    return {
        "points": pts,
        "reference": ref,
        "measurements": meas,
        "segments_gt": segs,
        "image": {"width": cam.width, "height": cam.height},
        "camera": {"k1": cam.k1, "k2": cam.k2, "f_px": cam.f},
    }


def clickable(tp: dict | None) -> bool:
    return bool(
        tp
        and tp["clear"]
        and tp["distorted_px"] is not None
        and (tp["border_margin_px"] or 0) >= MIN_MARGIN
    )


def noisy_lines(truth: dict, rng) -> dict:
    return {
        a: [list(np.asarray(s) + rng.normal(0, 0.5, 4)) for s in segs]
        for a, segs in gt_lines(truth, 40.0).items()
    }


def build(preset: str, seed: int, n_photos: int, rng):
    """The project document of one scene seen by ``n_photos`` photos, and the truth."""
    cfg, _, _ = sg.resolve_config(sg.PRESETS[preset], seed)
    t0 = truth_of(cfg)
    if t0["reference"] is None:
        return None
    conv = truth_to_project(
        t0,
        "photo0.jpg",
        lines=noisy_lines(t0, rng),
        noise_px=1.0,
        seed=int(rng.integers(1 << 30)),
        reference_sigma=0.001,
    )
    doc = conv.project
    doc["schema_version"] = 3
    doc["line_sigma_px"] = LINE_NOISE_PX  # the σ stated is the noise simulated
    ref = doc["references"][0]  # the tape's own error, as stated by its σ
    ref["length"] = float(ref["length"] + rng.normal(0.0, ref["sigma"]))
    truths = [t0] + [truth_of(cfg, cb) for cb in other_views(cfg, n_photos - 1, rng)]
    world = {n: np.array(p["world"]) for n, p in t0["points"].items()}
    # floor points photo 0 does not show, marked in another photo: the occluded test
    occluded = []
    for name, tp in truths[1]["points"].items():
        if (
            name in doc["points"]
            or clickable(t0["points"].get(name))
            or not clickable(tp)
            or abs(tp["world"][2]) > 1e-9
            or tp["layer"] != 0
        ):
            continue
        occluded.append(name)
    occluded = occluded[:: max(1, len(occluded) // 5)][:5]
    for name in occluded:
        doc["points"][name] = {"xy": None, "on": "floor"}
        world[name] = np.array(truths[1]["points"][name]["world"])
    p1 = doc["references"][0]["points"][0]
    extra = [{"id": f"occl_{n}", "kind": "distance", "points": [p1, n]} for n in occluded]
    doc["measurements"] += extra
    photos = []
    for k, tk in enumerate(truths[1:], start=1):
        marks = {}
        for name in doc["points"]:
            tp = tk["points"].get(name)
            # scenegen names some points after the face towards the camera (person_feet,
            # person_head): another viewpoint's point of that name is another point
            if clickable(tp) and np.allclose(tp["world"], world[name], atol=1e-9):
                marks[name] = [
                    float(x) for x in np.asarray(tp["distorted_px"]) + rng.normal(0, 1.0, 2)
                ]
        photos.append(
            {
                "image": {
                    "path": f"photo{k}.jpg",
                    "sha256": None,
                    "width": tk["image"]["width"],
                    "height": tk["image"]["height"],
                },
                "camera": {
                    "focal_px": None,
                    "principal_point": None,
                    "k1": tk["camera"]["k1"],
                    "k2": tk["camera"]["k2"],
                    "k_sigma": None,
                    "mode": "auto",
                },
                "point_sigma_px": 1.0,
                "line_weighting": "uniform",
                "line_sigma_px": LINE_NOISE_PX,
                "vanishing_lines": noisy_lines(tk, rng),
                "marks": marks,
            }
        )
    # photo 0 marks only the points it shows clearly
    for name, p in doc["points"].items():
        if p["xy"] is not None and not clickable(t0["points"].get(name)):
            p["xy"] = None
    # a point marked nowhere is dropped with what uses it
    marked = {n for n, p in doc["points"].items() if p["xy"] is not None}
    for ph in photos:
        marked |= set(ph["marks"])
    doc["photos"] = photos
    changed = True
    while changed:
        changed = False
        for n in list(doc["points"]):
            th = doc["points"][n].get("through")
            th = [] if th is None else [th] if isinstance(th, str) else th
            if n not in marked or any(t not in doc["points"] for t in th):
                del doc["points"][n]
                changed = True
    names = set(doc["points"])
    doc["measurements"] = [m for m in doc["measurements"] if set(m["points"]) <= names]
    if not set(doc["references"][0]["points"]) <= names:
        return None
    truth_vals = {
        m["id"]: measure(m["kind"], [world[q] for q in m["points"]]) for m in doc["measurements"]
    }
    return doc, truth_vals, occluded


def inside(m, truth: float) -> bool:
    lo, hi = m.ci95
    return lo <= truth <= hi


def run_case(preset, seed, n_photos, rng, stats, verbose):
    built = build(preset, seed, n_photos, rng)
    if built is None:
        return
    doc, truth_vals, occluded = built
    project, _ = project_from_document(doc, Path("/tmp"))
    sol = solve_multiphoto(project)
    key = f"{n_photos} photos"
    if not sol.ok:
        stats.setdefault("failed", []).append(
            (preset, seed, n_photos, [p.code for p in sol.problems][:3])
        )
        return
    one = solve_scene(scene_inputs(photo_project(project, 0)))
    for m in sol.measurements:
        if m.value is None or m.sigma is None:
            continue
        t = truth_vals[m.id]
        occl = m.id.startswith("occl_")
        stats.setdefault(key, []).append(inside(m, t))
        if occl:
            stats.setdefault("occluded", []).append(inside(m, t))
            stats.setdefault("occluded_err", []).append(abs(m.value - t) / t)
        stats.setdefault(f"{key} rel_err", []).append(abs(m.value - t) / max(abs(t), 1e-9))
    for m in one.measurements:
        if m.value is not None and m.sigma is not None and m.ci95 is not None:
            stats.setdefault(f"one photo ({key})", []).append(inside(m, truth_vals[m.id]))
    for name, r in sol.points.items():
        p1 = one.points.get(name)
        if p1 is None or p1.cov is None or r.cov is None:
            continue
        s1 = np.sqrt(max(np.trace(p1.cov), 0.0))
        sk = np.sqrt(max(np.trace(r.cov), 0.0))
        if s1 > 1e-6 and name != doc["references"][0]["points"][0]:
            stats.setdefault(f"ratio k={len(sol.marked_in[name])}", []).append(sk / s1)
    stats.setdefault("sigma0", []).append(sol.sigma0)
    stats.setdefault("blunders", []).append(len(sol.blunders))
    if verbose:
        cov = np.mean([inside(m, truth_vals[m.id]) for m in sol.measurements if m.ci95])
        print(
            f"  {preset} seed {seed} {key}: {len(sol.measurements)} measurements, "
            f"coverage {100 * cov:.0f} %, sigma0 {sol.sigma0:.2f}, occluded {len(occluded)}, "
            f"blunders {len(sol.blunders)}"
        )


def floor_marks(cfg: dict, cam_blocks: list[dict], n: int, rng) -> dict[str, list]:
    """``n`` floor points every camera sees unoccluded, 20 px inside its frame: name ->
    [world, distorted px per camera] (scenegen's projection and ray caster)."""
    views = []
    for cb in cam_blocks:
        c = copy.deepcopy(cfg)
        c["camera"] = cb
        cam = sg.make_camera(c)
        views.append((cam, sg.RayCaster(sg.build_scene(c, cam), cam)))
    out: dict[str, list] = {}
    W, D = cfg["room"]["W"], cfg["room"]["D"]
    for _ in range(200 * n):
        if len(out) == n:
            break
        X = np.array([[rng.uniform(0.2, W - 0.2), rng.uniform(0.2, D - 0.2), 0.0]])
        px = []
        for cam, rc in views:
            pr = cam.project(X)
            d = pr["dist"][0]
            if not (
                pr["in_frame"][0] and 20 < d[0] < cam.width - 20 and 20 < d[1] < cam.height - 20
            ):
                break
            if rc.occluded(X, [0])[0]:
                break
            px.append([float(d[0]), float(d[1])])
        else:
            out[f"f{len(out):02d}"] = [X[0], px]
    return out


def timing(rng) -> tuple[float, float, int, int]:
    """Seconds for 2 photos of 3008 x 2000 px with 50 shared floor points (1 px marks, one
    reference between two of them, 48 distances), measured after a warm-up solve."""
    cfg, _, _ = sg.resolve_config(sg.PRESETS["room_favorable_3008"], 101)
    t0 = truth_of(cfg)
    cb = other_views(cfg, 1, np.random.default_rng(3))[0]
    cb = dict(cb, hfov_deg=70.0)
    t1 = truth_of(cfg, cb)
    pts = floor_marks(cfg, [cfg["camera"], cb], 50, rng)
    names = list(pts)
    a, b = names[0], names[1]
    doc = {
        "schema": "sv3dvision.project",
        "schema_version": 3,
        "image": {"path": "a.jpg", "sha256": None, "width": 3008, "height": 2000},
        "camera": {"k1": 0.0, "k2": 0.0},
        "vanishing_lines": noisy_lines(t0, rng),
        "points": {
            n: {"xy": list(np.asarray(p[1][0]) + rng.normal(0, 1, 2)), "on": "floor"}
            for n, p in pts.items()
        },
        "references": [
            {
                "points": [a, b],
                "length": float(np.linalg.norm(pts[a][0] - pts[b][0])),
                "sigma": 0.001,
            }
        ],
        "measurements": [
            {"id": f"d{i}", "kind": "distance", "points": [names[i], names[i + 1]]}
            for i in range(1, len(names) - 1)
        ],
        "photos": [
            {
                "image": {
                    "path": "b.jpg",
                    "sha256": None,
                    "width": t1["image"]["width"],
                    "height": t1["image"]["height"],
                },
                "camera": {"k1": cb["k1"], "k2": 0.0},
                "vanishing_lines": noisy_lines(t1, rng),
                "marks": {
                    n: list(np.asarray(p[1][1]) + rng.normal(0, 1, 2)) for n, p in pts.items()
                },
            }
        ],
    }
    project, _ = project_from_document(doc, Path("/tmp"))
    solve_multiphoto(project)  # warm-up (imports)
    t, c = time.perf_counter(), time.process_time()
    sol = solve_multiphoto(project)
    dt, cpu = time.perf_counter() - t, time.process_time() - c
    assert sol is not None and sol.ok, None if sol is None else sol.problems
    lines = sum(len(v) for v in doc["vanishing_lines"].values())
    return dt, cpu, len(names), lines


def pct(x) -> str:
    return f"{100 * np.mean(x):.1f} % (n={len(x)})" if len(x) else "-"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=3, help="seeds per preset (default 3)")
    ap.add_argument("-v", "--verbose", action="store_true")
    ap.add_argument("--timing-only", action="store_true", help="only the timing case")
    args = ap.parse_args(argv)
    if args.timing_only:
        dt, cpu, n, lines = timing(np.random.default_rng(2026))
        print(
            f"timing: 2 photos of 3008 px, {n} shared points ({lines} lines in photo 0): "
            f"{dt:.2f} s wall, {cpu:.2f} s CPU (load {os.getloadavg()[0]:.1f})"
        )
        return 0
    rng = np.random.default_rng(2026)
    stats: dict = {}
    for preset in PRESETS:
        for seed in range(args.seeds):
            for n in (2, 3):
                run_case(preset, 1000 + seed, n, rng, stats, args.verbose)
    print("bench_multiphoto (issue 19): scenegen rooms, 1 px marks, 0.5 px lines, k1 known")
    for n in (2, 3):
        key = f"{n} photos"
        print(
            f"  {key}: measurements inside their 95 % interval {pct(stats.get(key, []))}; "
            f"median relative error {100 * np.median(stats.get(key + ' rel_err', [np.nan])):.2f} %"
            f"; photo 0 alone {pct(stats.get(f'one photo ({key})', []))}"
        )
    for k in (1, 2, 3):
        r = stats.get(f"ratio k={k}", [])
        if r:
            print(
                f"  point sigma, adjustment / photo 0 alone, marked in {k} photo(s): median "
                f"{np.median(r):.3f} (1/sqrt(k) = {1 / np.sqrt(k):.3f}), n={len(r)}"
            )
    oc = stats.get("occluded", [])
    print(
        f"  points hidden in photo 0, measured from another: inside {pct(oc)}, median error "
        f"{100 * np.median(stats.get('occluded_err', [np.nan])):.2f} %"
    )
    print(
        f"  sigma0 median {np.median(stats.get('sigma0', [np.nan])):.2f}; blunders flagged "
        f"{sum(stats.get('blunders', []))} (none planted); failed cases "
        f"{len(stats.get('failed', []))} {stats.get('failed', [])[:3]}"
    )
    dt, cpu, n, lines = timing(rng)
    print(
        f"  timing: 2 photos of 3008 px, {n} shared points ({lines} lines in photo 0): "
        f"{dt:.2f} s wall, {cpu:.2f} s CPU (target <= 2 s; load {os.getloadavg()[0]:.1f})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
