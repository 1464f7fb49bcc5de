"""Calibrate a camera from photos of a chessboard and write a camera profile.

sv3dvision calibrate PHOTOS... --board 9x6 --square 25mm --out CAMERA.json
sv3dvision calibrate PHOTOS... --board charuco:7x5 --square 30mm --marker 22mm --out CAMERA.json

A chessboard is given by its inner corners (columns x rows), a ChArUco board by its squares
(columns x rows, OpenCV's layout) with the side of a marker and the ArUco dictionary
(--dictionary, default DICT_4X4_50); both with the side of a square with its unit (mm, cm or
m). Every photo must have the same size and show the whole chessboard (a ChArUco board may
be seen in part); a photo where the board is not found is listed in the profile as not
used. The profile holds the
focal length, principal point, k1, k2 and their covariance, the RMS of the corners, the
board and the photos with their SHA-256 (resources/docs/camera-profile.md). A summary is
printed on stdout.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from ..core.chessboard import calibrate_from_views, find_charuco, find_chessboard
from ..core.problems import GeometryError
from ..io.camera_profile import ProfilePhoto, profile_from_estimate, save_camera_profile
from ..io.image import ImageError, read_image
from .common import EXIT_OK, CommandError, add_force_argument, audit, checked_output_file, warning

NAME = "calibrate"
HELP = "calibrate a camera from chessboard photos and write a camera profile"
UNITS_M = {"mm": 1e-3, "cm": 1e-2, "m": 1.0}
# a photo whose corners fit this many times worse than the median is named in a warning
VIEW_RMS_WARNING_RATIO = 3.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("photos", nargs="+", metavar="PHOTO", help="photos of the board")
    parser.add_argument(
        "--board",
        required=True,
        metavar="COLSxROWS",
        help="inner corners of a chessboard, e.g. 9x6, or charuco:COLSxROWS "
        "(squares of a ChArUco board)",
    )
    parser.add_argument(
        "--square",
        required=True,
        metavar="SIZE",
        help="side of a square with its unit, e.g. 25mm, 2.5cm, 0.025m",
    )
    parser.add_argument("--marker", metavar="SIZE", help="ChArUco: side of a marker, e.g. 22mm")
    parser.add_argument(
        "--dictionary",
        default="DICT_4X4_50",
        help="ChArUco: OpenCV's ArUco dictionary (default DICT_4X4_50)",
    )
    parser.add_argument(
        "--out", required=True, metavar="CAMERA.json", help="the camera profile to write"
    )
    add_force_argument(parser)


def parse_board(text: str) -> tuple[str, tuple[int, int]]:
    """``"9x6"`` -> ("chessboard", (9, 6)) inner corners; ``"charuco:7x5"`` -> ("charuco",
    (7, 5)) squares; each at least 2."""
    m = re.fullmatch(r"\s*(charuco:)?\s*(\d+)\s*[xX×]\s*(\d+)\s*", text)
    if not m or int(m[2]) < 2 or int(m[3]) < 2:
        raise CommandError(
            f"--board {text}: expected COLSxROWS (inner corners, e.g. 9x6) or "
            "charuco:COLSxROWS (squares)"
        )
    return ("charuco" if m[1] else "chessboard"), (int(m[2]), int(m[3]))


def parse_square(text: str, option: str = "--square") -> float:
    """``"25mm"`` -> 0.025 (metres). The unit is required: a bare number is ambiguous."""
    m = re.fullmatch(r"\s*([0-9]*\.?[0-9]+(?:[eE][-+]?\d+)?)\s*(mm|cm|m)\s*", text)
    if not m:
        raise CommandError(f"{option} {text}: expected a length with its unit, e.g. 25mm")
    value = float(m[1]) * UNITS_M[m[2]]
    if not value > 0:
        raise CommandError(f"{option} {text}: must be positive")
    return value


def _board(args: argparse.Namespace) -> tuple[dict[str, Any], Callable[[Any], Any]]:
    """The profile's ``board`` and the detector of one grey photo for the options."""
    kind, size = parse_board(args.board)
    square = parse_square(args.square)
    if kind == "chessboard":
        if args.marker is not None:
            raise CommandError("--marker: only for a ChArUco board (--board charuco:COLSxROWS)")
        return (
            {"kind": kind, "inner_corners": list(size), "square_m": square},
            lambda gray: find_chessboard(gray, size),
        )
    if args.marker is None:
        raise CommandError("--board charuco: needs --marker (the side of a marker, e.g. 22mm)")
    marker = parse_square(args.marker, "--marker")
    if marker >= square:
        raise CommandError("--marker: a marker must be smaller than a square")
    if not re.fullmatch(r"DICT_[A-Z0-9_]+", args.dictionary) or not isinstance(
        getattr(cv2.aruco, args.dictionary, None), int
    ):
        raise CommandError(
            f"--dictionary {args.dictionary}: not an OpenCV ArUco dictionary "
            "(e.g. DICT_4X4_50, DICT_5X5_100)"
        )
    return (
        {
            "kind": kind,
            "squares": list(size),
            "square_m": square,
            "marker_m": marker,
            "dictionary": args.dictionary,
        },
        lambda gray: find_charuco(gray, size, square, marker, args.dictionary),
    )


