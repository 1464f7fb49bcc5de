"""Write the court report of a project as PDF: case fields, the image's name, size and
SHA-256, date and program version, the photo with the lines and measurements drawn, the
method, the camera with σ, the references, the measurements with σ and 95 % intervals, the
repeated-measurement statistics and every warning.

Runs without a display (Qt's offscreen platform is used when no display is set)."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from .common import EXIT_OK, CommandError, add_force_argument, audit, checked_output_file

NAME = "report"
HELP = "write the measurement report of a project as PDF"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("out", metavar="OUT.pdf", help="the PDF to write")
    parser.add_argument("--case", default="", metavar="ID", help="case identifier")
    parser.add_argument("--title", default="", metavar="T", help="report title")
    parser.add_argument("--examiner", default="", metavar="NAME", help="examiner's name")
    parser.add_argument("--no-auto", action="store_true",
                        help="do not extract missing vanishing lines automatically")
    add_force_argument(parser)


def _headless() -> None:
    """Qt needs a platform plugin; without a display use the offscreen one."""
    if os.environ.get("QT_QPA_PLATFORM"):
        return
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        os.environ["QT_QPA_PLATFORM"] = "offscreen"


def run(args: argparse.Namespace) -> int:
    from ..io.report_content import CaseInfo, ImageInfo, build_report
    from .solved import load_and_solve
    solved = load_and_solve(args.project, NAME, no_auto=args.no_auto)
    project = solved.loaded.project
    out = checked_output_file(args.out, "OUT.pdf", args.force, project_file=solved.loaded.path,
                              image=project.image.path)
    _headless()
    from ..ui.report_pdf import printable_width_px, write_pdf
    img = solved.loaded.image
    info = ImageInfo(Path(project.image.path).name, int(project.image.width), int(project.image.height),
                     project.image.sha256, None if img is None else img.sha256)
    content = build_report(project, solved.solution, None if img is None else img.bgr(), info,
                           CaseInfo(args.case, args.title, args.examiner),
                           figure_width_px=printable_width_px())
    try:
        write_pdf(content, out, footer=args.case or info.file_name)
    except OSError as err:
        raise CommandError(f"{args.out}: cannot write ({err.strerror or err})") from None
    print(out)
    audit(NAME, loaded=solved.loaded, solution=solved.solution.as_dict(), outputs=[out],
          case=args.case, examiner=args.examiner, automatic_axes=solved.automatic_axes)
    return EXIT_OK
