"""app.reference_checks: residuals of several references, and the warnings for a reference
outside 1 mm - 1 km, one that disagrees with the others' scale, and a scale that puts the
camera implausibly high."""

from __future__ import annotations

import json

import numpy as np
import pytest

from sv3dvision.app.document import solve
from sv3dvision.app.reference_checks import range_warning, reference_rows
from sv3dvision.io.project import load_project
from sv3dvision.model.project import Reference
from sv3dvision.resources import resource_path

TRUTH = json.loads(resource_path("samples", "room.truth.json").read_text(encoding="utf-8"))


def true_length(a: str, b: str) -> float:
    pa, pb = (np.array(TRUTH["points"][n]["world"]) for n in (a, b))
    return float(np.linalg.norm(pa - pb))


@pytest.fixture
def sample():
    return load_project(resource_path("samples", "room.project.json"), with_image=False).project


def test_one_good_reference_has_no_warning_and_a_zero_residual(sample):
    rows = reference_rows(sample, solve(sample))
    assert len(rows) == 1 and rows[0].warnings == []
    assert rows[0].computed == pytest.approx(0.8647) and abs(rows[0].residual) < 1e-9
    assert rows[0].scale_ratio is None


def test_a_second_true_reference_agrees_and_gets_a_residual(sample):
    rug = true_length("rug_0", "rug_1")
    sample.references.append(Reference(("rug_0", "rug_1"), rug, 0.002, "tape"))
    rows = reference_rows(sample, solve(sample))
    assert [r.warnings for r in rows] == [[], []]
    for r in rows:
        assert r.residual == pytest.approx(r.computed - r.reference.length)
        assert abs(r.residual) < 0.02  # click noise on the sample, not a slip
        assert 0.97 < r.scale_ratio < 1.03


@pytest.mark.parametrize("factor", [10.0, 2.54, 1 / 3.2808])
def test_a_reference_typed_in_the_wrong_unit_is_flagged_not_the_others(sample, factor):
    sample.references.append(Reference(("rug_0", "rug_1"), true_length("rug_0", "rug_1"), 0.002))
    sample.references.append(
        Reference(
            ("cabinet_front_BL", "cabinet_front_BR"),
            factor * true_length("cabinet_front_BL", "cabinet_front_BR"),
            0.002,
        )
    )
    rows = reference_rows(sample, solve(sample))
    assert [bool(r.warnings) for r in rows] == [False, False, True]
    assert "times that of the other references" in rows[2].warnings[0]
    assert rows[2].scale_ratio == pytest.approx(factor, rel=0.05)


def test_a_thousandfold_slip_inside_the_range_is_caught_by_the_camera_height(sample):
    sample.references[0].length = 864.7  # "0,8647" read as 864.7 (issue 14, item 4)
    rows = reference_rows(sample, solve(sample))
    # 864.7 m is a plausible length by itself; the camera 1.6 km up is not
    assert rows[0].warnings == [
        "The references put the camera 1600.000 m above the floor: check their lengths and units."
    ]


def test_a_length_outside_1_mm_to_1_km_warns(sample):
    sample.references[0].length = 8647.0
    rows = reference_rows(sample, solve(sample))
    assert "outside 1 mm – 1 km" in rows[0].warnings[0] and len(rows[0].warnings) == 2
    assert range_warning(0.0005) and range_warning(0.001) is None and range_warning(1000.0) is None
    assert range_warning(1000.5)


def test_without_a_solution_only_the_range_is_checked(sample):
    sample.references[0].length = 0.0001
    rows = reference_rows(sample, None)
    assert rows[0].computed is None and len(rows[0].warnings) == 1


def test_the_report_lists_each_reference_with_its_source_and_residuals(sample):
    """issue 15: references (points, length, σ, source); with several, the computed length
    and the residual, and the check of a doubtful one; always in metres."""
    from sv3dvision.app import presentation, report
    from sv3dvision.app.report_tables import references_table, references_widths

    header, rows = references_table(sample, solve(sample))
    assert header == ("between", "length", "σ", "unit", "source")
    assert rows == [
        ("door_open_BL – door_open_BR", "0.8647", "0.0020", "m", "not recorded in the project")
    ]
    rug = true_length("rug_0", "rug_1")
    sample.references[0].source = "tape measure on site"
    sample.references.append(Reference(("rug_0", "rug_1"), rug, 0.002, "building plan"))
    sample.references.append(
        Reference(
            ("cabinet_front_BL", "cabinet_front_BR"),
            10 * true_length("cabinet_front_BL", "cabinet_front_BR"),
            0.002,
            "",
        )
    )
    solution = solve(sample)
    presentation.set_display_unit("ft")  # a screen setting: the report stays in metres
    try:
        header, rows = references_table(sample, solution)
        html = report.build_report(
            sample,
            solution,
            None,
            report.ImageInfo("room.jpg", 1920, 1080, None, None),
            report.CaseInfo(),
        ).html
    finally:
        presentation.set_display_unit("m")
    assert header[5:] == ("computed", "residual", "check")
    assert len(references_widths(len(header))) == len(header)
    assert [r[4] for r in rows] == [
        "tape measure on site",
        "building plan",
        "not recorded in the project",
    ]
    assert all(r[3] == "m" for r in rows)
    assert rows[0][7] == "OK" and "times that of the other references" in rows[2][7]
    for r in rows:
        assert r[5] != "—" and (r[6].startswith(("+", "-")) or r[6] == "0.0000")
    assert "<td>building plan</td>" in html and ">residual</th>" in html
    assert "times that of the other references" in html


def test_the_warnings_are_in_the_one_list_of_measure_and_the_report(sample, tmp_path):
    import subprocess
    import sys

    from sv3dvision.app import report
    from sv3dvision.app.reference_checks import PROBLEM_CODE, reference_problems
    from sv3dvision.io.project import save_project

    assert reference_problems(sample, solve(sample)) == []
    sample.references[0].length = 864.7
    solution = solve(sample)
    (problem,) = reference_problems(sample, solution)
    assert (problem.code, problem.where, problem.severity) == (
        PROBLEM_CODE,
        "references[0]",
        "warning",
    )
    info = report.ImageInfo("room.jpg", 1920, 1080, None, None)
    html = report.build_report(sample, solution, None, info, report.CaseInfo()).html
    warnings = html[html.index("Warnings and problems") : html.index("Reference distances")]
    assert "put the camera 1600.000 m above the floor" in warnings
    path = tmp_path / "bad.project.json"
    save_project(sample, path)
    out = subprocess.run(
        [sys.executable, "-m", "sv3dvision", "measure", str(path), "--no-auto"],
        capture_output=True,
        text=True,
    )
    problems = json.loads(out.stdout)["problems"]
    assert [p["code"] for p in problems if p["code"] == PROBLEM_CODE] == [PROBLEM_CODE]
