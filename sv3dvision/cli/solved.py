"""Load a project, fill missing vanishing lines automatically (as ``measure`` does) and solve:
what ``export`` and ``report`` share."""
from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from ..core.problems import Problem
from ..core.solve import Solution
from ..io.project import LoadedProject, ProjectError, load_project
from ..model.autolines import missing_axes
from ..model.controller import Controller
from ..resources import ResourceError
from .common import CommandError, solve_guarded, warning


@dataclass
class Solved:
    loaded: LoadedProject
    solution: Solution
    automatic_axes: list[str] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)

    @property
    def image_rgb(self) -> np.ndarray | None:
        """The photo (H, W, 3) uint8 RGB, or None when it cannot be read."""
        if self.loaded.image is None:
            return None
        return cv2.cvtColor(self.loaded.image.bgr(), cv2.COLOR_BGR2RGB)

    def input_info(self) -> dict:
        img = self.loaded.image
        p = self.loaded.project
        return {"project": str(self.loaded.path), "image": p.image.path,
                "image_sha256_recorded": p.image.sha256,
                "image_sha256_found": None if img is None else img.sha256,
                "image_verified": img is not None and img.sha256 == p.image.sha256,
                "automatic_axes": self.automatic_axes}


def load_and_solve(path: str, command: str, *, no_auto: bool = False) -> Solved:
    """Raises CommandError (one line) for unusable input; prints the load warnings."""
    from .measure import extract_missing_lines  # the same automatic lines as `measure`
    try:
        loaded = load_project(path)
    except (ProjectError, ResourceError) as err:
        raise CommandError(str(err)) from None
    for w in loaded.warnings:
        warning(command, f"{w.where}: {w.message}" if w.where else w.message)
    project = loaded.project
    if not project.image.width or not project.image.height:
        raise CommandError("image.path: the image cannot be read and the project does not record "
                           "its size (image.width, image.height)")
    automatic, problems = [], list(loaded.warnings)
    if missing_axes(project) and not no_auto:
        automatic, auto_problems = extract_missing_lines(project, loaded.image)
        problems += auto_problems
        for p in auto_problems:
            warning(command, (f"{p.where}: " if p.where else "") + p.message)
    solution = solve_guarded(lambda: Controller(project)).solution
    if not solution.ok:
        first = next(p for p in solution.problems if p.severity == "error")
        raise CommandError(f"the project does not solve: {(first.where + ': ') if first.where else ''}"
                           f"{first.message}", exit_code=1)
    return Solved(loaded, solution, automatic, problems)
