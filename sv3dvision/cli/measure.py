"""Solve a project and print the camera, vanishing points, 3-D points and measurements
(each with its standard deviation and 95 % interval) as JSON."""
from __future__ import annotations

import argparse

from ..io.project import ProjectError, load_project
from ..model.controller import Controller
from ..resources import ResourceError
from ..version import program_version
from .common import EXIT_OK, EXIT_SOLVE, CommandError, error, warning, write_json

NAME = "measure"
HELP = "solve a project file and print its measurements as JSON"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("--json", metavar="OUT", dest="out",
                        help="write the JSON to OUT instead of printing it")
    parser.add_argument("--strict", action="store_true",
                        help="refuse to measure when the image is missing or differs from the "
                             "one the project was made with (default: warn)")


def run(args: argparse.Namespace) -> int:
    try:
        loaded = load_project(args.project)
    except ProjectError as err:
        raise CommandError(str(err)) from None
    except ResourceError as err:
        raise CommandError(str(err)) from None
    project = loaded.project
    for w in loaded.warnings:
        warning(NAME, f"{w.where}: {w.message}" if w.where else w.message)
    if args.strict and loaded.warnings:
        raise CommandError(f"--strict: {loaded.warnings[0].where}: {loaded.warnings[0].message}")
    if not project.image.width or not project.image.height:
        raise CommandError("image.path: the image cannot be read and the project does not record "
                           "its size (image.width, image.height), so nothing can be measured")
    controller = Controller(project)
    solution = controller.solution
    out = solution.as_dict()
    out["problems"] = [w.as_dict() for w in loaded.warnings] + list(out.get("problems", []))
    image = loaded.image
    out["input"] = {
        "project": str(loaded.path),
        "image": project.image.path,
        "image_sha256_recorded": project.image.sha256,
        "image_sha256_found": None if image is None else image.sha256,
        "image_verified": image is not None and image.sha256 == project.image.sha256,
        "migrated_from_schema_versions": loaded.migrated_from,
        "program": f"sv3dvision {program_version()}",
    }
    write_json(out, args.out)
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
