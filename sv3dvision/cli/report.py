"""Write the court report of a project as PDF (content: :mod:`sv3dvision.app.report`;
layout: :mod:`sv3dvision.ui.report_pdf`, the one module of ``ui`` the command line uses,
because the PDF is laid out by Qt's QTextDocument).

``--strict`` refuses (exit 2, one line) when the photo is missing or is not the file the
project was made with, as ``measure --strict`` does. Runs without a display (Qt's offscreen
platform is used when no display is set)."""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import sys

from .common import (
    EXIT_OK,
    CommandError,
    add_force_argument,
    add_lang_argument,
    audit,
    checked_output_file,
)

NAME = "report"
HELP = "write the measurement report of a project as PDF"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("out", metavar="OUT.pdf", help="the PDF to write")
    parser.add_argument("--case", default="", metavar="ID", help="case identifier")
    parser.add_argument("--title", default="", metavar="T", help="report title")
    parser.add_argument("--examiner", default="", metavar="NAME", help="examiner's name")
    parser.add_argument(
        "--organisation",
        default="",
        metavar="ORG",
        help="the examiner's organisation (laboratory, unit)",
    )
    parser.add_argument(
        "--no-auto",
        action="store_true",
        help="do not extract missing vanishing lines automatically",
    )
    parser.add_argument(
        "--strict",
        action="store_true",
        help="refuse to write the report when the image is missing or differs "
        "from the one the project was made with (default: a boxed warning "
        "on page 1)",
    )
    add_lang_argument(parser)
    add_force_argument(parser)


def _headless() -> None:
    """Qt needs a platform plugin; without a display use the offscreen one."""
    if os.environ.get("QT_QPA_PLATFORM"):
        return
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        os.environ["QT_QPA_PLATFORM"] = "offscreen"


def run(args: argparse.Namespace) -> int:
    from ..app.report import CaseInfo, audit_entry_id, report_of_loaded, strict_refusal
    from .solved import load_and_solve

    solved = load_and_solve(args.project, NAME, no_auto=args.no_auto)
    project = solved.loaded.project
    out = checked_output_file(
        args.out, "OUT.pdf", args.force, project_file=solved.loaded.path, image=project.image.path
    )
    if args.strict and (why := strict_refusal(solved.problems)):
        raise CommandError(why)
    _headless()
    from ..ui.report_pdf import printable_width_px, use_language, write_pdf

    use_language(args.lang)

    when = _dt.datetime.now().astimezone()
    content = report_of_loaded(
        solved.loaded,
        solved.solution,
        CaseInfo(args.case, args.title, args.examiner, args.organisation),
        problems=solved.problems,
        no_auto=args.no_auto,
        automatic_axes=solved.automatic_axes,
        when=when,
        figure_width_px=printable_width_px(),
    )
    try:
        write_pdf(content, out)
    except OSError as err:
        raise CommandError(f"{args.out}: cannot write ({err.strerror or err})") from None
    print(out)
    audit(
        NAME,
        loaded=solved.loaded,
        solution=solved.solution.as_dict(),
        outputs=[out],
        case=args.case,
        examiner=args.examiner,
        organisation=args.organisation,
        automatic_axes=solved.automatic_axes,
        entry_id=audit_entry_id(when),
    )
    return EXIT_OK
