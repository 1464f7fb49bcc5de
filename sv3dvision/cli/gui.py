"""Open the desktop application, optionally on an IMAGE or a PROJECT (.json).

With --screenshot OUT.png it opens the file, lays the window out, renders it, saves a
picture of the whole window and exits (0 when written): for the README and for checks. It
works under xvfb-run and with QT_QPA_PLATFORM=offscreen (chosen automatically when there
is no display).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from .common import CommandError, add_force_argument, add_lang_argument, refuse_overwrite

NAME = "gui"
HELP = "open the desktop application (optionally on an image or a project)"
DOCKS = (
    "lines",
    "auto",
    "geometry",
    "camera",
    "evidence",
    "measurements",
    "view3d",
    "constraint",
    "references",
)


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT, e.g. 1600x1000, got {text!r}"
        ) from None
    if not (320 <= w <= 10000 and 240 <= h <= 10000):
        raise argparse.ArgumentTypeError(f"window size {w}x{h} out of range")
    return w, h


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "input", nargs="?", metavar="IMAGE|PROJECT", help="a photo or a project file (.json)"
    )
    parser.add_argument(
        "--screenshot", metavar="OUT.png", help="save a picture of the window and exit"
    )
    parser.add_argument(
        "--size",
        type=_size,
        default=(1600, 1000),
        metavar="WxH",
        help="window size for --screenshot (default 1600x1000)",
    )
    parser.add_argument(
        "--show", choices=DOCKS, help="with --screenshot: bring this panel to the front"
    )
    parser.add_argument(
        "--geometry", action="store_true", help="with --screenshot: show the geometry overlay"
    )
    parser.add_argument(
        "--select", metavar="AXIS:INDEX", help="with --screenshot: select a line, e.g. X:0"
    )
    add_force_argument(parser)
    add_lang_argument(parser)


def _has_display() -> bool:
    if sys.platform != "linux" or os.environ.get("QT_QPA_PLATFORM"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def run(args) -> int:
    if args.input is not None and not Path(args.input).exists():
        raise CommandError(f"{args.input}: no such file")
    if args.screenshot:
        out = Path(args.screenshot)
        if out.suffix.lower() != ".png":
            raise CommandError(
                f"--screenshot {args.screenshot}: the picture is written as PNG; name it .png"
            )
        refuse_overwrite(args.screenshot, "--screenshot", args.force, input=args.input)
    if not _has_display():
        if not args.screenshot:
            raise CommandError(
                "no display: run it in a desktop session or under xvfb-run "
                "(QT_QPA_PLATFORM=offscreen works for --screenshot)"
            )
        os.environ["QT_QPA_PLATFORM"] = "offscreen"
    try:
        from ..ui.app import main  # Qt only here: the command line starts without it
    except ImportError as err:
        from . import missing_desktop_library

        reason = missing_desktop_library(err) or str(err)
        raise CommandError(f"the desktop application cannot start: {reason}") from None
    return main(
        args.input,
        screenshot=args.screenshot,
        size=args.size,
        show=args.show,
        geometry=args.geometry,
        select=args.select,
        lang=args.lang,
    )
