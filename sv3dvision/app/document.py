"""A document: a photo or a project, opened, its missing lines filled, solved, saved.

The use cases the command line and the window share, each written once:

* :func:`open_document` -- a photo or a project file, told apart by the suffix
  (:func:`open_project`, :func:`open_photo`);
* :func:`fill_missing_lines` -- automatic lines for the axes the project leaves out;
* :func:`solve` and :func:`solve_document` -- the solution (after filling the lines);
* :func:`input_block` -- where the numbers came from (the JSON's ``"input"``);
* :func:`save_project_file` -- the project, atomically, never over the photo.

Errors: a user error (a file that cannot be read, an output that would replace an input, a
solver that stopped) raises :class:`DocumentError` with a one-line message naming the file or
the field. Everything else the user must see is data: :attr:`Document.warnings` (the photo
is missing, changed or unreadable), :attr:`Solved.problems`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.auto import AutoParams, analyze_image
from ..core.problems import GeometryError, Problem
from ..io.image import ImageError, ImageFile
from ..io.project import ProjectError, load_project, new_project, save_project
from ..model.autolines import apply_auto_lines, missing_axes
from ..model.project import Project, camera_prior
from ..resources import ResourceError
from ..version import program_version

if TYPE_CHECKING:
    from ..core.solve import Solution

PROJECT_SUFFIX = ".json"
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".tif", ".tiff", ".bmp", ".webp")

# "input" (unusable input: the command line exits 2) or "solve" (the solver stopped: exit 1)
INPUT, SOLVE = "input", "solve"


class DocumentError(Exception):
    """A user error: a one-line message (white space folded) and its ``kind``, INPUT or
    SOLVE."""

    def __init__(self, message: str, kind: str = INPUT):
        super().__init__(" ".join(str(message).split()))
        self.kind = kind


@dataclass
class Document:
    """An opened photo or project.

    project : the inputs (image reference, lines, points, references, known camera values).
    path : the project file as given (not resolved), or None for a photo opened as a new
        project.
    image : the photo read from disk, or None when it cannot be read (see ``warnings``).
    warnings : what the user must see about the photo (missing, changed, unreadable); they
        do not stop the document from opening.
    migrated_from : schema versions the file was upgraded from (empty: current version).
    """

    project: Project
    path: Path | None = None
    image: ImageFile | None = None
    warnings: list[Problem] = field(default_factory=list)
    migrated_from: list[int] = field(default_factory=list)


# --- open ------------------------------------------------------------------------------


def open_project(path: str | os.PathLike[str]) -> Document:
    """The project file at ``path``, with its photo read and checked against the SHA-256 it
    records (a photo missing or changed is a warning, not an error).

    Raises DocumentError: the file cannot be read, is not a valid project, or the program's
    own resources (the schema) are missing."""
    try:
        loaded = load_project(path)
    except (ProjectError, ResourceError) as err:
        raise DocumentError(str(err)) from None
    return Document(
        loaded.project, loaded.path, loaded.image, list(loaded.warnings), list(loaded.migrated_from)
    )


def open_photo(path: str | os.PathLike[str]) -> Document:
    """A new project for the photo at ``path`` (its absolute path, SHA-256 and size recorded).

    Raises DocumentError: the photo cannot be read or decoded."""
    try:
        project, image = new_project(path)
    except (ImageError, OSError) as err:
        raise DocumentError(str(err)) from None
    return Document(project, None, image)


def open_document(path: str | os.PathLike[str]) -> Document:
    """A project file (``.json``, :func:`open_project`) or a photo (anything else,
    :func:`open_photo`): "open a photo or a project" of the window and ``analyze``.

    Raises DocumentError as those do."""
    if Path(path).suffix.lower() == PROJECT_SUFFIX:
        return open_project(path)
    return open_photo(path)


# --- fill the missing lines, solve -----------------------------------------------------


def fill_missing_lines(
    project: Project, image: ImageFile | None, *, seed: int = 0
) -> tuple[list[str], list[Problem]]:
    """Fill the axes ``project`` leaves out of its vanishing lines with automatic lines
    (core.auto, seed 0 by default, so the result is reproducible); lines the user drew are
    never replaced. Edits ``project`` in place.

    Returns the axes filled and the problems to show (warnings: no photo to extract from,
    the extraction's own problems, axes for which nothing was found). Never raises."""
    missing = missing_axes(project)
    if image is None:
        return [], [
            Problem(
                "auto_lines_unavailable",
                f"no lines for {', '.join(missing)} and the image cannot be read to extract them",
                "vanishing_lines",
                "warning",
            )
        ]
    try:
        gray = image.gray()
    except ImageError as err:
        return [], [Problem("auto_lines_unavailable", str(err), "vanishing_lines", "warning")]
    result = analyze_image(gray, camera_prior(project), AutoParams(seed=seed))
    filled = apply_auto_lines(project, result)
    problems = [
        Problem(p.code, f"automatic lines: {p.message}", p.where, "warning")
        for p in result.problems
    ]
    left = [a for a in missing if a not in filled]
    if left:
        problems.append(
            Problem(
                "auto_lines_missing",
                f"no lines found automatically for {', '.join(left)}",
                "vanishing_lines",
                "warning",
            )
        )
    return filled, problems


def solve(project: Project, image: ImageFile | None = None) -> Solution:
    """The solution of ``project`` as it stands (what the window's controller computes,
    with the solver of :func:`~sv3dvision.app.lens.document_solver`: a project that
    states no lens is solved with the lens of its photo ``image``, with σ and a warning);
    the solver's own failures are in ``Solution.problems`` (``ok`` False).

    Raises DocumentError: the inputs cannot be solved at all (no image size; kind INPUT), or
    a geometry error escaped the solver (kind SOLVE): it is meant to return such cases as
    problems, so this is a program error to report, in words."""
    # imported here: the solver pulls in scipy.stats (~0.7 s), which need not delay a window
    from ..model.controller import Controller
    from .lens import document_solver

    try:
        controller = Controller(project, solver=document_solver(image))
    except GeometryError as err:
        raise DocumentError(
            f"the solver stopped on a case it does not handle ({err}); nothing "
            "was measured. Please report this with the project file",
            SOLVE,
        ) from None
    if controller.solution is None:  # the inputs stop it before the solver (no image size)
        first = controller.input_problems[0]
        raise DocumentError(f"{first.where}: {first.message}" if first.where else first.message)
    return controller.solution


@dataclass
class Solved:
    """A document solved by :func:`solve_document`.

    loaded : the document (its project now holds the automatic lines too).
    solution : the solution (``ok`` False with error problems when it did not solve).
    automatic_axes : the axes whose lines were extracted automatically.
    line_problems : the automatic extraction's problems (warnings).
    """

    loaded: Document
    solution: Solution
    automatic_axes: list[str] = field(default_factory=list)
    line_problems: list[Problem] = field(default_factory=list)

    @property
    def problems(self) -> list[Problem]:
        """The document's warnings, then the automatic lines' (before the solution's own)."""
        return [*self.loaded.warnings, *self.line_problems]

    @property
    def image_rgb(self) -> np.ndarray | None:
        """The photo (H, W, 3) uint8 RGB, or None when it cannot be read."""
        if self.loaded.image is None:
            return None
        return np.ascontiguousarray(self.loaded.image.bgr()[..., ::-1])

    def input_info(self, *, schema_history: bool = False) -> dict[str, Any]:
        """The ``"input"`` block of this solve (:func:`input_block`); ``schema_history`` adds
        the schema versions the file was upgraded from (``measure``'s JSON has them)."""
        doc = self.loaded
        return input_block(
            doc.project,
            doc.image,
            doc.path,
            migrated_from=doc.migrated_from if schema_history else None,
            automatic_axes=self.automatic_axes,
        )


NO_SIZE = (
    "image.path: the image cannot be read and the project does not record its size "
    "(image.width, image.height), so nothing can be measured"
)


def solve_document(document: Document, *, auto: bool = True) -> Solved:
    """Fill the missing lines (unless ``auto`` is False; :func:`fill_missing_lines`) and
    solve (:func:`solve`, a project stating no lens with its photo's): what ``measure``,
    ``export`` and ``report`` compute.

    Raises DocumentError: the photo cannot be read and its size is not recorded (kind
    INPUT), or the solver stopped (kind SOLVE). A solution that is not ``ok`` is returned."""
    project = document.project
    if not project.image.width or not project.image.height:
        raise DocumentError(NO_SIZE)
    automatic: list[str] = []
    problems: list[Problem] = []
    if auto and missing_axes(project):
        automatic, problems = fill_missing_lines(project, document.image)
    return Solved(document, solve(project, document.image), automatic, problems)


# --- provenance --------------------------------------------------------------------------


def input_block(
    project: Project,
    image: ImageFile | None,
    project_path: str | os.PathLike[str] | None,
    *,
    migrated_from: list[int] | None = None,
    automatic_axes: list[str] | None = None,
    unsaved_changes: bool | None = None,
) -> dict[str, Any]:
    """Where the numbers came from: the JSON's ``"input"`` block (measure, the JSON export,
    the window's exports).

    Keys, in order: ``project`` (the project file, None for a photo not saved yet),
    ``image`` (the path the project records), ``image_sha256_recorded``,
    ``image_sha256_found`` (None: the photo cannot be read), ``image_verified`` (found and
    equal to the recorded one); then, each only when given, ``migrated_from_schema_versions``,
    ``automatic_axes``, ``unsaved_changes``; last ``program`` (name and version)."""
    found = None if image is None else image.sha256
    out: dict[str, Any] = {
        "project": None if project_path is None else str(project_path),
        "image": project.image.path,
        "image_sha256_recorded": project.image.sha256,
        "image_sha256_found": found,
        "image_verified": found is not None and found == project.image.sha256,
    }
    optional: tuple[tuple[str, Any], ...] = (
        ("migrated_from_schema_versions", migrated_from),
        ("automatic_axes", automatic_axes),
        ("unsaved_changes", unsaved_changes),
    )
    for key, value in optional:
        if value is not None:
            out[key] = value
    out["program"] = f"sv3dvision {program_version()}"
    return out


# --- save --------------------------------------------------------------------------------


def refuse_overwrite(
    out: str | os.PathLike[str] | None,
    option: str | None,
    **protected: str | os.PathLike[str] | None,
) -> None:
    """The output rule (:func:`sv3dvision.app.outputs.plan_outputs`) for one output that may
    replace a file (a save): never one of the ``protected`` inputs (``image=``, ...), a
    folder or a missing folder. ``out`` None or "-" (stdout) is never refused.

    Raises DocumentError "[OPTION ]OUT: refusing to overwrite the image (...)"."""
    if out is None or str(out) == "-":
        return
    from .outputs import OutputRefused, plan_outputs

    shields = {what.replace("_", " "): path for what, path in protected.items()}
    try:
        plan_outputs([out], shields, force=True)
    except OutputRefused as err:
        raise DocumentError(f"{option} {err}" if option else str(err)) from None


def save_project_file(
    project: Project, path: str | os.PathLike[str], *, option: str | None = None
) -> Path:
    """Write ``project`` to ``path`` atomically (a project that would not load again is
    refused, so a file on disk is always valid); never over its photo. ``option`` names
    the path in the refusal (``--project``). Returns the path.

    Raises DocumentError: the path is the photo, the project is invalid, or the file cannot
    be written."""
    refuse_overwrite(path, option, image=project.image.path)
    try:
        save_project(project, path)
    except (ProjectError, OSError, ValueError) as err:
        raise DocumentError(str(err)) from None
    return Path(path)
