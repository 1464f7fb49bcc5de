"""Benchmark of the `measure` path on the synthetic scenes of ../shared/scenes.

Run by hand (pytest does not collect tests/benchmarks), from the repository root::

    python tests/benchmarks/bench_measure.py                 # all scenes, 50 noise draws
    python tests/benchmarks/bench_measure.py --draws 10 --only bedroom_1920 hall_1920
    python tests/benchmarks/bench_measure.py --json out/bench_measure.json

For every scene it builds a project from the scene's truth.json as a user would
(:mod:`truth_to_project`: ground-truth vanishing lines from ``segments_gt``, the reference
distance with σ = 0, every measurement whose points can be chained to the floor, k1/k2 known),
loads it through ``sv3dvision.io`` and solves it with the ``sv3dvision.model`` controller,
exactly as ``sv3dvision measure`` does, then compares every measurement with the truth:

* exact points: relative error |value - truth| / |truth|;
* noisy points: ``--draws`` seeded draws of Gaussian noise with σ = ``--noise`` px on each
  clicked coordinate (the lines stay exact; the project's point σ is the same ``--noise``),
  relative errors pooled over draws, and the share of draws whose reported 95 % interval
  contains the truth (coverage).

Targets (issue 2): exact median relative error <= 0.1 %; 1 px noise median <= 0.5 %, coverage
90-98 %. Measurements whose reported σ is ~0 (fixed exactly by the constraints and the
reference, e.g. the top width of a door when the reference is its bottom width and the top
corners are on the vertical lines through the bottom ones) are kept in the error statistics
but left out of the coverage, and counted.

Angles are compared in degrees, areas in m²; relative errors are dimensionless.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(REPO))
import truth_to_project as t2p  # noqa: E402

from sv3dvision.io.project import ProjectError, project_from_document  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402

SCENES = REPO.parent / "shared" / "scenes"
# A reported σ below this fraction of the value means "fixed exactly by the constraints".
DEGENERATE_REL_SIGMA = 1e-9


def measure_project(document: dict, base_dir: Path) -> dict:
    """The `measure` JSON of a project document: io parses and validates it, the model's
    controller solves it. Raises ProjectError on a project the loader rejects."""
    project, _ = project_from_document(document, base_dir)
    controller = Controller(project, auto_solve=False)
    solution = controller.solve()
    if solution is None:
        raise ProjectError([str(p) for p in controller.input_problems])
    return solution.as_dict()


@dataclass
class Trial:
    """One solve. ``values``/``inside`` per measurement id; ``error`` when the solve failed."""

    values: dict[str, float | None] = field(default_factory=dict)
    sigmas: dict[str, float | None] = field(default_factory=dict)
    inside: dict[str, bool | None] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)
    error: str | None = None


def run_trial(
    scene_dir: Path,
    noise_px: float,
    seed: int | None,
    exact_reference: bool = False,
    overlay: dict | None = None,
    point_sigma_px: float | None = None,
) -> tuple[Trial, dict, dict]:
    """Convert, solve, compare. Returns (trial, truth values, conversion summary).

    exact_reference : leave the reference's two points without noise (diagnostic).
    overlay : top-level project keys replacing the converted ones (e.g. automatic lines and
        the camera they imply, see bench_measure_auto.py); None keeps the ground-truth lines.
    point_sigma_px : the project's point σ (default: the noise, or 1 px without noise).
    """
    exclude = frozenset()
    if exact_reference:
        ref = t2p.load_truth(scene_dir / "truth.json")["reference"]
        exclude = frozenset((ref["p1"], ref["p2"]))
    conv = t2p.scene_to_project(
        scene_dir,
        noise_px=noise_px,
        seed=seed,
        noise_exclude=exclude,
        point_sigma_px=point_sigma_px
        if point_sigma_px is not None
        else noise_px
        if noise_px > 0
        else 1.0,
    )
    if overlay:
        conv.project.update(json.loads(json.dumps(overlay)))  # a copy: jobs may share it
    trial = Trial()
    summary = {
        "skipped": conv.skipped,
        "helpers": conv.helpers,
        "n_points": len(conv.project["points"]),
        "kinds": {m["id"]: m["kind"] for m in conv.project["measurements"]},
        "n_lines": {a: len(v) for a, v in conv.project["vanishing_lines"].items()},
    }
    try:
        out = measure_project(conv.project, scene_dir)
    except ProjectError as err:
        trial.error = f"project rejected: {err}"
        return trial, conv.truth_values, summary
    trial.problems = [
        f"{p.get('severity', '?')}: {p.get('code', '')} {p.get('message', '')}"
        for p in out.get("problems", [])
    ]
    for m in out["measurements"]:
        truth = conv.truth_values[m["id"]]
        trial.values[m["id"]] = m["value"]
        trial.sigmas[m["id"]] = m["sigma"]
        ci = m["ci95"]
        trial.inside[m["id"]] = None if ci is None else bool(ci[0] <= truth <= ci[1])
    summary["camera"] = out.get("camera") and {
        k: out["camera"][k]
        for k in (
            "focal_px",
            "focal_px_sigma",
            "principal_point",
            "principal_point_sigma",
            "k1",
            "k2",
            "R",
            "calibration_mode",
        )
    }
    return trial, conv.truth_values, summary


def _trial_job(args):
    """run_trial of a picklable tuple (scene_dir, noise, seed, exact_reference[, overlay,
    point_sigma_px])."""
    scene_dir, *rest = args
    return run_trial(Path(scene_dir), *rest)


@dataclass
class SceneResult:
    name: str
    truth: dict[str, float]
    summary: dict
    exact: Trial
    noisy: list[Trial]
    seconds: float

    def rel_errors(self, trials: list[Trial]) -> dict[str, list[float]]:
        """Relative errors per measurement over the trials (a failed value counts as inf)."""
        out: dict[str, list[float]] = {mid: [] for mid in self.truth}
        for t in trials:
            for mid, tv in self.truth.items():
                v = t.values.get(mid)
                out[mid].append(float("inf") if v is None else abs(v - tv) / abs(tv))
        return out

    def degenerate(self) -> set[str]:
        """Measurements the exact solve reports with σ ~ 0 (fixed by the constraints)."""
        return {
            mid
            for mid, s in self.exact.sigmas.items()
            if s is not None
            and self.exact.values.get(mid)
            and s <= DEGENERATE_REL_SIGMA * abs(self.exact.values[mid])
        }

    def coverage(
        self, trials: list[Trial], skip: set[str] | None = None
    ) -> dict[str, tuple[int, int]]:
        """(inside, counted) per measurement; σ ~ 0 measurements (or ``skip``) are not counted."""
        skip = self.degenerate() if skip is None else skip
        out = {}
        for mid in self.truth:
            if mid in skip:
                continue
            flags = [t.inside.get(mid) for t in trials]
            out[mid] = (sum(1 for f in flags if f), len(flags))
        return out


def pct(x: float) -> str:
    return "   inf" if not np.isfinite(x) else f"{100 * x:6.3f}%"


def run_scene(
    scene_dir: Path,
    draws: int,
    noise: float,
    pool: ProcessPoolExecutor | None,
    exact_reference: bool = False,
) -> SceneResult:
    t0 = time.time()
    # Seeds: a fixed base per scene name, so one scene's draws do not depend on the others.
    base = int.from_bytes(scene_dir.name.encode()[:8].ljust(8, b"\0"), "little") % (2**31)
    jobs = [(str(scene_dir), 0.0, None, False)] + [
        (str(scene_dir), noise, base + i, exact_reference) for i in range(draws)
    ]
    results = list(pool.map(_trial_job, jobs)) if pool else [_trial_job(j) for j in jobs]
    exact, truth, summary = results[0]
    return SceneResult(
        scene_dir.name, truth, summary, exact, [r[0] for r in results[1:]], time.time() - t0
    )


def report_scene(r: SceneResult, noise: float, verbose: bool) -> dict:
    ex = r.rel_errors([r.exact])
    nz = r.rel_errors(r.noisy)
    cov = r.coverage(r.noisy)
    ex_all = [e for v in ex.values() for e in v]
    nz_all = [e for v in nz.values() for e in v]
    n_in = sum(a for a, _ in cov.values())
    n_cov = sum(b for _, b in cov.values())
    s = r.summary
    cam = s.get("camera") or {}
    print(
        f"\n== {r.name}: {len(r.truth)} measurements, {len(s['skipped'])} skipped, "
        f"{s['n_points']} points ({len(s['helpers'])} helpers), lines "
        + " ".join(f"{a}:{n}" for a, n in s["n_lines"].items())
        + f", mode {cam.get('calibration_mode')}, {r.seconds:.0f} s"
    )
    if r.exact.error:
        print(f"   exact solve FAILED: {r.exact.error}")
    for p in r.exact.problems:
        print(f"   problem: {p}")
    print(
        f"   exact: median {pct(np.median(ex_all)) if ex_all else '-'}  max {pct(max(ex_all)) if ex_all else '-'}"
    )
    if r.noisy:
        print(
            f"   {noise:g} px noise, {len(r.noisy)} draws: median {pct(np.median(nz_all))}  "
            f"p90 {pct(np.percentile(nz_all, 90))}  coverage {100 * n_in / max(n_cov, 1):5.1f}% "
            f"({n_in}/{n_cov}; {len(r.degenerate())} with σ≈0 not counted)"
        )
    print(
        f"   {'id':5s} {'kind':10s} {'truth':>10s} {'exact err':>9s} {'σ':>9s} "
        f"{'noisy med':>9s} {'spread':>9s} {'cover':>6s}"
    )
    kinds = r.summary["kinds"]
    for mid, tv in r.truth.items():
        e = ex[mid][0]
        sig = r.exact.sigmas.get(mid)
        vals = [t.values.get(mid) for t in r.noisy if t.values.get(mid) is not None]
        spread = float(np.std(vals, ddof=1)) if len(vals) > 1 else float("nan")
        c = cov.get(mid)
        ctext = "  σ≈0" if c is None else f"{100 * c[0] / max(c[1], 1):5.0f}%"
        miss = (
            e > 1e-3
            or (r.noisy and np.median(nz[mid]) > 5e-3)
            or (c and c[1] and not 0.8 <= c[0] / c[1])
        )
        if verbose or miss:
            print(
                f"   {mid:5s} {kinds.get(mid, ''):10s} {tv:10.4f} {pct(e)} "
                f"{(f'{sig:9.2e}' if sig is not None else '     None')} "
                f"{pct(np.median(nz[mid])) if r.noisy else '      -'} "
                f"{spread:9.2e} {ctext}" + ("   <-- miss" if miss else "")
            )
    for mid, why in s["skipped"]:
        print(f"   skipped {mid}: {why}")
    return {
        "scene": r.name,
        "exact_rel_errors": {k: v[0] for k, v in ex.items()},
        "noisy_median_rel_errors": {k: float(np.median(v)) for k, v in nz.items()}
        if r.noisy
        else {},
        "coverage": {k: list(v) for k, v in cov.items()},
        "skipped": s["skipped"],
        "problems": r.exact.problems,
        "error": r.exact.error,
        "seconds": r.seconds,
    }


def scene_dirs(scenes: Path, only=None) -> list[Path]:
    """The scene folders (with a truth.json) under ``scenes``, sorted, those named in ``only``
    when given; says so on stderr when there are none."""
    dirs = sorted(p for p in scenes.iterdir() if (p / "truth.json").is_file())
    if only:
        dirs = [d for d in dirs if d.name in only]
    if not dirs:
        print(f"no scenes in {scenes}", file=sys.stderr)
    return dirs


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", type=Path, default=SCENES, help="folder of scene folders")
    ap.add_argument("--only", nargs="*", help="scene names to run")
    ap.add_argument("--draws", type=int, default=50, help="noise draws per scene (0: exact only)")
    ap.add_argument("--noise", type=float, default=1.0, help="point noise σ, px")
    ap.add_argument(
        "--exact-reference",
        action="store_true",
        help="diagnostic: no noise on the reference's two points (shows how much "
        "of the noisy error is the scale error of a short reference)",
    )
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--json", type=Path, help="write the per-scene results here")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every measurement")
    a = ap.parse_args(argv)

    dirs = scene_dirs(a.scenes, a.only)
    if not dirs:
        return 2
    print(
        f"bench_measure: {len(dirs)} scenes from {a.scenes}, {a.draws} draws of {a.noise:g} px "
        f"point noise{' (reference points exact)' if a.exact_reference else ''}, "
        f"ground-truth lines, reference length exact (σ = 0)"
    )
    results, rows = [], []
    pool = ProcessPoolExecutor(a.jobs) if a.jobs > 1 else None
    try:
        for d in dirs:
            r = run_scene(d, a.draws, a.noise, pool, a.exact_reference)
            results.append(r)
            rows.append(report_scene(r, a.noise, a.verbose))
            sys.stdout.flush()
    finally:
        if pool:
            pool.shutdown()

    ex_all = [e for r in results for v in r.rel_errors([r.exact]).values() for e in v]
    print("\n== overall")
    n_meas = sum(len(r.truth) for r in results)
    n_skip = sum(len(r.summary["skipped"]) for r in results)
    n_fail = sum(1 for r in results if r.exact.error)
    print(
        f"   {len(results)} scenes, {n_meas} measurements compared, {n_skip} skipped "
        f"(points not chainable to the floor), {n_fail} scenes failed"
    )
    print(
        f"   exact points:  median rel. error {pct(np.median(ex_all))}   "
        f"p90 {pct(np.percentile(ex_all, 90))}   max {pct(max(ex_all))}   (target <= 0.100%)"
    )
    overall = {"exact_median": float(np.median(ex_all))}
    if a.draws:
        nz_all = [e for r in results for v in r.rel_errors(r.noisy).values() for e in v]
        covs = [c for r in results for c in r.coverage(r.noisy).values()]
        n_in, n_cov = sum(c[0] for c in covs), sum(c[1] for c in covs)
        n_deg = sum(len(r.degenerate()) for r in results)
        print(
            f"   {a.noise:g} px noise:    median rel. error {pct(np.median(nz_all))}   "
            f"p90 {pct(np.percentile(nz_all, 90))}   (target <= 0.500%)"
        )
        print(
            f"   coverage of the 95 % intervals: {100 * n_in / max(n_cov, 1):.1f}% "
            f"({n_in}/{n_cov}; {n_deg} measurements with σ≈0 not counted)   (target 90-98%)"
        )
        overall.update(noisy_median=float(np.median(nz_all)), coverage=n_in / max(n_cov, 1))
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(json.dumps({"overall": overall, "scenes": rows}, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
