"""End-to-end benchmark "photo only -> measurements" on the synthetic scenes of ../shared/scenes.

Run by hand (pytest does not collect tests/benchmarks), from the repository root::

    python tests/benchmarks/bench_measure_auto.py                  # all scenes, 20 draws
    python tests/benchmarks/bench_measure_auto.py --draws 50 --only hall_1920 --json out/e2e.json

The forensic case of issue 3: one photo from an unknown camera. Per scene the project is built
as in :mod:`bench_measure` (:mod:`truth_to_project`: the clicked points with their constraints,
the reference distance with σ = 0, the measurements), but WITHOUT vanishing lines and with
k1, k2 unknown (0). The lines are then filled exactly as ``sv3dvision measure`` fills a project
that has none (:func:`sv3dvision.app.document.fill_missing_lines`: ``core.auto.analyze_image``
with the project's camera prior, seed 0, then ``model.autolines.apply_auto_lines``, the code
the GUI's "Auto-extract lines" and ``analyze --project`` use too): the labelled segments,
length weighting, the extracted axes (whose VP covariance the solve caps, see
``core.auto_uncertainty``) and the estimated k1, k2 with their σ. The project is then loaded
through ``sv3dvision.io`` and solved by the model's controller (``bench_measure.measure_project``).

The extraction names the axes by itself. A user clicks "on the X wall" in the program's frame,
so when the program's X, Y, Z are a permutation of the truth's (room_frontal_1920: X and Y
swapped) the lines are relabelled to the truth's axes before the points are solved; this is
printed ("relabel"). Signs do not matter to distances, heights, areas or angles.

Paths, side by side:  ``gt``  = bench_measure's (ground-truth lines, known k1, k2);
``auto`` = the photo alone. For each, per measurement: relative error with exact clicks and
with ``--draws`` seeded draws of σ = ``--noise`` px on every clicked coordinate (the same draws
for both paths), coverage = share of (measurement, draw) whose 95 % interval holds the truth,
and z = (value - truth) / σ (median |z|, share |z| < 1.96). With automatic lines the camera is
the SAME for every draw of a scene (the extraction sees the photo, not the clicks): its error
is one bias per scene shared by all draws, so the pooled coverage is made of 15 cameras, not
15 x draws, and the per-scene coverage is printed too.

Diagnostics (why a σ is too small), all from exact clicks:

* ``cam z`` = (value - truth) / σ_cam, σ_cam the σ reported with the point σ set to ~0
  (only the VPs, k1/k2 and an assumed principal point remain): is the camera term honest?
* ``click`` = std over draws of (value - exact-click value) / sqrt(σ² - σ_cam²): is the
  points' term honest (1 = yes)?
* ``cam σ²`` = median share σ_cam² / σ² of the camera in the reported variance.
* variants of the automatic camera, exact clicks (``--no-variants`` skips them): ``k true``
  (the same automatic lines, the true k1, k2 put in the project, exact: the distortion term),
  ``formal`` (the same lines without the cap on the extracted axes' VP covariance, as if they
  were hand-drawn: what the cap adds; the formal σ can also change the 2-VP/3-VP choice) and
  ``k given`` (a user who enters the lens's true k1, k2 BEFORE "Auto-extract": the extraction
  runs with them, so the lines differ too).

Relative errors are dimensionless; angles compared in degrees, areas in m².
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import resource
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import bench_measure as bm  # noqa: E402  (puts the repository on sys.path)
import truth_to_project as t2p  # noqa: E402

from sv3dvision.app.document import fill_missing_lines  # noqa: E402
from sv3dvision.io.project import check_image, document_from_project, project_from_document  # noqa: E402

# σ of the clicked points for the camera-only σ (0 is refused by the schema; 1e-6 px adds ~0)
CAMERA_ONLY_SIGMA_PX = 1e-6
KINDS = ("distance", "height", "area", "angle")
VARIANTS = ("k true", "formal", "k given")


# ----------------------------------------------------------------------------- automatic lines


def auto_overlay(scene_dir: Path, truth: dict, variant: str = "auto") -> tuple[dict | None, dict]:
    """The project keys ``measure`` fills into this scene's project built without lines.

    variant : "auto" (k1, k2 and the camera unknown) or "k given" (the true k1, k2 in the
        project before the extraction, which then takes them as known).
    Returns (overlay or None if the extraction gave no lines, info for the report). The
    overlay's axes are still the program's own (see :func:`relabel`).
    """
    doc = t2p.scene_to_project(scene_dir).project  # the clicks do not matter to the extraction
    del doc["vanishing_lines"]  # missing axes = "extract automatically"
    if variant != "k given":
        doc["camera"].update(k1=0.0, k2=0.0)
    project, _ = project_from_document(doc, scene_dir)
    image, _ = check_image(project)
    t0 = time.perf_counter()
    filled, problems = fill_missing_lines(project, image)
    info = {
        "filled": filled,
        "seconds": time.perf_counter() - t0,
        "problems": [p.code for p in problems],
        "n_lines": {a: len(v) for a, v in project.vanishing_lines.items()},
        "k1": project.camera.k1,
        "k2": project.camera.k2,
        "k_sigma": project.camera.k_sigma,
    }
    if len(filled) < 2:
        return None, info
    full = document_from_project(project, scene_dir / "bench_measure_auto.json")
    overlay = {k: full[k] for k in ("vanishing_lines", "line_weighting", "camera")}
    overlay["extracted_axes"] = full.get("extracted_axes", [])
    return overlay, info


def same_lines_variant(overlay: dict, truth: dict, variant: str) -> dict:
    """The automatic overlay changed for a diagnostic: "k true" (the true k1, k2, exact) or
    "formal" (no extracted axes: the solve keeps the formal VP covariance)."""
    out = json.loads(json.dumps(overlay))
    if variant == "k true":
        out["camera"].update(
            k1=float(truth["camera"]["k1"]), k2=float(truth["camera"]["k2"]), k_sigma=None
        )
    else:
        out["extracted_axes"] = []
    return out


def axis_permutation(R: np.ndarray, R_true: np.ndarray) -> dict[str, str]:
    """{program axis: truth axis} maximising the sum of |cos| between matched directions.

    R : the solve's rotation (columns = X, Y, Z directions in the camera frame); R_true :
    truth.json's R_world_to_cam (same convention)."""
    C = np.abs(np.asarray(R).T @ np.asarray(R_true))
    best = max(itertools.permutations(range(3)), key=lambda p: sum(C[i, p[i]] for i in range(3)))
    return {"XYZ"[i]: "XYZ"[best[i]] for i in range(3)}


