"""Find the vanishing lines of a photo automatically and calibrate the camera from them.

INPUT is an image or a project file. For a project, its image is analysed with what the
project knows of the camera, and the automatic lines fill only the axes the project leaves
out of "vanishing_lines" (lines drawn by the user are never replaced). Prints a JSON
summary (camera, distortion, vanishing points, horizon, segment counts, problems); with
--project OUT also writes a project holding the automatic lines, ready for `measure`.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from ..core import AXES
from ..core.auto import AutoParams, AutoResult, analyze_image
from ..io.image import ImageError, ImageFile
from ..io.project import ProjectError, image_ref_for, load_project, save_project
from ..model.autolines import apply_auto_lines
from ..model.project import Project, camera_prior
from ..resources import ResourceError
from ..version import program_version
from .common import (EXIT_OK, EXIT_SOLVE, CommandError, error, refuse_overwrite, warning,
                     write_json)

NAME = "analyze"
HELP = "find the vanishing lines of a photo automatically and calibrate the camera"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("input", metavar="INPUT", help="an image, or a project file (.json)")
    parser.add_argument("--json", metavar="OUT", dest="out",
                        help="write the JSON summary to OUT instead of printing it")
    parser.add_argument("--project", metavar="OUT", dest="project_out",
                        help="write a project with the automatic lines to OUT")
    parser.add_argument("--focal-px", type=float, metavar="F",
                        help="known focal length in pixels (overrides the project's)")
    parser.add_argument("--exif-focal", action="store_true",
                        help="take the focal length estimated from the image's EXIF as known")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the search (default 0)")


def _open(args) -> tuple[Project, ImageFile, list[str]]:
    """The project to analyse (loaded, or new for an image), its image, and warnings."""
    path = Path(args.input)
    if path.suffix.lower() == ".json":
        try:
            loaded = load_project(path)
        except (ProjectError, ResourceError) as err:
            raise CommandError(str(err)) from None
        notes = [f"{w.where}: {w.message}" for w in loaded.warnings]
        if loaded.image is None:
            raise CommandError(notes[0] if notes else f"{path}: the image cannot be read")
        return loaded.project, loaded.image, notes
    try:
        ref, image = image_ref_for(path)
    except ImageError as err:
        raise CommandError(str(err)) from None
    return Project(image=ref), image, []


def _vp_dict(vp) -> dict:
    return {"h": vp.h, "xy": vp.xy, "cov": vp.cov_h, "n_lines": int(len(vp.residuals_px)),
            "n_inliers": int(np.sum(vp.inliers)), "rms_px": vp.rms_px}


def summary(result: AutoResult, image: ImageFile, filled: list[str]) -> dict:
    """The JSON summary of an analysis (finite numbers are enforced by the writer)."""
    cal = result.calibration
    camera = None
    if cal is not None:
        sd = np.sqrt(np.clip(np.diag(cal.cov_intrinsics), 0.0, None))
        sa = np.sqrt(np.clip(np.diag(cal.cov_angles), 0.0, None))
        axis, tilt, swing = cal.angles_deg
        camera = {"focal_px": cal.f, "focal_px_sigma": sd[0], "principal_point": [cal.cx, cal.cy],
                  "principal_point_sigma": [sd[1], sd[2]], "k1": result.k1, "k2": result.k2,
                  "R": cal.R, "axis_deg": axis, "tilt_deg": tilt, "swing_deg": swing,
                  "axis_deg_sigma": sa[0], "tilt_deg_sigma": sa[1], "swing_deg_sigma": sa[2],
                  "calibration_mode": cal.mode}
    d = result.distortion
    exif = image.exif
    estimate = exif.focal_px_estimate(image.width, image.height)
    return {
        "ok": result.ok,
        "image": {"path": str(image.path), "sha256": image.sha256,
                  "width": image.width, "height": image.height},
        "exif": {"camera_model": exif.camera_model, "lens_model": exif.lens_model,
                 "focal_length_mm": exif.focal_length_mm,
                 "focal_length_35mm": exif.focal_length_35mm,
                 "focal_px_estimate": None if estimate is None else estimate[0],
                 "focal_px_estimate_source": None if estimate is None else estimate[1]},
        "camera": camera,
        "distortion": {"k1": d.k1, "k2": d.k2, "sigma_k1": d.sigma_k1, "sigma_k2": d.sigma_k2,
                       "applied": d.applied, "reason": d.reason},
        "vanishing_points": {a: _vp_dict(vp) for a, vp in result.vps.items()},
        "horizon": result.horizon,
        "counts": result.counts,
        "axes_filled": filled,
        "timings_s": result.timings,
        "params": result.params,
        "problems": [p.as_dict() for p in result.problems],
        "program": f"sv3dvision {program_version()}",
    }


def run(args: argparse.Namespace) -> int:
    project, image, notes = _open(args)
    source = Path(args.input) if Path(args.input).suffix.lower() == ".json" else None
    refuse_overwrite(args.out, "--json", project_file=source, image=image.path)
    refuse_overwrite(args.project_out, "--project", image=image.path)
    for note in notes:
        warning(NAME, note)
    prior = camera_prior(project)
    if args.exif_focal:
        estimate = image.exif.focal_px_estimate(image.width, image.height)
        if estimate is None:
            raise CommandError(f"{image.path}: --exif-focal: the image's EXIF gives no focal length")
        prior.focal_px = estimate[0]
    if args.focal_px is not None:
        if not (np.isfinite(args.focal_px) and args.focal_px > 0):
            raise CommandError(f"--focal-px: must be a positive number, got {args.focal_px}")
        prior.focal_px = args.focal_px
    try:
        gray = image.gray()
    except ImageError as err:
        raise CommandError(str(err)) from None
    result = analyze_image(gray, prior, AutoParams(seed=args.seed))
    drawn = [a for a in AXES if a in project.vanishing_lines]
    filled = apply_auto_lines(project, result)
    if filled and drawn:
        warning(NAME, f"axes {', '.join(drawn)} keep the lines of the project; "
                      f"{', '.join(filled)} are automatic")
    if args.focal_px is not None or args.exif_focal:
        project.camera.focal_px = prior.focal_px
    write_json(summary(result, image, filled), args.out)
    if args.project_out:
        try:
            save_project(project, args.project_out)
        except ProjectError as err:
            raise CommandError(str(err)) from None
    if not result.ok:
        first = next(p for p in result.problems if p.severity == "error")
        error(NAME, (f"{first.where}: " if first.where else "") + first.message)
        return EXIT_SOLVE
    for p in result.problems:
        if p.severity == "warning":
            warning(NAME, (f"{p.where}: " if p.where else "") + p.message)
    return EXIT_OK
