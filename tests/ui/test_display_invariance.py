"""The display unit changes what the table shows, never its numbers or the solve (issue 14,
item 4; the names and labels are in tests/model/test_invariance.py)."""

from __future__ import annotations

import pytest

from sv3dvision.io.project import load_project
from sv3dvision.model.controller import Controller
from sv3dvision.resources import resource_path

from ..model.test_invariance import _numbers


@pytest.mark.parametrize("unit", ["cm", "mm", "ft", "in"])
def test_the_display_unit_changes_the_texts_only(unit, qtbot):
    """The table's numbers (what CSV copies) and the solve are the same in every display
    unit; only the shown texts change."""
    from sv3dvision.app import presentation
    from sv3dvision.ui.measurement_table import COL, MeasurementTableModel

    project = load_project(resource_path("samples", "room.project.json"), with_image=False).project
    project.image.width, project.image.height = 1920, 1080
    c = Controller(project)
    model = MeasurementTableModel(c)
    before = [(r.value, r.sigma, r.ci95) for r in model.rows]
    csv_before = model.csv_text()
    text_before = model.index(0, COL["value"]).data()
    try:
        presentation.set_display_unit(unit)
        c.solve()  # the table refreshes from a new solve
        assert [(r.value, r.sigma, r.ci95) for r in model.rows] == before
        assert _numbers(c.solution, [m.id for m in project.measurements]) == [
            (v, s) for v, s, _ in before
        ]
        assert model.csv_text() == csv_before  # exports keep metres, full precision
        assert model.index(0, COL["value"]).data() != text_before
    finally:
        presentation.set_display_unit("m")
        model.detach()