def relabel(overlay: dict, perm: dict[str, str]) -> dict:
    """The overlay with its vanishing lines (and extracted axes) renamed by ``perm``."""
    out = dict(overlay)
    out["vanishing_lines"] = {perm[a]: v for a, v in overlay["vanishing_lines"].items()}
    out["extracted_axes"] = sorted(perm[a] for a in overlay["extracted_axes"])
    return out


def prepare_scene(scene_dir: str, with_variants: bool) -> dict:
    """Per scene: the automatic overlay (relabelled to the truth's axes) and the variants'."""
    scene_dir = Path(scene_dir)
    truth = t2p.load_truth(scene_dir / "truth.json")
    R_true = np.asarray(truth["camera"]["R_world_to_cam"])
    out = {"overlays": {}, "info": {}}
    for variant in ("auto",) + (VARIANTS if with_variants else ()):
        if variant in ("k true", "formal"):
            auto = out["overlays"]["auto"]
            out["overlays"][variant] = auto and same_lines_variant(auto, truth, variant)
            out["info"][variant] = out["info"]["auto"]
            continue
        overlay, info = auto_overlay(scene_dir, truth, variant)
        if overlay is not None:
            trial, _, summ = bm.run_trial(scene_dir, 0.0, None, overlay=overlay)
            if summ.get("camera"):
                p = axis_permutation(summ["camera"]["R"], R_true)
                overlay = relabel(overlay, p)
                info["relabel"] = ", ".join(f"{a}->{b}" for a, b in p.items() if a != b)
            else:
                overlay, info["failed"] = None, trial.error or "; ".join(trial.problems)
        out["overlays"][variant], out["info"][variant] = overlay, info
    return out


