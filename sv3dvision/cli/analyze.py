"""Find the vanishing lines of photos automatically and calibrate the camera from them.

INPUT is one or more images, folders of images, or a project file. For a project, its image
is analysed with what the project knows of the camera, and the automatic lines fill only the
axes the project leaves out of "vanishing_lines" (lines drawn by the user are never replaced).

One input: the JSON summary (camera, vanishing points and horizon with the keys of `measure`,
image size and SHA-256, segment counts, distortion, time per stage, problems) goes to stdout
or --json OUT; --project OUT also writes a project holding the automatic lines, ready for
`measure` (the image path stored relative to the project when the image lies below the
project's folder, else absolute). --out-dir DIR with one image writes its JSON there instead
(and --project still writes the project). Several inputs or a folder (a batch: one
start-up for all): --out-dir DIR is required, one JSON per image is written there
(NAME.json, or NAME.analysis.json where NAME.json is a project file: a summary never
replaces a project) and one summary line per image is printed on stdout. Existing files
are replaced only with --force. Every image ends with a result or a reason; the exit code
is the worst of the images' (0 all solved, 1 some analysis failed, 2 some input unusable).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from ..app.analysis import Analysis, AnalyzeOptions, analyze_document, open_for_analysis
from ..app.document import IMAGE_SUFFIXES, DocumentError
from ..io.atomic import resolved
from ..io.project import is_project_file
from ..version import program_version
from .common import (
    EXIT_INPUT,
    EXIT_OK,
    EXIT_SOLVE,
    CommandError,
    add_force_argument,
    refuse_overwrite,
    say_problems,
    stop_holding_lines,
    warning,
    write_json,
)

NAME = "analyze"
HELP = "find the vanishing lines of photos automatically and calibrate the camera"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "inputs",
        metavar="INPUT",
        nargs="+",
        help="images, folders of images, or a project file (.json)",
    )
    parser.add_argument(
        "--json",
        metavar="OUT",
        dest="out",
        help="write the JSON summary to OUT instead of printing it (one input)",
    )
    parser.add_argument(
        "--project",
        metavar="OUT",
        dest="project_out",
        help="write a project with the automatic lines to OUT (one input)",
    )
    parser.add_argument(
        "--out-dir",
        metavar="DIR",
        dest="out_dir",
        help="write one JSON per image to DIR (NAME.json) and print a summary "
        "line per image (required for several images or a folder)",
    )
    focal = parser.add_mutually_exclusive_group()
    focal.add_argument(
        "--focal-px",
        type=float,
        metavar="F",
        help="known focal length in pixels (overrides the project's)",
    )
    focal.add_argument(
        "--focal-mm", type=float, metavar="F", help="known focal length in mm (needs --sensor-mm)"
    )
    parser.add_argument(
        "--sensor-mm",
        type=float,
        metavar="W",
        help="sensor width in mm along the image's longer side (with --focal-mm)",
    )
    parser.add_argument(
        "--principal-point",
        type=float,
        nargs=2,
        metavar=("X", "Y"),
        help="known principal point in pixels (0-based, centre of the top-left pixel)",
    )
    parser.add_argument(
        "--segments",
        action="store_true",
        help="include the assigned segments (distorted px) in the JSON",
    )
    parser.add_argument(
        "--exif-focal",
        action="store_true",
        help="use the focal length estimated from the image's EXIF as a prior "
        "with its sigma (written to --project as focal_sigma_px)",
    )
    parser.add_argument(
        "--together",
        action="store_true",
        help="several photos of one scene: write them as one project (--project OUT), the "
        "first as photo 0, for one adjustment of all (measure)",
    )
    parser.add_argument("--seed", type=int, default=0, help="random seed of the search (default 0)")
    parser.add_argument(
        "--jobs",
        type=int,
        metavar="N",
        help="with several images: analyse N at a time in separate processes "
        "(default: the number of cores; 1: one after the other)",
    )
    add_force_argument(parser)


def expand_inputs(inputs: list[str]) -> list[Path]:
    """Files as given, folders replaced by their image files (sorted by name, not recursive)."""
    out: list[Path] = []
    for item in inputs:
        path = Path(item)
        if path.is_dir():
            found = sorted(
                q for q in path.iterdir() if q.is_file() and q.suffix.lower() in IMAGE_SUFFIXES
            )
            if not found:
                raise CommandError(
                    f"{path}: the folder holds no image ({', '.join(IMAGE_SUFFIXES)})"
                )
            out.extend(found)
        else:
            out.append(path)
    return out


def options_from(args) -> AnalyzeOptions:
    """The analysis options from the command line; CommandError for a bad one."""

    def positive(value, option):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise CommandError(f"{option}: must be a positive number, got {value}")

    positive(args.focal_px, "--focal-px")
    positive(args.focal_mm, "--focal-mm")
    positive(args.sensor_mm, "--sensor-mm")
    if (args.focal_mm is None) != (args.sensor_mm is None):
        raise CommandError(
            "--focal-mm and --sensor-mm go together (focal length and sensor width, mm)"
        )
    if args.exif_focal and (args.focal_px is not None or args.focal_mm is not None):
        raise CommandError(
            "--exif-focal: give either the EXIF focal length or a known one, not both"
        )
    pp = None
    if args.principal_point is not None:
        if not all(math.isfinite(v) for v in args.principal_point):
            raise CommandError("--principal-point: must be two finite numbers (pixels)")
        pp = (float(args.principal_point[0]), float(args.principal_point[1]))
    return AnalyzeOptions(
        focal_px=args.focal_px,
        focal_mm=args.focal_mm,
        sensor_mm=args.sensor_mm,
        principal_point=pp,
        exif_focal=args.exif_focal,
        seed=args.seed,
        with_segments=args.segments,
    )


def analyze_one(
    path: Path,
    options: AnalyzeOptions,
    *,
    json_out: str | None,
    project_out: str | None,
    force: bool = False,
) -> Analysis:
    """Open ``path``, check the outputs by the output rule against its inputs (the project
    file, its photo), then analyse it (:mod:`sv3dvision.app.analysis`); the audit log's
    problem is said. A bad input or output is ``Analysis.unusable``."""
    try:
        doc = open_for_analysis(path)
        image = doc.image.path if doc.image is not None else None
        refuse_overwrite(json_out, "--json", force, project_file=doc.path, image=image)
        refuse_overwrite(
            project_out, "--project", force, keep_projects=False, project_file=doc.path, image=image
        )
        if json_out and project_out and json_out != "-":  # the two outputs checked together
            from ..app.outputs import OutputRefused, plan_outputs

            try:
                plan_outputs([json_out, project_out], force=True)
            except OutputRefused as err:
                raise CommandError(f"--project {err}") from None
    except (DocumentError, CommandError) as err:
        return Analysis(unusable=str(err))
    analysis = analyze_document(doc, options, project_out=project_out)
    if analysis.audit_problem:
        warning(NAME, analysis.audit_problem)
    return analysis


def summary_line(name: str, out: dict | None, reason: str | None = None) -> str:
    """One line per image for a batch: the camera and counts, or the reason it failed."""
    if out is None:
        return f"{name}: unusable: {reason}"
    cam, counts, t = out.get("camera"), out.get("counts") or {}, out.get("timings_s") or {}
    ms = f"{1000 * t['total']:.0f} ms" if t.get("total") is not None else "- ms"
    lines = (
        f"lines X {counts.get('X', 0)} Y {counts.get('Y', 0)} Z {counts.get('Z', 0)} "
        f"outliers {counts.get('outlier', 0)}"
    )
    if not out["ok"]:
        first = next((p for p in out["problems"] if p["severity"] == "error"), None)
        why = first["message"] if first else "the analysis failed"
        return f"{name}: failed: {why} ({lines}; {ms})"
    if cam is None:
        return f"{name}: ok, no camera ({lines}; {ms})"
    sf = cam["focal_px_sigma"]
    sigma = f" +- {sf:.1f}" if sf is not None else ""
    return (
        f"{name}: ok f {cam['focal_px']:.1f}{sigma} px, pp ({cam['principal_point'][0]:.1f}, "
        f"{cam['principal_point'][1]:.1f}), k1 {cam['k1']:+.4f}, {cam['calibration_mode']}, "
        f"tilt {cam['tilt_deg']:.2f} deg, swing {cam['swing_deg']:.2f} deg; {lines}; {ms}"
    )


def _out_name(
    path: Path, taken: set[str], out_dir: Path | None = None, keep: frozenset | set = frozenset()
) -> str:
    """``NAME.json`` for the image ``path`` in the batch folder, unique in the batch
    (``NAME-2.json``... for two images of one name). A name that is a project file in
    ``out_dir`` or one of the inputs (``keep``, resolved) is never used: the summary then
    goes to ``NAME.analysis.json`` (the caller says so)."""

    def free_on_disk(name):
        if out_dir is None:
            return True
        target = resolved(out_dir / name)
        return target not in keep and not is_project_file(target)

    k = 1
    while True:
        base = path.stem if k == 1 else f"{path.stem}-{k}"
        for name in (f"{base}.json", f"{base}.analysis.json"):
            if name in taken:
                break
            if free_on_disk(name):
                taken.add(name)
                return name
        k += 1


def _batch_targets(paths: list[Path], out_dir: Path, force: bool) -> list[Path]:
    """The JSON file of each image in ``out_dir``, planned and checked before anything is
    written (sv3dvision.app.outputs): none is a project file or an input; an existing
    summary is replaced only with --force."""
    from ..app.outputs import OutputRefused, plan_outputs

    keep = {resolved(p) for p in paths}
    taken: set[str] = set()
    targets = []
    for path in paths:
        target = out_dir / _out_name(path, taken, out_dir, keep)
        if target.name.endswith(".analysis.json"):
            plain = target.with_name(target.name.removesuffix(".analysis.json") + ".json")
            warning(
                NAME,
                f"{plain} is a project file or an input, not replaced: the summary "
                f"of {path.name} goes to {target}",
            )
        targets.append(target)
    try:
        plan_outputs(targets, paths, force=force, keep_projects=True)
    except OutputRefused as err:
        raise CommandError(f"--out-dir {err}") from None
    return targets


def _check_single_outputs(args: argparse.Namespace, paths: list[Path]) -> None:
    """--json and --project name one file, so they take one image; --json and --out-dir both
    say where the summary goes. CommandError names the options and what was given."""
    single = [o for o, v in (("--json", args.out), ("--project", args.project_out)) if v]
    folder = any(Path(i).is_dir() for i in args.inputs)
    if single and (len(paths) > 1 or folder):
        options = " and ".join(single)
        takes = "takes" if len(single) == 1 else "take"
        given = (
            f"a folder of {len(paths)} image(s) was given" if folder else f"{len(paths)} were given"
        )
        raise CommandError(
            f"{options} {takes} one image; {given}: for several, give --out-dir DIR alone"
        )
    if args.out is not None and args.out_dir is not None:
        raise CommandError("--json and --out-dir both say where the summary goes: give one of them")


def _exit_code(analysis: Analysis) -> int:
    if analysis.unusable is not None:
        return EXIT_INPUT
    return EXIT_OK if analysis.ok else EXIT_SOLVE


def run(args: argparse.Namespace) -> int:
    options = options_from(args)  # option errors before any work
    paths = expand_inputs(args.inputs)
    if args.together:  # several photos of one scene in one project (issue 19)
        from .analyze_together import run_together

        return run_together(paths, options, args.project_out, args.out, args.force)
    _check_single_outputs(args, paths)
    batch = len(paths) > 1 or args.out_dir is not None or any(Path(i).is_dir() for i in args.inputs)
    if not batch:
        analysis = analyze_one(
            paths[0], options, json_out=args.out, project_out=args.project_out, force=args.force
        )
        if analysis.unusable is not None:
            raise CommandError(analysis.unusable)
        for note in analysis.notes:
            warning(NAME, note)
        write_json(analysis.summary, args.out)
        if not analysis.ok:
            say_problems(NAME, [next(p for p in analysis.problems if p.severity == "error")])
            return EXIT_SOLVE
        say_problems(NAME, [p for p in analysis.problems if p.severity == "warning"])
        return EXIT_OK
    if args.out_dir is None:
        raise CommandError("several images: give --out-dir DIR for their JSON files")
    out_dir = Path(args.out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise CommandError(
            f"{out_dir}: cannot create the output folder ({err.strerror or err})"
        ) from None
    jobs = args.jobs if args.jobs is not None else (os.cpu_count() or 1)
    if jobs < 1:
        raise CommandError(f"--jobs {jobs}: give at least 1")
    items = list(zip(paths, _batch_targets(paths, out_dir, args.force)))
    project_out = args.project_out  # one image (checked above): its project beside the JSON
    if project_out is not None:
        from ..app.outputs import OutputRefused, plan_outputs

        try:
            plan_outputs([items[0][1], project_out], force=True)
        except OutputRefused as err:
            raise CommandError(f"--project {err}") from None
    stop_holding_lines()  # planned: from here a batch reports each image as it goes
    t0 = time.perf_counter()
    results: list = [None] * len(items)
    if jobs == 1 or len(items) == 1:
        done = (
            (k, _batch_item(path, options, target, project_out, args.force))
            for k, (path, target) in enumerate(items)
        )
        results = _collect(done, items, results)
    else:
        with ProcessPoolExecutor(max_workers=min(jobs, len(items))) as pool:
            futures = {
                pool.submit(_batch_item, path, options, target): k
                for k, (path, target) in enumerate(items)
            }
            done = ((futures[f], f.result()) for f in as_completed(futures))
            results = _collect(done, items, results)
    worst = EXIT_OK
    for (path, _), (line, notes, code) in zip(items, results):
        for note in notes:
            warning(NAME, f"{path.name}: {note}")
        print(" ".join(line.split()), flush=True)
        worst = max(worst, code)
    codes = [r[2] for r in results]
    wall = time.perf_counter() - t0
    print(
        f"sv3dvision {NAME}: {len(items)} images in {wall:.1f} s "
        f"({len(items) / max(wall, 1e-9):.2f} per s, {min(jobs, len(items))} at a time): "
        f"ok {codes.count(EXIT_OK)}, not ok {len(codes) - codes.count(EXIT_OK)}",
        file=sys.stderr,
        flush=True,
    )
    return worst


def _collect(done, items, results) -> list:
    """Fill ``results`` from ``(index, result)`` pairs as they finish; progress on stderr."""
    for n, (k, res) in enumerate(done, 1):
        results[k] = res
        print(
            f"sv3dvision {NAME}: [{n}/{len(items)}] {items[k][0].name}", file=sys.stderr, flush=True
        )
    return results


def _batch_item(
    path: Path,
    options: AnalyzeOptions,
    target: Path,
    project_out: str | None = None,
    force: bool = False,
) -> tuple[str, list[str], int]:
    """One image of a batch, its JSON written to ``target`` (planned), and its project to
    ``project_out`` when given (a batch of one image): (summary line, notes, exit code).
    Never raises (it may run in a worker process)."""
    try:
        analysis = analyze_one(
            path, options, json_out=None, project_out=project_out, force=force
        )  # the JSON's target is planned
    except Exception as err:  # noqa: BLE001 - a batch never stops on one image: reported
        analysis = Analysis(unusable=f"internal error ({type(err).__name__}: {err})")
        code, problem = EXIT_SOLVE, "internal_error"
    else:
        code, problem = _exit_code(analysis), "input_unusable"
    reason = analysis.unusable
    try:
        if reason is not None:
            line = summary_line(path.name, None, reason)
            write_json(
                {
                    "ok": False,
                    "image": {"path": str(path)},
                    "problems": [
                        {
                            "code": problem,
                            "message": " ".join(reason.split()),
                            "where": "image",
                            "severity": "error",
                        }
                    ],
                    "program": f"sv3dvision {program_version()}",
                },
                str(target),
            )
        else:
            write_json(analysis.summary, str(target))
            line = summary_line(path.name, analysis.summary)
    except CommandError as err:
        line, code = summary_line(path.name, None, str(err)), max(code, err.exit_code)
    return line, list(analysis.notes), code
