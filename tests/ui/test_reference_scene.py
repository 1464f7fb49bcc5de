"""The scale references in the 3-D scene: a line between the two solved points and the
length as a callout, in the display unit."""

from __future__ import annotations

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

from sv3dvision.app import presentation  # noqa: E402
from sv3dvision.app.document import solve  # noqa: E402
from sv3dvision.io.project import load_project  # noqa: E402
from sv3dvision.resources import resource_path  # noqa: E402
from sv3dvision.ui import scene3d  # noqa: E402


def test_the_reference_is_in_the_scene_with_its_length():
    project = load_project(resource_path("samples", "room.project.json"), with_image=False).project
    solution = solve(project)
    presentation.set_display_unit("cm")
    try:
        items = {i.name: i for i in scene3d.build_scene(project, solution, None, "wireframe")}
    finally:
        presentation.set_display_unit("m")
    line = items["reference:0"].dataset
    X = scene3d.solved_points(solution)
    ends = np.array([X["door_open_BL"], X["door_open_BR"]])
    assert np.allclose(line.points, ends)
    assert np.linalg.norm(ends[1] - ends[0]) == pytest.approx(0.8647, abs=1e-6)
    label = items["labels:references"]
    assert label.kwargs["labels"] == ["ref 86.47 ± 0.20 cm"] and label.kwargs["callout"]