# ----------------------------------------------------------------------------- statistics


def z_scores(trials: list[bm.Trial], truth: dict[str, float], mids) -> list[float]:
    """(value - truth) / σ over trials and measurements (inf for a failed value or σ = 0)."""
    out = []
    for t in trials:
        for m in mids:
            v, s = t.values.get(m), t.sigmas.get(m)
            out.append(abs(v - truth[m]) / s if v is not None and s else float("inf"))
    return out


def click_ratio(r: bm.SceneResult, cam: bm.Trial, m: str) -> float:
    """std over draws of (value - exact-click value) / sqrt(σ² - σ_cam²): the points' term."""
    v0, s, sc = r.exact.values.get(m), r.exact.sigmas.get(m), cam.sigmas.get(m)
    d = [t.values[m] - v0 for t in r.noisy if t.values.get(m) is not None]
    if v0 is None or not s or sc is None or len(d) < 2 or s <= sc:
        return float("nan")
    return float(np.std(d, ddof=1) / np.sqrt(s * s - sc * sc))


def figures(runs: list[tuple[bm.SceneResult, bm.Trial, set[str]]], kind: str | None = None) -> dict:
    """Pooled figures over (scene result, camera-only trial, measurements not counted)."""
    ex, nz, zn, zc, ze, cr, vs = [], [], [], [], [], [], []
    n_in = n_cov = 0
    for r, cam, skip in runs:
        mids = [m for m in r.truth if kind is None or r.summary["kinds"].get(m) == kind]
        counted = [m for m in mids if m not in skip]
        ex += [e for m in mids for e in r.rel_errors([r.exact])[m]]
        nz += [e for m in mids for e in r.rel_errors(r.noisy)[m]]
        cov = r.coverage(r.noisy, skip=set(r.truth) - set(counted))
        n_in += sum(a for a, _ in cov.values())
        n_cov += sum(b for _, b in cov.values())
        zn += z_scores(r.noisy, r.truth, counted)
        ze += z_scores([r.exact], r.truth, counted)
        zc += z_scores([cam], r.truth, counted)
        cr += [click_ratio(r, cam, m) for m in counted]
        vs += [
            (cam.sigmas[m] / r.exact.sigmas[m]) ** 2
            for m in counted
            if cam.sigmas.get(m) is not None and r.exact.sigmas.get(m)
        ]

    def med(x):
        return float(np.median(x)) if len(x) else float("nan")

    def share(z):
        return float(np.mean(np.asarray(z) < 1.959964)) if len(z) else float("nan")

    cr = [c for c in cr if np.isfinite(c)]
    return {
        "n": len(ex),
        "exact_median": med(ex),
        "exact_max": max(ex) if ex else float("nan"),
        "noisy_median": med(nz),
        "noisy_p90": float(np.percentile(nz, 90)) if nz else float("nan"),
        "coverage": n_in / n_cov if n_cov else float("nan"),
        "z_median": med(zn),
        "z_share": share(zn),
        "bias_z_median": med(ze),
        "bias_inside": share(ze),
        "cam_z_median": med(zc),
        "cam_inside": share(zc),
        "click_ratio": med(cr),
        "cam_var_share": med(vs),
    }


