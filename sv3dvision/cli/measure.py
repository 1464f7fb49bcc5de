"""Solve a project and print the camera, vanishing points, 3-D points and measurements
(each with its standard deviation and 95 % interval) as JSON.

Axes absent from the project's "vanishing_lines" are extracted automatically from the image
(unless --no-auto); the JSON's "input" block lists them under "automatic_axes"."""
from __future__ import annotations

import argparse

from ..app.findings import warning_list
from ..core.auto import AutoParams, analyze_image
from ..core.problems import Problem
from ..io.image import ImageError
from ..io.project import ProjectError, load_project
from ..model.autolines import apply_auto_lines, missing_axes
from ..model.controller import Controller
from ..model.project import camera_prior
from ..resources import ResourceError
from ..version import program_version
from .common import (EXIT_OK, EXIT_SOLVE, CommandError, audit, error, refuse_overwrite,
                     solve_guarded, warning, write_json)

NAME = "measure"
HELP = "solve a project file and print its measurements as JSON"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("--json", metavar="OUT", dest="out",
                        help="write the JSON to OUT instead of printing it")
    parser.add_argument("--no-auto", action="store_true",
                        help="do not extract the lines of axes missing from vanishing_lines "
                             "automatically (solve with the lines given only)")
    parser.add_argument("--strict", action="store_true",
                        help="refuse to measure when the image is missing or differs from the "
                             "one the project was made with (default: warn)")


def extract_missing_lines(project, image) -> tuple[list[str], list[Problem]]:
    """Fill the axes the project leaves out with automatic lines (core.auto, seed 0, so the
    result is reproducible). Returns the axes filled and the problems to report."""
    missing = missing_axes(project)
    if image is None:
        return [], [Problem("auto_lines_unavailable",
                            f"no lines for {', '.join(missing)} and the image cannot be read to "
                            "extract them", "vanishing_lines", "warning")]
    try:
        gray = image.gray()
    except ImageError as err:
        return [], [Problem("auto_lines_unavailable", str(err), "vanishing_lines", "warning")]
    result = analyze_image(gray, camera_prior(project), AutoParams(seed=0))
    filled = apply_auto_lines(project, result)
    problems = [Problem(p.code, f"automatic lines: {p.message}", p.where, "warning")
                for p in result.problems]
    left = [a for a in missing if a not in filled]
    if left:
        problems.append(Problem("auto_lines_missing",
                                f"no lines found automatically for {', '.join(left)}",
                                "vanishing_lines", "warning"))
    return filled, problems


def run(args: argparse.Namespace) -> int:
    try:
        loaded = load_project(args.project)
    except ProjectError as err:
        raise CommandError(str(err)) from None
    except ResourceError as err:
        raise CommandError(str(err)) from None
    project = loaded.project
    refuse_overwrite(args.out, "--json", project_file=loaded.path, image=project.image.path)
    for w in loaded.warnings:
        warning(NAME, f"{w.where}: {w.message}" if w.where else w.message)
    if args.strict and loaded.warnings:
        raise CommandError(f"--strict: {loaded.warnings[0].where}: {loaded.warnings[0].message}")
    if not project.image.width or not project.image.height:
        raise CommandError("image.path: the image cannot be read and the project does not record "
                           "its size (image.width, image.height), so nothing can be measured")
    automatic, auto_problems = [], []
    if missing_axes(project) and not args.no_auto:
        automatic, auto_problems = extract_missing_lines(project, loaded.image)
        for p in auto_problems:
            (error if p.severity == "error" else warning)(
                NAME, (f"{p.where}: " if p.where else "") + p.message)
    controller = solve_guarded(lambda: Controller(project))
    solution = controller.solution
    out = solution.as_dict()
    # the one list (app.findings): integrity first, then errors, then warnings
    out["problems"] = [p.as_dict() for p in warning_list(loaded.warnings, auto_problems,
                                                         solution.problems)]
    image = loaded.image
    out["input"] = {
        "project": str(loaded.path),
        "image": project.image.path,
        "image_sha256_recorded": project.image.sha256,
        "image_sha256_found": None if image is None else image.sha256,
        "image_verified": image is not None and image.sha256 == project.image.sha256,
        "migrated_from_schema_versions": loaded.migrated_from,
        "automatic_axes": automatic,
        "program": f"sv3dvision {program_version()}",
    }
    write_json(out, args.out)
    audit(NAME, loaded=loaded, solution=out, automatic_axes=automatic,
          outputs=[args.out] if args.out and args.out != "-" else [])
    if not solution.ok:
        errors = [p for p in solution.problems if p.severity == "error"]
        first = errors[0]
        more = f" (and {len(errors) - 1} more; see \"problems\" in the JSON)" if len(errors) > 1 else ""
        error(NAME, (f"{first.where}: " if first.where else "") + first.message + more)
        return EXIT_SOLVE
    for p in solution.problems:
        if p.severity == "warning":
            warning(NAME, (f"{p.where}: " if p.where else "") + p.message)
    return EXIT_OK
