"""The bundled sample room, solved once per test session, for the export tests."""

from __future__ import annotations

import functools

import cv2
import numpy as np

from sv3dvision.io.project import load_project
from sv3dvision.model.controller import Controller

SAMPLE = "resources/samples/room.project.json"


@functools.cache
def solved_sample():
    """(loaded project, solution, photo as RGB) of the bundled sample."""
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / SAMPLE
    loaded = load_project(path)
    solution = Controller(loaded.project).solution
    assert solution.ok, solution.problems
    rgb = cv2.cvtColor(loaded.image.bgr(), cv2.COLOR_BGR2RGB)
    return loaded, solution, rgb


@functools.cache
def sample_scene(level: str = "textured", px_per_m: float = 150.0):
    from sv3dvision.io.export_scene import build_export_scene

    loaded, solution, rgb = solved_sample()
    return build_export_scene(loaded.project, solution, rgb, level=level, px_per_m=px_per_m)


def projected(solution, X: np.ndarray) -> np.ndarray:
    """Undistorted pixels of world points under the solved camera."""
    from sv3dvision.core.points import project_points

    cam = solution.camera
    return project_points(np.asarray(X, float), cam.K, cam.R, cam.C)