def camera_errors(summary: dict, truth: dict) -> dict:
    """Errors of the solve's camera against the truth (the axes already matched)."""
    c, t = summary.get("camera"), truth["camera"]
    if not c:
        return {}
    R, Rt = np.asarray(c["R"]), np.asarray(t["R_world_to_cam"])
    cosines = np.clip(np.abs(np.sum(R * Rt, axis=0)), 0.0, 1.0)
    df = c["focal_px"] - t["f_px"]
    return {
        "f_rel": df / t["f_px"],
        "f_z": df / c["focal_px_sigma"] if c.get("focal_px_sigma") else float("inf"),
        "pp_px": float(
            np.hypot(c["principal_point"][0] - t["cx"], c["principal_point"][1] - t["cy"])
        ),
        "vp_deg": float(np.degrees(np.arccos(cosines)).max()),
        "k1": c["k1"],
        "k1_true": t["k1"],
        "k2": c["k2"],
        "k2_true": t["k2"],
        "mode": c["calibration_mode"],
    }


# ----------------------------------------------------------------------------- printing


def pc(x: float, d: int = 2) -> str:
    return "     -" if not np.isfinite(x) else f"{100 * x:5.{d}f}%"


def fz(x: float) -> str:
    return "    -" if not np.isfinite(x) else f"{x:5.2f}" if x < 100 else f"{x:5.0f}"


def print_table(title: str, rows: list[tuple[str, dict, dict | None]]) -> None:
    """rows: (label, auto figures, gt figures or None)."""
    print(f"\n== {title}")
    print(
        f"   {'':22s} {'n':>3s} | {'gt: noisy':>9s} {'cover':>6s} {'|z|':>5s} | {'auto: exact':>11s} "
        f"{'noisy':>6s} {'p90':>6s} {'cover':>6s} {'|z|':>5s} {'bias z':>6s} {'cam z':>5s} "
        f"{'cam in':>6s} {'cam σ²':>6s} {'click':>5s}"
    )
    for label, a, g in rows:
        gt = (
            f"{pc(g['noisy_median']):>9s} {pc(g['coverage'], 1):>6s} {fz(g['z_median'])}"
            if g
            else f"{'-':>9s} {'-':>6s} {'-':>5s}"
        )
        print(
            f"   {label:22s} {a['n']:3d} | {gt} | {pc(a['exact_median']):>11s} {pc(a['noisy_median'])} "
            f"{pc(a['noisy_p90'])} {pc(a['coverage'], 1)} {fz(a['z_median'])} {fz(a['bias_z_median']):>6s} "
            f"{fz(a['cam_z_median'])} {pc(a['cam_inside'], 0):>6s} {pc(a['cam_var_share'], 0):>6s} {fz(a['click_ratio'])}"
        )


