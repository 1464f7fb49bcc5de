"""Export the solved scene: 3-D models (VRML 2.0, glTF/GLB, OBJ+MTL, PLY) with faces textured
from the photo, or tables (CSV of the measurements, JSON of the whole solution).

The faces are proposed from the solution (the floor, the main walls, the area measurements'
polygons) until the project file records faces of its own. Textures are written beside the
output file. Nothing is written over the project file or the photo."""
from __future__ import annotations

import argparse
from pathlib import Path

from .common import EXIT_OK, CommandError, audit, checked_output_file, warning

NAME = "export"
HELP = "export the solved scene (wrl, glb, gltf, obj, ply) or its tables (csv, json)"
FORMATS = ("wrl", "glb", "gltf", "obj", "ply", "csv", "json")
LEVELS = ("wireframe", "shaded", "textured")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("project", metavar="PROJECT", help="project file (.json)")
    parser.add_argument("out", metavar="OUT", help="output file")
    parser.add_argument("--format", choices=FORMATS, default=None,
                        help="output format (default: from OUT's suffix)")
    parser.add_argument("--level", choices=LEVELS, default="textured",
                        help="3-D formats: wireframe, shaded (photo colours) or textured "
                             "(default)")
    parser.add_argument("--px-per-m", type=float, default=None, metavar="S",
                        help="texture resolution in texels per metre (default: the photo's "
                             "own resolution on each face, at most 2048 texels a side)")
    parser.add_argument("--no-auto", action="store_true",
                        help="do not extract missing vanishing lines automatically")


def run(args: argparse.Namespace) -> int:
    fmt = args.format or Path(args.out).suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise CommandError(f"OUT {args.out}: unknown format {fmt!r}; use --format "
                           f"({', '.join(FORMATS)})")
    if args.px_per_m is not None and not args.px_per_m > 0:
        raise CommandError("--px-per-m must be positive")
    from ..io.export_scene import ExportError, build_export_scene
    from .solved import load_and_solve
    solved = load_and_solve(args.project, NAME, no_auto=args.no_auto)
    project = solved.loaded.project
    out = checked_output_file(args.out, "OUT", project_file=solved.loaded.path, image=project.image.path)
    try:
        if fmt in ("csv", "json"):
            from ..io.export_tables import write_csv, write_json
            files = (write_csv(solved.solution, out) if fmt == "csv"
                     else write_json(solved.solution, out, solved.input_info()))
        else:
            image = solved.image_rgb if args.level != "wireframe" else None
            if args.level == "textured" and image is None:
                raise CommandError("a textured export needs the photo, which cannot be read "
                                   "(use --level shaded or wireframe)")
            scene = build_export_scene(project, solved.solution, image, level=args.level,
                                       px_per_m=args.px_per_m or "auto")
            for p in scene.problems:
                warning(NAME, f"{p.where}: {p.message}")
            if fmt == "wrl":
                from ..io.export_vrml import write_vrml
                files = write_vrml(scene, out, title=Path(project.image.path).name)
            elif fmt in ("glb", "gltf"):
                from ..io.export_gltf import write_gltf
                files = write_gltf(scene, out, binary=fmt == "glb")
            elif fmt == "obj":
                from ..io.export_mesh import write_obj
                files = write_obj(scene, out)
            else:
                from ..io.export_mesh import write_ply
                files = write_ply(scene, out)
    except ExportError as err:
        raise CommandError(str(err)) from None
    except OSError as err:
        raise CommandError(f"{args.out}: cannot write ({err.strerror or err})") from None
    for f in files:
        print(f)
    audit(NAME, loaded=solved.loaded, solution=solved.solution.as_dict(), outputs=files,
          format=fmt, level=args.level, automatic_axes=solved.automatic_axes)
    return EXIT_OK
