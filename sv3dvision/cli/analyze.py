"""Find the vanishing lines of photos automatically and calibrate the camera from them.

INPUT is one or more images, folders of images, or a project file. For a project, its image
is analysed with what the project knows of the camera, and the automatic lines fill only the
axes the project leaves out of "vanishing_lines" (lines drawn by the user are never replaced).

One input: the JSON summary (camera, vanishing points and horizon with the keys of `measure`,
image size and SHA-256, segment counts, distortion, time per stage, problems) goes to stdout
or --json OUT; --project OUT also writes a project holding the automatic lines, ready for
`measure`. Several inputs or a folder (a batch: one start-up for all): --out-dir DIR is
required, one JSON per image is written there (NAME.json, or NAME.analysis.json where
NAME.json is a project file: a summary never replaces a project) and one summary line per
image is printed on stdout. Existing files are replaced only with --force. Every image ends with a result or a reason; the exit code is the worst of
the images' (0 all solved, 1 some analysis failed, 2 some input unusable).
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from ..core import AXES
from ..core.auto import AutoParams, AutoResult, analyze_image
from ..core.report_dict import finite, horizon_edges_as_dict, k_sigmas, vp_as_dict
from ..io.atomic import resolved
from ..io.image import ImageError, ImageFile
from ..io.project import ProjectError, image_ref_for, is_project_file, load_project, save_project
from ..model.autolines import apply_auto_lines
from ..model.project import Project, camera_prior
from ..resources import ResourceError
from ..version import program_version
from .common import (EXIT_OK, EXIT_SOLVE, CommandError, add_force_argument, audit, error,
                     refuse_overwrite, warning, write_json)

NAME = "analyze"
HELP = "find the vanishing lines of photos automatically and calibrate the camera"
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".tif", ".tiff", ".bmp", ".webp")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("inputs", metavar="INPUT", nargs="+",
                        help="images, folders of images, or a project file (.json)")
    parser.add_argument("--json", metavar="OUT", dest="out",
                        help="write the JSON summary to OUT instead of printing it (one input)")
    parser.add_argument("--project", metavar="OUT", dest="project_out",
                        help="write a project with the automatic lines to OUT (one input)")
    parser.add_argument("--out-dir", metavar="DIR", dest="out_dir",
                        help="write one JSON per image to DIR (NAME.json) and print a summary "
                             "line per image (required for several images or a folder)")
    focal = parser.add_mutually_exclusive_group()
    focal.add_argument("--focal-px", type=float, metavar="F",
                       help="known focal length in pixels (overrides the project's)")
    focal.add_argument("--focal-mm", type=float, metavar="F",
                       help="known focal length in mm (needs --sensor-mm)")
    parser.add_argument("--sensor-mm", type=float, metavar="W",
                        help="sensor width in mm along the image's longer side (with --focal-mm)")
    parser.add_argument("--principal-point", type=float, nargs=2, metavar=("X", "Y"),
                        help="known principal point in pixels (0-based, centre of the top-left pixel)")
    parser.add_argument("--segments", action="store_true",
                        help="include the assigned segments (distorted px) in the JSON")
    parser.add_argument("--exif-focal", action="store_true",
                        help="take the focal length estimated from the image's EXIF as known")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the search (default 0)")
    add_force_argument(parser)


def _open(path: Path) -> tuple[Project, ImageFile, list[str], dict | None, list]:
    """The project to analyse (loaded, or new for an image), its image, the warnings as
    lines, the JSON's "input" block (None for an image: nothing recorded to verify against)
    and the warnings as problems (the photo changed: they go into the JSON too, as measure's)."""
    if path.suffix.lower() == ".json":
        try:
            loaded = load_project(path)
        except (ProjectError, ResourceError) as err:
            raise CommandError(str(err)) from None
        notes = [f"{w.where}: {w.message}" for w in loaded.warnings]
        if loaded.image is None:
            raise CommandError(notes[0] if notes else f"{path}: the image cannot be read")
        recorded = loaded.project.image.sha256
        verified = {"project": str(loaded.path), "image": loaded.project.image.path,
                    "image_sha256_recorded": recorded,
                    "image_sha256_found": loaded.image.sha256,
                    "image_verified": loaded.image.sha256 == recorded}
        return loaded.project, loaded.image, notes, verified, list(loaded.warnings)
    try:
        ref, image = image_ref_for(path)
    except ImageError as err:
        raise CommandError(str(err)) from None
    return Project(image=ref), image, [], None, []


def expand_inputs(inputs: list[str]) -> list[Path]:
    """Files as given, folders replaced by their image files (sorted by name, not recursive)."""
    out: list[Path] = []
    for item in inputs:
        path = Path(item)
        if path.is_dir():
            found = sorted(q for q in path.iterdir() if q.is_file() and q.suffix.lower() in IMAGE_SUFFIXES)
            if not found:
                raise CommandError(f"{path}: the folder holds no image ({', '.join(IMAGE_SUFFIXES)})")
            out.extend(found)
        else:
            out.append(path)
    return out


def _camera_dict(result: AutoResult) -> dict | None:
    """The keys of `measure`'s camera; the position is unknown here (no reference)."""
    cal, d = result.calibration, result.distortion
    if cal is None:
        return None
    sd = np.sqrt(np.clip(np.diag(cal.cov_intrinsics), 0.0, None))
    sa = np.sqrt(np.clip(np.diag(cal.cov_angles), 0.0, None))
    axis, tilt, swing = cal.angles_deg
    return {"focal_px": cal.f, "focal_px_sigma": sd[0], "principal_point": [cal.cx, cal.cy],
            "principal_point_sigma": [sd[1], sd[2]], "k1": result.k1, "k2": result.k2,
            **k_sigmas((d.sigma_k1, d.sigma_k2) if d.applied else None, result.k2),
            "R": cal.R, "axis_deg": axis, "tilt_deg": tilt, "swing_deg": swing,
            "axis_deg_sigma": sa[0], "tilt_deg_sigma": sa[1], "swing_deg_sigma": sa[2],
            "center": None, "center_sigma": None, "center_cov": None,
            "calibration_mode": cal.mode, "K": cal.K, "cov_intrinsics": cal.cov_intrinsics,
            # the heights of "horizon" (the joint frame's) with the calibration's covariance
            "horizon_edges_px": horizon_edges_as_dict(result.horizon_edges)}


def _segments_dict(result: AutoResult) -> list[dict]:
    segs = np.asarray(result.segments, float).reshape(-1, 4)
    mini = np.asarray(result.is_mini, bool)
    return [{"xy": seg, "axis": lab, "mini": bool(m)}
            for seg, lab, m in zip(segs, result.labels, mini)]


def summary(result: AutoResult, image: ImageFile, filled: list[str], with_segments: bool = False) -> dict:
    """The JSON summary of an analysis (finite numbers are enforced by the writer)."""
    d = result.distortion
    exif = image.exif
    estimate = exif.focal_px_estimate(image.width, image.height)
    out = {
        "ok": result.ok,
        "image_size": [image.width, image.height],
        "image": {"path": str(image.path), "sha256": image.sha256,
                  "width": image.width, "height": image.height},
        "exif": {"camera_model": exif.camera_model, "lens_model": exif.lens_model,
                 "focal_length_mm": exif.focal_length_mm,
                 "focal_length_35mm": exif.focal_length_35mm,
                 "focal_px_estimate": None if estimate is None else estimate[0],
                 "focal_px_estimate_source": None if estimate is None else estimate[1]},
        "camera": _camera_dict(result),
        "distortion": {"k1": d.k1, "k2": d.k2, "sigma_k1": d.sigma_k1, "sigma_k2": d.sigma_k2,
                       "applied": d.applied, "reason": d.reason},
        "vanishing_points": {a: vp_as_dict(vp) for a, vp in result.vps.items()},
        "horizon": result.horizon,
        "counts": result.counts,
        "axes_filled": filled,
        "timings_s": result.timings,
        "params": result.params,
        "problems": [p.as_dict() for p in result.problems],
        "program": f"sv3dvision {program_version()}",
    }
    if with_segments:
        out["segments"] = _segments_dict(result)
    return finite(out)


def _known_camera(args) -> tuple[float | None, tuple[float, float] | None, float | None]:
    """(focal px or None, principal point or None, focal mm or None) from the options."""
    def positive(value, option):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise CommandError(f"{option}: must be a positive number, got {value}")
    positive(args.focal_px, "--focal-px")
    positive(args.focal_mm, "--focal-mm")
    positive(args.sensor_mm, "--sensor-mm")
    if (args.focal_mm is None) != (args.sensor_mm is None):
        raise CommandError("--focal-mm and --sensor-mm go together (focal length and sensor width, mm)")
    if args.exif_focal and (args.focal_px is not None or args.focal_mm is not None):
        raise CommandError("--exif-focal: give either the EXIF focal length or a known one, not both")
    pp = None
    if args.principal_point is not None:
        if not all(math.isfinite(v) for v in args.principal_point):
            raise CommandError("--principal-point: must be two finite numbers (pixels)")
        pp = (float(args.principal_point[0]), float(args.principal_point[1]))
    return args.focal_px, pp, args.focal_mm


def analyze_one(path: Path, args, *, json_out: str | None, project_out: str | None,
                notes_out: list[str]) -> tuple[dict, int, AutoResult]:
    """Analyse one input; returns its JSON summary, exit code and result. Raises CommandError
    for an unusable input (the caller reports it)."""
    project, image, notes, verified, load_problems = _open(path)
    source = path if path.suffix.lower() == ".json" else None
    force = args.force
    refuse_overwrite(json_out, "--json", force, project_file=source, image=image.path)
    refuse_overwrite(project_out, "--project", force, keep_projects=False, project_file=source,
                     image=image.path)
    if json_out and project_out and json_out != "-":  # the two outputs checked together
        from ..app.outputs import OutputRefused, plan_outputs
        try:
            plan_outputs([json_out, project_out], force=True)
        except OutputRefused as err:
            raise CommandError(f"--project {err}") from None
    notes_out.extend(notes)
    focal_px, pp, focal_mm = _known_camera(args)
    prior = camera_prior(project)
    if args.exif_focal:
        estimate = image.exif.focal_px_estimate(image.width, image.height)
        if estimate is None:
            raise CommandError(f"{image.path}: --exif-focal: the image's EXIF gives no focal length")
        prior.focal_px = estimate[0]
    if focal_mm is not None:
        # the sensor width is taken along the image's longer side (the usual datasheet value)
        focal_px = focal_mm / args.sensor_mm * max(image.width, image.height)
    if focal_px is not None:
        prior.focal_px = float(focal_px)
    if pp is not None:
        prior.principal_point = pp
    try:
        gray = image.gray()
    except ImageError as err:
        raise CommandError(str(err)) from None
    result = analyze_image(gray, prior, AutoParams(seed=args.seed))
    drawn = [a for a in AXES if a in project.vanishing_lines]
    filled = apply_auto_lines(project, result)
    if filled and drawn:
        notes_out.append(f"axes {', '.join(drawn)} keep the lines of the project; "
                         f"{', '.join(filled)} are automatic")
    if focal_px is not None or args.exif_focal:
        project.camera.focal_px = prior.focal_px
    if pp is not None:
        project.camera.principal_point = pp
    out = summary(result, image, filled, with_segments=args.segments)
    if verified is not None:  # a project: whether its photo is the one it was made with
        out["problems"] = [w.as_dict() for w in load_problems] + out["problems"]
        out["input"] = verified
    if project_out:
        try:
            save_project(project, project_out)
        except ProjectError as err:
            raise CommandError(str(err)) from None
    audit(NAME, project_file=source, image=image, project=project, solution=out,
          automatic_axes=filled, seed=args.seed,
          outputs=[project_out] if project_out else [])
    return out, (EXIT_OK if result.ok else EXIT_SOLVE), result


def summary_line(name: str, out: dict | None, reason: str | None = None) -> str:
    """One line per image for a batch: the camera and counts, or the reason it failed."""
    if out is None:
        return f"{name}: unusable: {reason}"
    cam, counts, t = out.get("camera"), out.get("counts") or {}, out.get("timings_s") or {}
    ms = f"{1000 * t['total']:.0f} ms" if t.get("total") is not None else "- ms"
    lines = (f"lines X {counts.get('X', 0)} Y {counts.get('Y', 0)} Z {counts.get('Z', 0)} "
             f"outliers {counts.get('outlier', 0)}")
    if not out["ok"]:
        first = next((p for p in out["problems"] if p["severity"] == "error"), None)
        why = first["message"] if first else "the analysis failed"
        return f"{name}: failed: {why} ({lines}; {ms})"
    if cam is None:
        return f"{name}: ok, no camera ({lines}; {ms})"
    sf = cam["focal_px_sigma"]
    sigma = f" +- {sf:.1f}" if sf is not None else ""
    return (f"{name}: ok f {cam['focal_px']:.1f}{sigma} px, pp ({cam['principal_point'][0]:.1f}, "
            f"{cam['principal_point'][1]:.1f}), k1 {cam['k1']:+.4f}, {cam['calibration_mode']}, "
            f"tilt {cam['tilt_deg']:.2f} deg, swing {cam['swing_deg']:.2f} deg; {lines}; {ms}")


def _out_name(path: Path, taken: set[str], out_dir: Path | None = None,
              keep: frozenset | set = frozenset()) -> str:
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
            warning(NAME, f"{plain} is a project file or an input, not replaced: the summary "
                          f"of {path.name} goes to {target}")
        targets.append(target)
    try:
        plan_outputs(targets, paths, force=force, keep_projects=True)
    except OutputRefused as err:
        raise CommandError(f"--out-dir {err}") from None
    return targets


def run(args: argparse.Namespace) -> int:
    _known_camera(args)  # option errors before any work
    paths = expand_inputs(args.inputs)
    batch = len(paths) > 1 or args.out_dir is not None or any(Path(i).is_dir() for i in args.inputs)
    if not batch:
        notes: list[str] = []
        out, code, result = analyze_one(paths[0], args, json_out=args.out, project_out=args.project_out,
                                        notes_out=notes)
        for note in notes:
            warning(NAME, note)
        write_json(out, args.out)
        if code != EXIT_OK:
            first = next(p for p in result.problems if p.severity == "error")
            error(NAME, (f"{first.where}: " if first.where else "") + first.message)
            return code
        for p in result.problems:
            if p.severity == "warning":
                warning(NAME, (f"{p.where}: " if p.where else "") + p.message)
        return EXIT_OK
    if args.out_dir is None:
        raise CommandError("several images: give --out-dir DIR for their JSON files")
    if args.out is not None or args.project_out is not None:
        raise CommandError("--json and --project take one input; with several use --out-dir DIR")
    out_dir = Path(args.out_dir)
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise CommandError(f"{out_dir}: cannot create the output folder ({err.strerror or err})") from None
    worst = EXIT_OK
    for path, target in zip(paths, _batch_targets(paths, out_dir, args.force)):
        notes = []
        try:
            out, code, _ = analyze_one(path, args, json_out=None, project_out=None, notes_out=notes)
        except CommandError as err:
            code, reason, problem = err.exit_code, str(err), "input_unusable"
        except Exception as err:  # noqa: BLE001 - a batch never stops on one image: reported
            code, reason, problem = EXIT_SOLVE, f"internal error ({type(err).__name__}: {err})", "internal_error"
        else:
            reason = None
        if reason is not None:
            line = summary_line(path.name, None, reason)
            write_json({"ok": False, "image": {"path": str(path)},
                        "problems": [{"code": problem, "message": " ".join(reason.split()),
                                      "where": "image", "severity": "error"}],
                        "program": f"sv3dvision {program_version()}"}, str(target))
        else:
            write_json(out, str(target))
            line = summary_line(path.name, out)
        for note in notes:
            warning(NAME, f"{path.name}: {note}")
        print(" ".join(line.split()), flush=True)
        worst = max(worst, code)
    return worst
