"""Benchmark on real photos with exact metric truth: the chessboards of ../shared/data/chessboard.

Run by hand (pytest does not collect tests/benchmarks), from the repository root::

    python tests/benchmarks/bench_chessboard.py                # both halves, every case
    python tests/benchmarks/bench_chessboard.py --noise 1 --draws 10
    python tests/benchmarks/bench_chessboard.py --verbose      # photo by photo

Truth. The board has 9 x 6 inner corners of 25 mm squares, so every distance, area and angle
between corners is known exactly. The camera is the calibration from all 13 photos
(:mod:`sv3dvision.core.chessboard`: OpenCV's corners and calibrateCamera, the program's model:
square pixels, k1, k2), f = 541.1 px, k1 = -0.28.

Each photo becomes a project as an operator would build it by hand: the photo is turned by a
multiple of 90 degrees so that the board is seen as a floor (the camera above it; the turn is
chosen from the calibration's pose, as an operator chooses it by eye), the board's 6 rows and
9 columns are the X and Y vanishing lines (two-point lines through the end corners), the
corners are floor points (clicked where OpenCV found them, ``--noise`` px more noise if
asked, 1 px σ stated), the 8 squares of the first row are the reference (0.2 m, σ 0) and
11 measurements have known truth: 7 runs of squares, 2 diagonals, the board's area, 2 right
angles. The cases:

* ``given``: k1, k2 of the calibration given (exact), f and the principal point from the lines;
* ``lens0``: the lens left out (k1 = k2 = 0, no σ), what an operator who does not know it
  gets from ``measure`` and the window: the lens measured on the photo, with σ and a warning
  (``model.lens.PhotoLensSolver``: the photo's own segments along the drawn lines and the
  drawn lines' concurrence), propagated;
* ``lens0_exact``: k1 = k2 = 0 taken as exact, what ``measure`` did before (for comparison);
* ``loo``: the project names the camera profile of a calibration from the *other* photos
  (leave-one-out; ``camera.profile``: K, k1, k2 and their covariance);
* ``analyze``: the photo alone through the automatic analysis (`sv3dvision analyze`): f and
  its 95 % interval against the calibration's f.

Figures: median relative error of the distances, share of all measurements (distances, area,
angles) whose 95 % interval holds the truth, and for ``analyze`` the median focal error and
the share of photos whose f interval holds the calibration's f. The photos are split into two
fixed halves, ``dev`` (tune on it) and ``test`` (report it; nothing is tuned on it); both
are printed. Targets (issue 16): ``given`` distance error <= 0.3 % and 93-97 % inside;
``lens0`` 93-97 % inside; ``analyze`` focal error <= 5 % and 90-97 % inside; ``loo`` distance
error <= 0.25 % and 93-97 % inside.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO))
from sv3dvision.app.analysis import AnalyzeOptions, analyze_document  # noqa: E402
from sv3dvision.app.document import open_photo  # noqa: E402
from sv3dvision.core.chessboard import CalibrationEstimate, calibrate_from_views, find_chessboard  # noqa: E402
from sv3dvision.io.camera_profile import profile_from_estimate, profile_ref, turned_profile  # noqa: E402
from sv3dvision.io.migrations import CURRENT_VERSION  # noqa: E402
from sv3dvision.io.project import (  # noqa: E402
    ProjectError,
    profile_ref_document,  # noqa: E402
    project_from_document,
)
from sv3dvision.model.controller import Controller  # noqa: E402
from sv3dvision.model.lens import PhotoLensSolver  # noqa: E402

# beside the repository (../shared) or beside the worktrees' folder (../../shared)
DATA = next(
    (
        d
        for d in (
            REPO.parent / "shared" / "data" / "chessboard",
            REPO.parents[1] / "shared" / "data" / "chessboard",
        )
        if d.is_dir()
    ),
    REPO.parent / "shared" / "data" / "chessboard",
)
PATTERN = (9, 6)
SQUARE_M = 0.025
# Two fixed halves (every other photo in name order): tune on dev, report test.
HALVES = {
    "dev": ["right01", "right03", "right05", "right07", "right09", "right12", "right14"],
    "test": ["right02", "right04", "right06", "right08", "right11", "right13"],
}
CASES = ("given", "lens0", "lens0_exact", "loo")
BOARD = {"kind": "chessboard", "inner_corners": list(PATTERN), "square_m": SQUARE_M}


def corner(i: int, j: int) -> str:
    return f"c{i}_{j}"


# (id, kind, points as (column, row) corners, truth)
def _runs():
    c, r = PATTERN[0] - 1, PATTERN[1] - 1  # 8 and 5 squares
    s = SQUARE_M
    diag = float(np.hypot(c * s, r * s))
    return [
        ("row_last", "distance", [(0, r), (c, r)], c * s),
        ("row_mid", "distance", [(0, 2), (c, 2)], c * s),
        ("row_short", "distance", [(2, 1), (6, 1)], 4 * s),
        ("col_first", "distance", [(0, 0), (0, r)], r * s),
        ("col_mid", "distance", [(4, 0), (4, r)], r * s),
        ("col_last", "distance", [(c, 0), (c, r)], r * s),
        ("col_short", "distance", [(6, 1), (6, 4)], 3 * s),
        ("diag_main", "distance", [(0, 0), (c, r)], diag),
        ("diag_anti", "distance", [(c, 0), (0, r)], diag),
        ("area", "area", [(0, 0), (c, 0), (c, r), (0, r)], c * s * r * s),
        ("angle_00", "angle", [(c, 0), (0, 0), (0, r)], 90.0),
        ("angle_cr", "angle", [(0, r), (c, r), (c, 0)], 90.0),
    ]


MEASUREMENTS = _runs()
REFERENCE = ((0, 0), (PATTERN[0] - 1, 0), (PATTERN[0] - 1) * SQUARE_M)


# --- the photos, turned so that the board is a floor ---------------------------------------


def turn_points(xy: np.ndarray, k: int, width: int, height: int) -> np.ndarray:
    """Pixel positions (N, 2) of an image ``width`` x ``height`` after ``np.rot90(image, k)``
    (k quarter turns counter-clockwise)."""
    u, v = np.asarray(xy, float).T
    w, h = width, height
    for _ in range(k % 4):
        u, v = v, w - 1 - u
        w, h = h, w
    return np.stack([u, v], axis=1)


def board_up_turn(rvec: np.ndarray, tvec: np.ndarray) -> int:
    """The quarter turns that make the board's normal, on the camera's side, point up in the
    photo (camera frame y < 0 is up), so the solver sees the board as a floor under the
    camera."""
    R, _ = cv2.Rodrigues(np.asarray(rvec, float))
    n = R[:, 2] * np.sign(R[:, 2] @ -np.asarray(tvec, float))
    d = np.array([n[0], n[1]])
    ups = []
    for _ in range(4):
        ups.append(d[1] / max(np.hypot(*d), 1e-12))
        d = np.array([d[1], -d[0]])  # a direction after one turn (see turn_points)
    return int(np.argmin(ups))


@dataclass
class Photo:
    name: str
    gray: np.ndarray
    corners: np.ndarray  # (54, 2) row-major, original pixels
    width: int
    height: int


def load_photos(folder: Path) -> list[Photo]:
    photos = []
    for path in sorted(folder.glob("*.jpg")):
        gray = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
        view = find_chessboard(gray, PATTERN)
        if view is None:
            print(f"  {path.name}: board not found, left out")
            continue
        photos.append(Photo(path.stem, gray, view.corners, view.width, view.height))
    return photos


def calibrate(photos: list[Photo]) -> CalibrationEstimate:
    from sv3dvision.core.chessboard import BoardView

    return calibrate_from_views(
        [BoardView(p.corners, p.width, p.height) for p in photos], PATTERN, SQUARE_M
    )


# --- projects -------------------------------------------------------------------------------


def project_document(
    photo: Photo, turn: int, camera: dict, noise_px: float, rng: np.random.Generator | None
) -> dict:
    """A hand-built project of ``photo`` turned by ``turn`` quarter turns."""
    cols, rows = PATTERN
    w, h = (photo.width, photo.height) if turn % 2 == 0 else (photo.height, photo.width)
    xy = turn_points(photo.corners, turn, photo.width, photo.height)
    grid = xy.reshape(rows, cols, 2)
    clicked = grid + (rng.normal(0.0, noise_px, grid.shape) if noise_px > 0 else 0.0)
    lines = {
        "X": [list(map(float, (*clicked[j, 0], *clicked[j, -1]))) for j in range(rows)],
        "Y": [list(map(float, (*clicked[0, i], *clicked[-1, i]))) for i in range(cols)],
    }
    used = {REFERENCE[0], REFERENCE[1]} | {q for m in MEASUREMENTS for q in m[2]}
    points = {
        corner(i, j): {"xy": [float(clicked[j, i, 0]), float(clicked[j, i, 1])], "on": "floor"}
        for i, j in sorted(used)
    }
    return {
        "schema": "sv3dvision.project",
        "schema_version": CURRENT_VERSION,
        "generator": "tests/benchmarks/bench_chessboard.py",
        "image": {"path": f"{photo.name}_turned{turn}.png", "width": w, "height": h},
        "camera": camera,
        "point_sigma_px": 1.0,
        "line_weighting": "uniform",
        "line_sigma_px": 1.0,
        "vanishing_lines": lines,
        "points": points,
        "references": [
            {
                "points": [corner(*REFERENCE[0]), corner(*REFERENCE[1])],
                "length": REFERENCE[2],
                "sigma": 0.0,
            }
        ],
        "measurements": [
            {"id": mid, "kind": kind, "points": [corner(*q) for q in pts]}
            for mid, kind, pts, _ in MEASUREMENTS
        ],
    }


def camera_of_case(case: str, cal: CalibrationEstimate, turn: int, photo: Photo) -> dict:
    """The project's ``camera`` block for a case; ``cal`` is the calibration the case may
    use (all photos for ``given``, the other photos for ``loo``)."""
    if case == "lens0":
        return {"k1": 0.0, "k2": 0.0, "mode": "auto"}
    if case == "lens0_exact":
        return {"k1": 0.0, "k2": 0.0, "k_sigma": [0.0, 0.0], "mode": "auto"}
    if case == "given":
        return {"k1": cal.k1, "k2": cal.k2, "mode": "auto"}
    if case == "loo":  # the project names the profile of the other photos, turned with it
        profile = turned_profile(
            profile_from_estimate(cal, photo.width, photo.height, BOARD, []), turn
        )
        block = profile_ref_document(
            profile_ref(profile, f"loo_{photo.name}.json", "0" * 64), REPO / "project.json"
        )
        return {"k1": 0.0, "k2": 0.0, "mode": "auto", "profile": block}
    raise ValueError(case)


def solve(document: dict, gray: np.ndarray | None = None) -> tuple[dict, str | None]:
    """The solution's dict of ``document`` as ``measure`` computes it (a project that states
    no lens is solved with the lens of the photo ``gray``: ``model.lens.PhotoLensSolver``),
    and the lens warning."""
    project, _ = project_from_document(json.loads(json.dumps(document)), REPO)
    controller = Controller(project, auto_solve=False, solver=PhotoLensSolver(lambda: gray))
    solution = controller.solve()
    if solution is None:
        raise ProjectError([str(p) for p in controller.input_problems])
    out = solution.as_dict()
    lens = [p["message"] for p in out["problems"] if p["code"].startswith("lens_")]
    return out, lens[0] if lens else None


@dataclass
class CaseResult:
    """One solve of one photo: per measurement (value, σ, inside) and its warnings."""

    photo: str
    values: dict[str, tuple[float | None, float | None, bool | None]] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    focal: float | None = None
    error: str | None = None
    lens: str | None = None  # lens0: the lens warning

    def rel_errors(self, kinds=("distance",)) -> list[float]:
        out = []
        for mid, kind, _, truth in MEASUREMENTS:
            if kind in kinds:
                v = self.values.get(mid, (None,))[0]
                out.append(float("inf") if v is None else abs(v - truth) / abs(truth))
        return out

    def inside(self) -> list[bool]:
        return [bool(self.values.get(mid, (None, None, False))[2]) for mid, *_ in MEASUREMENTS]


def run_case(
    photo: Photo, case: str, cal: CalibrationEstimate, turn: int, noise: float, rng
) -> CaseResult:
    res = CaseResult(photo.name)
    try:
        camera = camera_of_case(case, cal, turn, photo)
        gray = np.ascontiguousarray(np.rot90(photo.gray, turn))  # the photo as projected
        out, res.lens = solve(project_document(photo, turn, camera, noise, rng), gray)
    except ProjectError as err:
        res.error = f"project rejected: {err}"
        return res
    res.warnings = [p["code"] for p in out.get("problems", []) if p.get("severity") != "error"]
    errors = [p["message"] for p in out.get("problems", []) if p.get("severity") == "error"]
    if errors:
        res.error = errors[0]
    res.focal = (out.get("camera") or {}).get("focal_px")
    truth = {mid: t for mid, _, _, t in MEASUREMENTS}
    for m in out["measurements"]:
        ci = m["ci95"]
        res.values[m["id"]] = (
            m["value"],
            m["sigma"],
            None if ci is None else bool(ci[0] <= truth[m["id"]] <= ci[1]),
        )
    return res


@dataclass
class AnalyzeResult:
    photo: str
    f: float | None
    sigma: float | None
    k1: float | None
    warnings: list[str]

    def inside(self, f_true: float) -> bool:
        return (
            self.f is not None
            and self.sigma is not None
            and abs(self.f - f_true) <= 1.959964 * self.sigma
        )


def run_analyze(photo: Photo, folder: Path) -> AnalyzeResult:
    """``sv3dvision analyze PHOTO``'s camera (app.analysis: the extraction, then the solve of
    the project it writes, the lens's σ included)."""
    analysis = analyze_document(open_photo(folder / f"{photo.name}.jpg"), AnalyzeOptions())
    out = analysis.summary or {}
    cam = out.get("camera")
    warnings = [p["code"] for p in out.get("problems", [])]
    if cam is None:
        return AnalyzeResult(photo.name, None, None, None, warnings)
    return AnalyzeResult(
        photo.name, float(cam["focal_px"]), float(cam["focal_px_sigma"]), float(cam["k1"]), warnings
    )


