"""The report carries a measurement's warnings (issue 14): the table-top distance on the
table-top plane is flagged as joining different kinds of constraint, and a height between
two floor points is named instead of printed as 0."""

from __future__ import annotations

import datetime as dt
import html

from sv3dvision.app import report
from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.model.project import Measurement, Point
from sv3dvision.resources import resource_path

WHEN = dt.datetime(2026, 12, 18, 15, 4, 5, tzinfo=dt.UTC)


def test_the_report_names_mixed_constraints_and_a_zero_height():
    loaded = load_project(resource_path("samples", "room.project.json"))
    c = Controller(loaded.project)
    q = Point(xy=(501.0933, 560.9131), on="horizontal", through="table_top_0")
    c.apply(
        commands.compound(
            "setup",
            [
                commands.add_point("table_mid", q),
                commands.add_measurement(
                    Measurement("d1", "distance", ("table_mid", "rug_0"), label="table to rug")
                ),
                commands.add_measurement(Measurement("h_bad", "height", ("rug_0", "rug_1"))),
            ],
        )
    )
    content = report.report_of_loaded(
        loaded, c.solution, report.CaseInfo("C-1", "", "J. Doe", "Lab"), when=WHEN
    )
    text = html.unescape(content.html)
    assert "d1&quot;" not in text
    assert 'distance "d1" joins points on different kinds of constraint' in text
    assert "table_mid on the horizontal plane through table_top_0" in text
    assert 'height "h_bad" has no value' in text
    assert "0.0000 ± 0.0000" not in text
