"""Screenshots of the measurement table and the 3-D view for the README (run under X):

    xvfb-run -a -s "-screen 0 1600x1000x24" python resources/docs/make_measure_screenshots.py OUTDIR

The bundled sample, with five simulated operators re-taking each measurement (every point
re-clicked with 1 px Gaussian scatter, fixed seed) and the true values typed as references
(from room.truth.json), so the table shows the validation statistics; the person's height is
selected (highlighted in 3-D).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication

from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.model.project import Take
from sv3dvision.resources import resource_path
from sv3dvision.ui.measurement_table import MeasurementTable
from sv3dvision.ui.view3d import View3D

TRUE_VALUES = {
    "door_height": "door opening height (left)",
    "door_area": "door opening area",
    "rug_diagonals_angle": "angle between rug diagonals",
    "rug_length": "rug length",
    "table_top_area": "table top area",
    "person_height": "person height",
    "cabinet_front_area": "cabinet front face area",
}


def main(out: Path) -> None:
    app = QApplication([])
    out.mkdir(parents=True, exist_ok=True)
    loaded = load_project(resource_path("samples", "room.project.json"))
    truth = json.loads(resource_path("samples", "room.truth.json").read_text(encoding="utf-8"))
    by_description = {m["description"]: m["value"] for m in truth["measurements"]}
    controller = Controller(loaded.project)
    project = controller.project
    rng = np.random.default_rng(2024)
    for m in project.measurements:
        for k in range(5):
            xy = {q: tuple(np.add(project.points[q].xy, rng.normal(0.0, 1.0, 2))) for q in m.points}
            controller.apply(commands.add_take(m.id, Take(xy=xy, operator=f"op{k + 1}")))
        if m.id in TRUE_VALUES:
            controller.apply(commands.set_reference_value(m.id, by_description[TRUE_VALUES[m.id]]))
    controller.apply(commands.set_measurement_label("person_height", "person (standing)"))

    table = MeasurementTable(controller)
    table.resize(1470, 290)
    table.show()
    QTest.qWaitForWindowExposed(table)
    table.select_measurement("person_height")
    app.processEvents()
    table.grab().save(str(out / "screenshot-table.png"))

    rgb = np.ascontiguousarray(loaded.image.bgr()[..., ::-1])
    view = View3D(controller, rgb)
    view.resize(1200, 760)
    view.show()
    QTest.qWaitForWindowExposed(view)
    view.set_highlight(table.selected_ids())
    app.processEvents()
    view.rebuild()
    app.processEvents()
    view.grab().save(str(out / "screenshot-3d.png"))
    view.look("camera")
    app.processEvents()
    view.grab().save(str(out / "screenshot-3d-camera.png"))
    view.close()


if __name__ == "__main__":
    main(Path(sys.argv[1] if len(sys.argv) > 1 else "."))