# --- the report -------------------------------------------------------------------------


def pct(x: float) -> str:
    return "inf" if not np.isfinite(x) else f"{100 * x:.2f} %"


def summarise(name: str, results: list[CaseResult], verbose: bool) -> dict:
    errs = [e for r in results for e in r.rel_errors()]
    inside = [b for r in results for b in r.inside()]
    warned = sum(1 for r in results if r.warnings)
    fig = {
        "distance_error_median": float(np.median(errs)) if errs else None,
        "distance_error_max": float(max(errs)) if errs else None,
        "inside": float(np.mean(inside)) if inside else None,
        "n": len(inside),
        "photos_warned": warned,
        "photos": len(results),
    }
    print(
        f"  {name:7s} distance error median {pct(fig['distance_error_median'])}"
        f" (max {pct(fig['distance_error_max'])}), inside {pct(fig['inside'])}"
        f" of {fig['n']}, photos with warnings {warned}/{len(results)}"
    )
    if verbose:
        for r in results:
            e = r.rel_errors()
            bad = [mid for (mid, *_), b in zip(MEASUREMENTS, r.inside()) if not b]
            print(
                f"      {r.photo}: f {r.focal or float('nan'):.1f}, median {pct(np.median(e))},"
                f" max {pct(max(e))}, outside {len(bad)}: {' '.join(bad) or '-'}"
                + (f"; lens: {r.lens[26:110]}" if r.lens else "")
                + (f"; warnings {' '.join(sorted(set(r.warnings)))}" if r.warnings else "")
                + (f"; ERROR {r.error}" if r.error else "")
            )
    return fig


