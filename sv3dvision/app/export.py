"""Exports of a solved project, for the command line and the window alike: the format table,
the dispatch to the io writers, and the one refusal type.

An export is built in memory first (:func:`export_contents`: every file as (path, bytes),
the model last), then its whole plan is checked (:func:`sv3dvision.app.outputs.plan_outputs`:
never over the photo or the project, an existing file only with ``force``), then written as
one set (:func:`sv3dvision.io.atomic.write_files`: all or nothing). Side files (textures,
the .mtl) go beside OUT with symbolic links followed, so a model's relative texture URLs
hold wherever a link points.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..io.atomic import STREAM, output_kind, resolved
from ..io.export_scene import ExportError
from .outputs import OutputRefused, Protected, plan_outputs, write_files

if TYPE_CHECKING:
    from ..core.faces import Face
    from ..core.solve import Solution
    from ..model.project import Project

FORMATS = ("wrl", "glb", "gltf", "obj", "ply", "csv", "json")
TABLE_FORMATS = ("csv", "json")
LEVELS = ("wireframe", "shaded", "textured")


class ExportRefused(Exception):
    """The export cannot be made; the message is one line for the user."""


def format_of(out: str | Path, fmt: str | None = None) -> str:
    """``fmt``, else OUT's suffix; ExportRefused when it is not one of :data:`FORMATS`."""
    fmt = fmt or Path(out).suffix.lower().lstrip(".")
    if fmt not in FORMATS:
        raise ExportRefused(
            f"OUT {out}: unknown format {fmt!r}; use --format ({', '.join(FORMATS)})"
        )
    return fmt


def check_solution(solution: Solution | None, fmt: str) -> None:
    """Refuse (ExportRefused) what has nothing to export: no solve, a failed solve, or a 3-D
    format without a metric camera."""
    if solution is None:
        raise ExportRefused("there is no solution yet (wait for the solve to finish)")
    if not solution.ok:
        first = next((p for p in solution.problems if p.severity == "error"), None)
        where = f"{first.where}: " if first and first.where else ""
        why = f"{where}{first.message if first else ''}"
        raise ExportRefused(f"the project does not solve: {why}")
    if fmt not in TABLE_FORMATS and (solution.camera is None or solution.camera.C is None):
        raise ExportRefused(
            "the solution has no camera position (add a reference distance): "
            "there is no metric scene to export"
        )


def export_contents(
    project: Project,
    solution: Solution,
    image_rgb: np.ndarray | None,
    fmt: str,
    level: str | None,
    out: str | Path,
    *,
    faces: list[Face] | None = None,
    input_info: dict[str, Any] | None = None,
    title: str = "",
    px_per_m: float | str | None = "auto",
) -> tuple[list[tuple[Path, bytes]], list[str]]:
    """Every file of the export ``fmt`` of ``solution`` to ``out`` as (path, bytes), the
    model last, and the warnings (faces skipped). Writes nothing.

    image_rgb : (H, W, 3) uint8 RGB photo, or None. faces : core Faces, or None for the
    project's (or the proposed ones). A device or FIFO as OUT takes a single-file export
    only (the side files would land beside /dev/null). Raises ExportRefused."""
    check_solution(solution, fmt)
    stream = output_kind(out) == STREAM
    # side files beside what a link points to (else OUT as given: the names printed are the
    # user's)
    base = resolved(out) if not stream and os.path.islink(out) else Path(out)
    if fmt in TABLE_FORMATS:
        from ..io.export_tables import csv_files, json_files

        if fmt == "json":
            return json_files(solution, base, input_info), []
        # level "locale": the user's decimal separator (";" between cells when it is ",")
        from .translate import decimal_point

        labels = {m.id: m.label for m in project.measurements}
        point = decimal_point() if level == "locale" else "."
        return csv_files(solution, base, labels, point), []
    level = level or "textured"
    if level not in LEVELS:
        raise ExportRefused(f"level {level!r}: must be one of {', '.join(LEVELS)}")
    image = image_rgb if level != "wireframe" else None
    if level == "textured" and image is None:
        raise ExportRefused(
            "a textured export needs the photo, which cannot be read "
            "(use the shaded or wireframe level)"
        )
    from ..io.export_scene import build_export_scene

    try:
        scene = build_export_scene(
            project, solution, image, faces=faces, level=level, px_per_m=px_per_m
        )
    except ExportError as err:
        raise ExportRefused(str(err)) from None
    warnings = [f"{p.where}: {p.message}" for p in scene.problems]
    if fmt == "wrl":
        from ..io.export_vrml import vrml_files

        files = vrml_files(scene, base, title=title)
    elif fmt in ("glb", "gltf"):
        from ..io.export_gltf import gltf_files

        files = gltf_files(scene, base, binary=fmt == "glb")
    elif fmt == "obj":
        from ..io.export_mesh import obj_files

        files = obj_files(scene, base)
    else:
        from ..io.export_mesh import ply_files

        files = ply_files(scene, base)
    if stream and len(files) > 1:
        raise ExportRefused(
            f"{out}: is a device or FIFO, and this export writes "
            f"{len(files) - 1} file(s) beside it ({files[0][0].name}); "
            "give a file name"
        )
    return files, warnings


def write_export(
    files: list[tuple[Path, bytes]], protected: Protected = (), force: bool = False
) -> list[Path]:
    """Check the plan of ``files`` (:func:`plan_outputs`; an export never replaces a project
    file) and write them as one set. Raises
    OutputRefused / OutputExists before anything is written, OSError when writing fails
    (then nothing of the set is in place)."""
    plan_outputs([p for p, _ in files], protected, force, keep_projects=True)
    return write_files(files)


__all__ = [
    "FORMATS",
    "LEVELS",
    "TABLE_FORMATS",
    "ExportRefused",
    "OutputRefused",
    "check_solution",
    "export_contents",
    "format_of",
    "write_export",
]
