"""Solve a project and print the camera, vanishing points, 3-D points and measurements
(each with its standard deviation and 95 % interval) as JSON.

Axes absent from the project's "vanishing_lines" are extracted automatically from the image
(unless --no-auto); the JSON's "input" block lists them under "automatic_axes"."""

from __future__ import annotations

import argparse

from ..app.findings import warning_list
from ..app.reference_checks import reference_problems
from .common import EXIT_OK, EXIT_SOLVE, add_force_argument, audit, error, say_problems, write_json
from .measure_photos import with_photos
from .solved import load_and_solve

NAME = "measure"
HELP = "solve a project file and print its measurements as JSON"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument(
        "--json", metavar="OUT", dest="out", help="write the JSON to OUT instead of printing it"
    )
    parser.add_argument(
        "--no-auto",
        action="store_true",
        help="do not extract the lines of axes missing from vanishing_lines "
        "automatically (solve with the lines given only)",
    )
    parser.add_argument(
        "--strict",
        action="store_true",
        help="refuse to measure when the image is missing or differs from the "
        "one the project was made with (default: warn)",
    )
    add_force_argument(parser)


def run(args: argparse.Namespace) -> int:
    solved = load_and_solve(
        args.project,
        NAME,
        no_auto=args.no_auto,
        strict=args.strict,
        output=(args.out, "--json"),
        force=args.force,
        require_ok=False,
    )
    solution = solved.solution
    out = solution.as_dict()
    solution, out = with_photos(solved, solution, out)  # several photos: one adjustment
    # the one list (app.findings): integrity first, then errors, then warnings
    refs = reference_problems(solved.loaded.project, solution)  # implausible references
    out["problems"] = [p.as_dict() for p in warning_list(solved.problems, solution.problems, refs)]
    out["input"] = solved.input_info(schema_history=True)
    write_json(out, args.out)
    audit(
        NAME,
        loaded=solved.loaded,
        solution=out,
        automatic_axes=solved.automatic_axes,
        outputs=[args.out] if args.out and args.out != "-" else [],
    )
    if not solution.ok:
        errors = [p for p in solution.problems if p.severity == "error"]
        first, more = errors[0], ""
        if len(errors) > 1:
            more = f' (and {len(errors) - 1} more; see "problems" in the JSON)'
        error(NAME, (f"{first.where}: " if first.where else "") + first.message + more)
        return EXIT_SOLVE
    say_problems(NAME, [p for p in solution.problems if p.severity == "warning"])
    return EXIT_OK
