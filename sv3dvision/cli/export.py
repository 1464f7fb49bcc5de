"""Export the solved scene: 3-D models (VRML 2.0, glTF/GLB, OBJ+MTL, PLY) with faces textured
from the photo, or tables (CSV of the measurements, JSON of the whole solution).

The faces are proposed from the solution (the floor, the main walls, the area measurements'
polygons) until the project file records faces of its own. Textures are written beside the
output file (``<OUT stem>_<face>.png``; an OBJ's .mtl too). Every file is checked before
anything is written: never over the project file or the photo, an existing file only with
--force; the set is written whole or not at all."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..app.export import FORMATS, LEVELS  # the one format table (the window's too)
from .common import EXIT_OK, CommandError, add_force_argument, audit, checked_output_file, warning

NAME = "export"
HELP = "export the solved scene (wrl, glb, gltf, obj, ply) or its tables (csv, json)"
__all__ = ["FORMATS", "LEVELS", "NAME", "HELP", "add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("out", metavar="OUT", help="output file")
    parser.add_argument(
        "--format", choices=FORMATS, default=None, help="output format (default: from OUT's suffix)"
    )
    parser.add_argument(
        "--level",
        choices=LEVELS,
        default="textured",
        help="3-D formats: wireframe, shaded (photo colours) or textured (default)",
    )
    parser.add_argument(
        "--px-per-m",
        type=float,
        default=None,
        metavar="S",
        help="texture resolution in texels per metre (default: the photo's "
        "own resolution on each face, at most 2048 texels a side)",
    )
    parser.add_argument(
        "--no-auto",
        action="store_true",
        help="do not extract missing vanishing lines automatically",
    )
    add_force_argument(parser)


def run(args: argparse.Namespace) -> int:
    from ..app.export import ExportRefused, export_contents, format_of, write_export
    from ..app.outputs import OutputRefused

    try:
        fmt = format_of(args.out, args.format)
    except ExportRefused as err:
        raise CommandError(str(err)) from None
    if args.px_per_m is not None and not args.px_per_m > 0:
        raise CommandError("--px-per-m must be positive")
    from .solved import load_and_solve

    solved = load_and_solve(args.project, NAME, no_auto=args.no_auto)
    project = solved.loaded.project
    protected = {"project file": solved.loaded.path, "image": project.image.path}
    out = checked_output_file(
        args.out, "OUT", args.force, **{k.replace(" ", "_"): v for k, v in protected.items()}
    )
    try:
        contents, warnings = export_contents(
            project,
            solved.solution,
            solved.image_rgb if args.level != "wireframe" else None,
            fmt,
            args.level,
            out,
            input_info=solved.input_info(),
            title=Path(project.image.path).name,
            px_per_m=args.px_per_m or "auto",
        )
        for w in warnings:
            warning(NAME, w)
        files = write_export(contents, protected, force=args.force)
    except ExportRefused as err:
        raise CommandError(str(err)) from None
    except OutputRefused as err:  # a side file (texture, .mtl): its message names it
        raise CommandError(str(err)) from None
    except OSError as err:
        raise CommandError(
            f"{args.out}: cannot write ({err.strerror or err}); nothing was written"
        ) from None
    for f in files:
        print(f)
    audit(
        NAME,
        loaded=solved.loaded,
        solution=solved.solution.as_dict(),
        outputs=files,
        format=fmt,
        level=args.level,
        automatic_axes=solved.automatic_axes,
    )
    return EXIT_OK