def _finite(x):
    """JSON-ready copy: NaN and inf (no figure) become null, tuples lists."""
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite(v) for v in x]
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Columns: noisy = median relative error with noisy clicks, "
        "cover = 95 % interval coverage, |z| = median |value - truth| / σ, "
        "bias z = the same with exact clicks, cam z = with exact clicks "
        "and the camera-only σ, cam in = share of cam z < 1.96, click = "
        "points' spread / their σ (1 = honest).",
    )
    ap.add_argument("--scenes", type=Path, default=bm.SCENES, help="folder of scene folders")
    ap.add_argument("--only", nargs="*", help="scene names to run")
    ap.add_argument("--draws", type=int, default=20, help="noise draws per scene (>= 2)")
    ap.add_argument("--noise", type=float, default=1.0, help="point noise σ, px (> 0)")
    ap.add_argument("--no-gt", action="store_true", help="skip the ground-truth-lines path")
    ap.add_argument("--no-variants", action="store_true", help="skip the diagnostic variants")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes")
    ap.add_argument("--json", type=Path, help="write the figures here")
    a = ap.parse_args(argv)
    if a.draws < 2 or a.noise <= 0:
        ap.error("--draws must be >= 2 and --noise > 0")

    dirs = bm.scene_dirs(a.scenes, a.only)
    if not dirs:
        return 2
    print(
        f"bench_measure_auto: {len(dirs)} scenes from {a.scenes}, {a.draws} draws of {a.noise:g} px "
        f"click noise; auto = lines extracted by `measure`, k1/k2/f/pp unknown; reference exact"
    )
    t_start = time.time()
    pool = ProcessPoolExecutor(a.jobs) if a.jobs > 1 else None
    pmap = pool.map if pool else map
    try:
        prep = dict(
            zip(
                (d.name for d in dirs),
                pmap(prepare_scene, [str(d) for d in dirs], [not a.no_variants] * len(dirs)),
            )
        )
        # (scene, path) -> overlay; "gt" has none. Every job: exact, camera-only, the draws.
        # gt always runs its exact solve: it tells which measurements have σ ≈ 0 (see below)
        paths = ["gt", "auto"] + ([] if a.no_variants else list(VARIANTS))
        keys, jobs = [], []
        for d in dirs:
            base = int.from_bytes(d.name.encode()[:8].ljust(8, b"\0"), "little") % (
                2**31
            )  # as bench_measure
            for path in paths:
                overlay = None if path == "gt" else prep[d.name]["overlays"][path]
                if path != "gt" and overlay is None:
                    continue
                n_draws = a.draws if path == "auto" or (path == "gt" and not a.no_gt) else 0
                keys.append((d.name, path, n_draws))
                jobs += [
                    (str(d), 0.0, None, False, overlay, a.noise),
                    (str(d), 0.0, None, False, overlay, CAMERA_ONLY_SIGMA_PX),
                ]
                jobs += [
                    (str(d), a.noise, base + i, False, overlay, a.noise) for i in range(n_draws)
                ]
        results = list(pmap(bm._trial_job, jobs, chunksize=4) if pool else map(bm._trial_job, jobs))
    finally:
        if pool:
            pool.shutdown()

    runs: dict[tuple[str, str], tuple[bm.SceneResult, bm.Trial]] = {}
    i = 0
    for name, path, n in keys:
        chunk = results[i : i + 2 + n]
        i += 2 + n
        (exact, truth, summary), (cam, _, _) = chunk[0], chunk[1]
        runs[(name, path)] = (
            bm.SceneResult(name, truth, summary, exact, [c[0] for c in chunk[2:]], 0.0),
            cam,
        )
    # the measurements fixed exactly by the constraints and the reference (σ ≈ 0 with ground-truth
    # lines, e.g. the reference itself) are left out of coverage and z on both paths
    skip = {d.name: runs[(d.name, "gt")][0].degenerate() for d in dirs}

    def sel(path, names=None):
        return [
            (runs[(n, path)][0], runs[(n, path)][1], skip[n])
            for n in (names or [d.name for d in dirs])
            if (n, path) in runs
        ]

    # --- per scene: the automatic camera
    print(
        "\n== automatic camera per scene (solve of the exact-click project; errors against truth.json)"
    )
    print(
        f"   {'scene':22s} {'mode':4s} {'relabel':10s} {'lines X/Y/Z':>11s} {'f err':>7s} {'f z':>5s} "
        f"{'pp px':>6s} {'VP°max':>6s} {'k1 est/true':>16s} {'k2 est/true':>15s} {'σk1':>8s} {'extr s':>6s}"
    )
    cams = {}
    for d in dirs:
        info = prep[d.name]["info"]["auto"]
        if (d.name, "auto") not in runs:
            print(f"   {d.name:22s} extraction FAILED: {info.get('failed') or info['problems']}")
            continue
        r, _ = runs[(d.name, "auto")]
        truth = t2p.load_truth(d / "truth.json")
        ce = cams[d.name] = camera_errors(r.summary, truth)
        sk = info["k_sigma"][0] if info["k_sigma"] else float("nan")
        nl = "/".join(str(info["n_lines"].get(ax, 0)) for ax in "XYZ")
        print(
            f"   {d.name:22s} {ce['mode']:4s} {info.get('relabel') or '-':10s} {nl:>11s} {pc(ce['f_rel']):>7s} "
            f"{fz(abs(ce['f_z']))} {ce['pp_px']:6.1f} {ce['vp_deg']:6.3f} {ce['k1']:+7.4f}/{ce['k1_true']:+7.4f} "
            f"{ce['k2']:+6.4f}/{ce['k2_true']:+6.4f} {sk:8.1e} {info['seconds']:6.2f}"
        )

    # --- per scene, per kind, pooled
    rows, out_json = [], {"scenes": {}, "kinds": {}, "variants": {}}
    for d in dirs:
        if (d.name, "auto") not in runs:
            continue
        fa = figures(sel("auto", names=[d.name]))
        fg = None if a.no_gt else figures(sel("gt", names=[d.name]))
        rows.append((d.name, fa, fg))
        out_json["scenes"][d.name] = {
            "auto": fa,
            "gt": fg,
            "camera": cams.get(d.name),
            "extraction": prep[d.name]["info"]["auto"],
        }
    print_table("per scene (auto: one camera per scene, shared by its draws)", rows)
    per_scene_cov = [fa["coverage"] for _, fa, _ in rows]
    rows = []
    for kind in KINDS:
        fa = figures(sel("auto"), kind)
        fg = figures(sel("gt"), kind) if not a.no_gt else None
        rows.append((kind, fa, fg))
        out_json["kinds"][kind] = {"auto": fa, "gt": fg}
    fa, fg = figures(sel("auto")), (figures(sel("gt")) if not a.no_gt else None)
    rows.append(("pooled", fa, fg))
    out_json["pooled"] = {"auto": fa, "gt": fg}
    print_table("per kind and pooled", rows)
    if per_scene_cov:
        print(
            f"   auto coverage per scene: median {pc(float(np.median(per_scene_cov)), 1)}, "
            f"min {pc(min(per_scene_cov), 1)}, scenes below 90 %: "
            f"{sum(c < 0.9 for c in per_scene_cov)} of {len(per_scene_cov)}"
        )

    # --- variants of the automatic camera (exact clicks only)
    if not a.no_variants:
        print(
            "\n== variants of the automatic camera, exact clicks: share of measurements whose "
            "interval holds the truth\n   with the user's σ | with the camera-only σ, median "
            "exact error, largest VP direction error (°)"
        )
        print(f"   {'scene':22s} " + " ".join(f"{v:>27s}" for v in ("auto",) + VARIANTS))
        for d in dirs:
            cells = []
            for v in ("auto",) + VARIANTS:
                if (d.name, v) not in runs:
                    cells.append(f"{'-':>22s}")
                    continue
                f = figures(sel(v, names=[d.name]))
                ce = camera_errors(runs[(d.name, v)][0].summary, t2p.load_truth(d / "truth.json"))
                cells.append(
                    f"{pc(f['bias_inside'], 0):>5s} |{pc(f['cam_inside'], 0):>5s} "
                    f"{pc(f['exact_median'])} {ce.get('vp_deg', float('nan')):5.2f}"
                )
            print(f"   {d.name:22s} " + " ".join(f"{c:>27s}" for c in cells))
        cells = []
        for v in ("auto",) + VARIANTS:
            f = figures(sel(v))
            out_json["variants"][v] = f
            cells.append(
                f"{pc(f['bias_inside'], 0):>5s} |{pc(f['cam_inside'], 0):>5s} {pc(f['exact_median'])}      "
            )
        print(f"   {'pooled':22s} " + " ".join(f"{c:>27s}" for c in cells))
    ru = [resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
    print(
        f"\n   {time.time() - t_start:.0f} s wall, {sum(r.ru_utime + r.ru_stime for r in ru):.0f} s CPU "
        f"({a.jobs} jobs)"
    )
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps(_finite(out_json), indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