def run(args: argparse.Namespace) -> int:
    board, find = _board(args)
    paths = [Path(p) for p in args.photos]
    # the output rule (app.outputs): never a photo, an existing file only with --force
    out = checked_output_file(args.out, "--out", args.force, **{f"photo {p}": p for p in paths})
    views, photos, sizes = [], [], set()
    for path in paths:
        try:
            image = read_image(path)
        except ImageError as err:
            raise CommandError(str(err)) from None
        view = find(np.ascontiguousarray(image.gray()))
        if view is None:
            why = f"the {args.board} board was not found" + (
                " whole" if board["kind"] == "chessboard" else ""
            )
            photos.append(ProfilePhoto(str(path.resolve()), image.sha256, False, None, why))
            warning(NAME, f"{path}: {why}; photo not used")
            continue
        sizes.add((view.width, view.height))
        views.append(view)
        photos.append(ProfilePhoto(str(path.resolve()), image.sha256, True))
    if len(sizes) > 1:
        raise CommandError(
            "the photos have different sizes "
            f"({', '.join(f'{w}x{h}' for w, h in sorted(sizes))}); "
            "a profile is for one size"
        )
    if len(views) < 3:
        raise CommandError(
            f"the board was found on {len(views)} photo(s); a calibration needs "
            "at least 3 (better 10 or more, at various angles)"
        )
    try:
        estimate = calibrate_from_views(views, board.get("inner_corners"), board["square_m"])
    except GeometryError as err:
        raise CommandError(str(err)) from None
    used = [p for p in photos if p.used]
    for p, rms in zip(used, estimate.view_rms_px):
        p.rms_px = rms
    median = float(np.median(estimate.view_rms_px))
    for p in used:
        if p.rms_px is not None and p.rms_px > VIEW_RMS_WARNING_RATIO * median:
            warning(
                NAME,
                f"{p.path}: its corners fit {p.rms_px:.2f} px RMS against a median of "
                f"{median:.2f} px; check the photo (blur, a bent board)",
            )
    width, height = sizes.pop()
    profile = profile_from_estimate(estimate, width, height, board, photos)
    try:
        save_camera_profile(profile, out)
    except OSError as err:
        raise CommandError(f"{out}: cannot write the profile ({err.strerror or err})") from None
    s = profile.sigmas
    print(
        f"{len(used)} of {len(photos)} photos used, {width}x{height}, "
        f"RMS {profile.rms_px:.3f} px\n"
        f"f  = {profile.focal_px:.2f} ± {s[0]:.2f} px\n"
        f"cx = {profile.principal_point[0]:.2f} ± {s[1]:.2f} px, "
        f"cy = {profile.principal_point[1]:.2f} ± {s[2]:.2f} px\n"
        f"k1 = {profile.k1:.5f} ± {s[3]:.5f}, k2 = {profile.k2:.5f} ± {s[4]:.5f}\n"
        f"written to {out}"
    )
    audit(
        NAME,
        outputs=[str(out)],
        photos=[{"path": p.path, "sha256": p.sha256, "used": p.used} for p in photos],
    )
    return EXIT_OK