def summarise_analyze(results: list[AnalyzeResult], f_true: float, verbose: bool) -> dict:
    errs = [float("inf") if r.f is None else abs(r.f - f_true) / f_true for r in results]
    inside = [r.inside(f_true) for r in results]
    outside = [r for r, b in zip(results, inside) if not b]
    flagged = [r for r in outside if r.warnings]
    fig = {
        "focal_error_median": float(np.median(errs)),
        "inside": float(np.mean(inside)),
        "photos": len(results),
        "outside": len(outside),
        "outside_flagged": len(flagged),
    }
    print(
        f"  analyze focal error median {pct(fig['focal_error_median'])}, f inside its "
        f"interval on {pct(fig['inside'])} of {len(results)} photos; of the "
        f"{len(outside)} outside, {len(flagged)} carry a warning"
    )
    if verbose:
        for r, e, b in zip(results, errs, inside):
            text = (
                "no camera" if r.f is None else f"f {r.f:.1f} ± {r.sigma:.1f} px (k1 {r.k1:+.3f})"
            )
            print(
                f"      {r.photo}: {text}, error {pct(e)}, {'inside' if b else 'OUTSIDE'}"
                + (f"; {' '.join(sorted(set(r.warnings)))}" if r.warnings else "")
            )
    return fig


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument(
        "--noise",
        type=float,
        default=0.0,
        help="extra Gaussian noise (px) on the detected corners (default 0)",
    )
    ap.add_argument("--draws", type=int, default=1, help="noise draws per photo (with --noise)")
    ap.add_argument(
        "--cases", nargs="+", default=list(CASES) + ["analyze"], choices=list(CASES) + ["analyze"]
    )
    ap.add_argument("--halves", nargs="+", default=list(HALVES), choices=list(HALVES))
    ap.add_argument("--data", type=Path, default=DATA, help=f"the photos (default {DATA})")
    ap.add_argument("--verbose", "-v", action="store_true")
    ap.add_argument("--json", help="write the figures to this file")
    args = ap.parse_args(argv)
    if not args.data.is_dir():
        print(f"no data at {args.data}", file=sys.stderr)
        return 2
    photos = {p.name: p for p in load_photos(args.data)}
    cal_all = calibrate(list(photos.values()))
    print(
        f"calibration from all {len(photos)} photos: "
        f"f {cal_all.f:.2f} ± {cal_all.sigmas[0]:.2f} px,"
        f" pp ({cal_all.K[0, 2]:.1f}, {cal_all.K[1, 2]:.1f}), k1 {cal_all.k1:.4f} ± "
        f"{cal_all.sigmas[3]:.4f}, k2 {cal_all.k2:.4f} ± {cal_all.sigmas[4]:.4f}, "
        f"RMS {cal_all.rms_px:.3f} px"
    )
    names = list(photos)
    turns = {n: board_up_turn(cal_all.rvecs[k], cal_all.tvecs[k]) for k, n in enumerate(names)}
    loo = {}
    if "loo" in args.cases:
        loo = {n: calibrate([p for m, p in photos.items() if m != n]) for n in names}
    figures: dict = {"noise_px": args.noise, "draws": args.draws}
    for half in args.halves:
        members = [photos[n] for n in HALVES[half] if n in photos]
        print(
            f"\n== {half} half ({len(members)} photos: {' '.join(p.name for p in members)})"
            + (f", {args.noise:g} px noise, {args.draws} draws" if args.noise else "")
        )
        figures[half] = {}
        for case in args.cases:
            if case == "analyze":
                figures[half][case] = summarise_analyze(
                    [run_analyze(p, args.data) for p in members], cal_all.f, args.verbose
                )
                continue
            results = []
            for p in members:
                rng = np.random.default_rng(names.index(p.name) + 1000)
                cal = loo[p.name] if case == "loo" else cal_all
                for _ in range(args.draws if args.noise else 1):
                    results.append(run_case(p, case, cal, turns[p.name], args.noise, rng))
            figures[half][case] = summarise(case, results, args.verbose)
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
