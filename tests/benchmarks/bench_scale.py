"""How the solve's time grows with the size of the scene (issue 12, "A solve that scales").

Run by hand (pytest does not collect tests/benchmarks), from the repository root::

    python tests/benchmarks/bench_scale.py            # sweeps and the two headline cases
    python tests/benchmarks/bench_scale.py --quick    # smaller sweeps, no headline cases
    python tests/benchmarks/bench_scale.py --only points references
    python tests/benchmarks/bench_scale.py --scale 4 --only points references area

Every scene is synthetic (:mod:`tests.core.synthetic`'s camera, 1600 x 1200 px, exact
vanishing lines with 0.5 px noise, 8 lines per axis, one 0.9 m reference) and is solved by
``core.solve.solve_scene``, the whole of ``measure`` but the file I/O. Four sweeps, each
doubling one size with the rest fixed:

* ``points``      N floor points, with N distances between consecutive points;
* ``references``  N references (N pairs of floor points, each with a 1 % σ);
* ``area``        one area measurement of an N-gon of floor points;
* ``lines``       N lines on the X axis (segments of the floor's X lines).

For each it prints the time of every size (best of ``--repeat`` runs) and the exponent b of
the least-squares fit ``t = a N^b`` over the sizes (target: b <= 1.1). Then the headline
cases: 1,000 points with 1,000 measurements (target <= 2 s) and 100,000 lines on one axis
(target <= 3 s). Timings are noisy on a shared machine: compare runs made together.

``--only limit`` measures what sets ``model.validate.MAX_POINTS``: the ``points`` scene at
2,000 to 40,000 points, each solved once in a fresh process, with its wall and CPU time and
the process's peak memory (``ru_maxrss``, including the interpreter and libraries, about
0.1 GB before the solve).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from sv3dvision.core.measurements import N_POINTS  # noqa: E402
from sv3dvision.core.scene import MeasurementSpec, PointSpec, ReferenceSpec, SceneInputs  # noqa: E402
from sv3dvision.core.solve import solve_scene  # noqa: E402
from tests.core.synthetic import default_camera, make_lines  # noqa: E402

CAM = default_camera()
SWEEPS = {
    "points": [25, 50, 100, 200, 400],
    "references": [25, 50, 100, 200, 400],
    "area": [25, 50, 100, 200, 400],
    "lines": [2000, 4000, 8000, 16000, 32000],
}
QUICK = {k: v[:4] for k, v in SWEEPS.items()}


def floor_grid(n: int, rng) -> np.ndarray:
    """``n`` world points (n, 3) on the visible floor (Z = 0), in the room of synthetic.py."""
    X = np.column_stack([rng.uniform(1.5, 4.8, n), rng.uniform(1.2, 3.8, n), np.zeros(n)])
    return X


def base_scene(n_lines_x: int = 8) -> SceneInputs:
    lines = make_lines(CAM, 8, np.random.default_rng(12345), 0.5)
    if n_lines_x != 8:
        lines["X"] = x_lines(n_lines_x, np.random.default_rng(5))
    return SceneInputs(CAM.width, CAM.height, lines=lines, line_sigma_px=1.0)


def x_lines(n: int, rng) -> np.ndarray:
    """``n`` segments (n, 4) of floor lines along X, distorted px, 0.5 px endpoint noise."""
    P = np.column_stack([rng.uniform(1.5, 3.0, n), rng.uniform(1.2, 3.8, n), np.zeros(n)])
    Q = P + np.column_stack([rng.uniform(0.8, 1.8, n), np.zeros(n), np.zeros(n)])
    uv = np.column_stack([CAM.project(P), CAM.project(Q)])
    return uv + rng.normal(0.0, 0.5, uv.shape)


def add_floor_points(inp: SceneInputs, X: np.ndarray, prefix: str, rng) -> list[str]:
    uv = CAM.project(X) + rng.normal(0.0, 0.5, (len(X), 2))
    ids = [f"{prefix}{i}" for i in range(len(X))]
    for pid, (u, v) in zip(ids, uv):
        inp.points[pid] = PointSpec(pid, (float(u), float(v)), on="floor")
    return ids


def scene(kind: str, n: int) -> SceneInputs:
    rng = np.random.default_rng(n)
    inp = base_scene(n if kind == "lines" else 8)
    ref = add_floor_points(inp, np.array([[2.0, 3.0, 0.0], [2.9, 3.0, 0.0]]), "ref", rng)
    if kind != "references":
        inp.references.append(ReferenceSpec((ref[0], ref[1]), 0.9, 0.005))
    if kind == "points":
        ids = add_floor_points(inp, floor_grid(n, rng), "p", rng)
        inp.measurements = [
            MeasurementSpec(f"d{i}", "distance", [ids[i], ids[(i + 1) % n]]) for i in range(n)
        ]
    elif kind == "references":
        X = floor_grid(2 * n, rng)
        ids = add_floor_points(inp, X, "r", rng)
        for i in range(n):
            a, b = X[2 * i], X[2 * i + 1]
            d = float(np.linalg.norm(b - a))
            inp.references.append(ReferenceSpec((ids[2 * i], ids[2 * i + 1]), d, 0.01 * d))
        inp.measurements = [MeasurementSpec("d", "distance", [ids[0], ids[-1]])]
    elif kind == "area":
        t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
        X = np.column_stack([3.0 + 1.2 * np.cos(t), 2.5 + 1.0 * np.sin(t), np.zeros(n)])
        ids = add_floor_points(inp, X, "v", rng)
        inp.measurements = [MeasurementSpec("area", "area", ids)]
    elif kind == "lines":
        inp.points.update({})
        inp.measurements = [MeasurementSpec("d", "distance", ref)]
    return inp


def time_solve(inp: SceneInputs, repeat: int) -> tuple[float, float]:
    """(wall, CPU) seconds of the best of ``repeat`` solves (CPU time is the steadier
    figure on a loaded machine: the solve is single-threaded)."""
    best = (float("inf"), float("inf"))
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        sol = solve_scene(inp)
        best = min(best, (time.perf_counter() - t0, time.process_time() - c0))
        if not sol.ok:
            raise SystemExit(f"the benchmark scene did not solve: {sol.problems[:2]}")
    return best


def fitted_exponent(sizes, times) -> float:
    """b of the least-squares fit ``log t = log a + b log N``."""
    return float(np.polyfit(np.log(sizes), np.log(times), 1)[0])


LIMIT_SIZES = [2_000, 5_000, 10_000, 20_000, 40_000]


def solve_in_child(n: int) -> None:
    """Solve the ``points`` scene of ``n`` points and print ``wall cpu peak_MB``."""
    import resource

    inp = scene("points", n)
    t0, c0 = time.perf_counter(), time.process_time()
    sol = solve_scene(inp)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if not sol.ok:
        raise SystemExit(f"the benchmark scene did not solve: {sol.problems[:2]}")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # kB on Linux
    print(f"{wall:.3f} {cpu:.3f} {peak:.0f}")


def limit_sweep() -> None:
    import subprocess

    print(f"{'points':>7} {'wall s':>9} {'CPU s':>9} {'peak MB':>9}")
    for n in LIMIT_SIZES:
        r = subprocess.run(
            [sys.executable, __file__, "--solve-child", str(n)], capture_output=True, text=True
        )
        if r.returncode != 0:
            print(f"{n:>7} failed: {r.stderr.strip()[-200:]}")
            continue
        wall, cpu, peak = r.stdout.split()
        print(f"{n:>7} {float(wall):>9.2f} {float(cpu):>9.2f} {float(peak):>9.0f}", flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller sweeps, no headline cases")
    ap.add_argument(
        "--only",
        nargs="*",
        default=None,
        help="sweeps to run (points references area lines headline), or limit alone",
    )
    ap.add_argument("--repeat", type=int, default=3, help="runs per size (best is kept)")
    ap.add_argument(
        "--scale",
        type=int,
        default=1,
        help="multiply the sweeps' sizes (a fit away from the fixed cost of a solve)",
    )
    ap.add_argument("--solve-child", type=int, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.solve_child is not None:
        solve_in_child(args.solve_child)
        return 0
    if args.only == ["limit"]:
        limit_sweep()
        return 0
    sweeps = {k: [n * args.scale for n in v] for k, v in (QUICK if args.quick else SWEEPS).items()}
    # an area has at most max(N_POINTS["area"]) vertices (the solve refuses more)
    sweeps["area"] = sorted({min(n, max(N_POINTS["area"])) for n in sweeps["area"]})
    only = set(args.only) if args.only else set(sweeps) | {"headline"}
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"{'sweep':<11} {'N':>7} {'wall s':>9} {'CPU s':>9}")
    for kind, sizes in sweeps.items():
        if kind not in only:
            continue
        times = []
        for n in sizes:
            times.append(time_solve(scene(kind, n), args.repeat))
            print(f"{kind:<11} {n:>7} {times[-1][0]:>9.4f} {times[-1][1]:>9.4f}", flush=True)
        wall, cpu = (fitted_exponent(sizes, [t[i] for t in times]) for i in (0, 1))
        print(f"{kind:<11} exponent b = {wall:.2f} wall, {cpu:.2f} CPU (target <= 1.1)\n")
    if "headline" in only and not args.quick:
        t = time_solve(scene("points", 1000), 1)
        print(
            f"1,000 points with 1,000 measurements: {t[0]:.2f} s wall, {t[1]:.2f} s CPU "
            "(target <= 2 s)"
        )
        t = time_solve(scene("lines", 100_000), 1)
        print(f"100,000 lines on one axis: {t[0]:.2f} s wall, {t[1]:.2f} s CPU (target <= 3 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
