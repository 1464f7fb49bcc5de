"""The report's content, Qt-free: labels typed by the user, the one warning list with the
integrity finding first, the integrity box and never a "no warnings" line beside it, the
reproducibility block, the attestation, the translation hook."""

from __future__ import annotations

import datetime as dt
import re
from dataclasses import replace
from pathlib import Path

import pytest

from sv3dvision.app import findings, report, translate
from sv3dvision.core.problems import Problem
from sv3dvision.io.project import load_project
from sv3dvision.model.controller import Controller

REPO = Path(__file__).resolve().parents[2]
SAMPLE = REPO / "resources" / "samples" / "room.project.json"
WHEN = dt.datetime(2026, 12, 18, 15, 4, 5, 678000, tzinfo=dt.timezone(dt.timedelta(hours=1), "CET"))


@pytest.fixture(scope="module")
def solved():
    loaded = load_project(SAMPLE)
    return loaded, Controller(loaded.project).solution


def _content(loaded, solution, **kw):
    return report.report_of_loaded(
        loaded, solution, report.CaseInfo("C-1", "", "J. Doe", "Lab"), when=WHEN, **kw
    )


def test_the_labels_the_user_typed_are_shown(solved):
    loaded, solution = solved
    project = loaded.project.copy()
    project.measurements[0] = replace(project.measurements[0], label="Door, left leaf")
    sol = Controller(project).solution
    info = report.ImageInfo("room.jpg", 1920, 1080, project.image.sha256, project.image.sha256)
    c = report.build_report(project, sol, loaded.image.bgr(), info, report.CaseInfo(), when=WHEN)
    row = re.search(r"<tr><td>Door, left leaf</td><td>door_height</td><td>height</td>", c.html)
    assert row, "the measurements table shows the label, then the id"
    r = next(m for m in sol.measurements if m.id == "door_height")
    from sv3dvision.app.presentation import with_sigma

    assert f"Door, left leaf: {with_sigma(r.value, r.sigma, r.unit)}" in c.html  # the crop caption


def test_integrity_failure_is_first_boxed_and_never_beside_no_warnings(solved):
    loaded, solution = solved
    project = loaded.project
    info = report.ImageInfo("room.jpg", 1920, 1080, project.image.sha256, "ab" * 32)
    other = Problem("no_scale", "something else", None, "warning")
    c = report.build_report(
        project, solution, loaded.image.bgr(), info, report.CaseInfo(), problems=[other], when=WHEN
    )
    box = c.html.index("INTEGRITY CHECK FAILED")
    assert box < c.html.index("<h2>Warnings and problems</h2>")  # on page 1, above all
    items = re.findall(r"<li><b>(\w+)</b>: (.*?)</li>", c.html)
    assert items[0][0] == "integrity" and "not the one the project was made with" in items[0][1]
    assert "no warnings" not in c.html and "None: the photograph" not in c.html
    ok = report.ImageInfo("room.jpg", 1920, 1080, project.image.sha256, project.image.sha256)
    c = report.build_report(project, solution, loaded.image.bgr(), ok, report.CaseInfo(), when=WHEN)
    assert "INTEGRITY CHECK FAILED" not in c.html and "None: the photograph was verified" in c.html


def test_one_warning_list_orders_integrity_then_errors_then_warnings():
    w = Problem("a", "warn", "x", "warning")
    e = Problem("b", "err", "y", "error")
    i = Problem("image_sha256_mismatch", "tampered", "image.sha256", "warning")
    assert findings.warning_list([w, e], [i, w]) == [i, e, w]  # duplicates dropped
    added = findings.integrity_problem("p.jpg", "aa", "bb")
    assert findings.warning_list([w], integrity=added)[0] is added
    assert findings.warning_list([i], integrity=added) == [i]  # not twice
    assert findings.integrity_problem("p.jpg", "aa", "aa") is None
    assert report.strict_refusal([w]) is None
    line = report.strict_refusal([w, i])
    assert line == "--strict: image.sha256: tampered" and "\n" not in line


def test_reproducibility_block_and_attestation(solved):
    loaded, solution = solved
    from sv3dvision.io.audit_log import file_sha256

    c = _content(loaded, solution, no_auto=True)
    for text in (
        "sv3dvision measure room.project.json --no-auto",
        file_sha256(SAMPLE),
        "report-20261218T140405.678Z",
        "2026-12-18 15:04:05 CET (UTC+01:00)",
        "Signature: ____",
        "Examiner",
        "Organisation",
        "Lab",
        "Method and assumptions",
        "Manhattan",
        "orthocentre",
        "k1 = -0.0300",
    ):
        assert text in c.html, text
    assert (c.title, c.author, c.subject) == ("Photogrammetric measurement report", "J. Doe", "C-1")
    assert c.creator.startswith("sv3dvision ") and "{n}" in c.page_text and "C-1" in c.page_text


def test_the_tables_are_all_there(solved):
    loaded, solution = solved
    c = _content(loaded, solution)
    for head in (
        "Measurements",
        "Reference distances",
        "3-D points",
        "Camera (3-VP calibration)",
        "Vanishing points",
        "Appendix. Vanishing directions",
    ):
        assert f">{head}</h2>" in c.html, head
    for cell in (
        "how obtained",
        "estimated",
        "given (exact)",
        "X ± σ (m)",
        "correlation",
        "residual",
        "m (metres)",
        "m² (square metres)",
        "° (degrees)",
    ):
        assert cell in c.html, cell
    assert c.html.count("m (metres)") == 1  # in words the first time only
    assert set(c.images) >= {report.FIGURE_NAME, "direction_X.png", "crop_1.png"}
    assert all(png[:4] == b"\x89PNG" for png in c.images.values())


def test_every_string_goes_through_the_translation_hook(solved):
    loaded, solution = solved
    seen = []

    def fake(context, text, disambiguation=None, n=-1):
        seen.append(context)
        return {
            "Measurements": "Mediciones",
            "{footer} · page {n} of {total}": "{footer} · página {n} de {total}",
        }.get(text, text)

    translate.set_translator(fake)
    try:
        c = _content(loaded, solution)
    finally:
        translate.set_translator(None)
    assert ">Mediciones</h2>" in c.html and "página {n} de {total}" in c.page_text
    # the report's words, units, dates and the problems' messages (translated at display)
    assert set(seen) <= {"report", "units", "Dates", "Problems"} and len(seen) > 100
    assert translate.translate("report", "Measurements") == "Measurements"  # restored


def test_measure_uses_the_one_list_integrity_first(tmp_path, capsys):
    """`measure` prints its problems in the report's order: the failed integrity check
    first, then errors, then warnings (a solve error and a tampered photo here)."""
    import json
    import shutil

    from sv3dvision.cli import main

    data = REPO / "tests" / "io" / "data"
    shutil.copy(data / "project_v1.json", tmp_path / "case.json")
    (tmp_path / "project_v1.png").write_bytes((data / "project_v1.png").read_bytes() + b"\0")
    doc = json.loads((tmp_path / "case.json").read_text())
    doc["references"] = []  # no scale: a warning of the solve
    (tmp_path / "case.json").write_text(json.dumps(doc))
    main(["measure", str(tmp_path / "case.json")])
    out = json.loads(capsys.readouterr().out)
    codes = [p["code"] for p in out["problems"]]
    assert codes[0] == "image_sha256_mismatch" and len(codes) >= 2, codes
    sev = [p["severity"] for p in out["problems"][1:]]
    assert sev == sorted(sev, key=lambda s: s != "error")  # errors before warnings


def test_a_missing_photo_gives_a_placeholder_and_the_box(solved):
    loaded, solution = solved
    project = loaded.project
    info = report.ImageInfo("room.jpg", 1920, 1080, project.image.sha256, None)
    c = report.build_report(project, solution, None, info, report.CaseInfo(), when=WHEN)
    assert "INTEGRITY CHECK FAILED" in c.html and "cannot be read" in c.html
    assert set(c.images) == {report.FIGURE_NAME}  # no crops, no appendix figures
    assert c.images[report.FIGURE_NAME][:4] == b"\x89PNG"


def test_repeated_takes_give_the_statistics_table(solved):
    from sv3dvision.model.project import Take

    loaded, _ = solved
    project = loaded.project.copy()
    m = project.measurements[-2]  # person_height: feet and head
    head = m.points[1]
    x, y = project.points[head].xy
    project.measurements[-2] = replace(
        m,
        label="Person",
        reference_value=1.8643,
        takes=[Take({head: (x, y + d)}) for d in (-1.0, 0.0, 1.0)],
    )
    sol = Controller(project).solution
    info = report.ImageInfo("room.jpg", 1920, 1080, project.image.sha256, project.image.sha256)
    c = report.build_report(project, sol, loaded.image.bgr(), info, report.CaseInfo(), when=WHEN)
    assert ">Repeated measurements</h2>" in c.html
    row = re.search(r"<tr><td>Person</td><td>3</td><td>([\d.]+)</td>", c.html)
    assert row and abs(float(row.group(1)) - 1.864) < 0.01


def _literal_texts(path: Path) -> tuple[set[str], set[str]]:
    """(texts looked up at run time through _t/_c or a dictionary of texts, texts marked for
    pyside6-lupdate by a literal translate(ctx, ...) or QT_TRANSLATE_NOOP(ctx, ...) call)."""
    import ast

    tree = ast.parse(path.read_text(encoding="utf-8"))
    looked_up, marked = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            name = getattr(node.func, "id", "")
            args = node.args
            if name in ("_t", "_c") and args and isinstance(args[0], ast.Constant):
                looked_up.add(args[0].value)
            if (
                name in ("translate", "QT_TRANSLATE_NOOP")
                and len(args) >= 2
                and isinstance(args[1], ast.Constant)
            ):
                marked.add(args[1].value)
        if (
            isinstance(node, ast.GeneratorExp)
            and isinstance(node.elt, ast.Call)
            and getattr(node.elt.func, "id", "") in ("_t", "_c")
            and isinstance(node.generators[0].iter, ast.Tuple)
        ):
            looked_up |= {e.value for e in node.generators[0].iter.elts}
        if (
            isinstance(node, ast.Assign)
            and isinstance(node.value, ast.Dict)
            and getattr(node.targets[0], "id", "").endswith("_TEXT")
        ):
            looked_up |= {v.value for v in node.value.values if isinstance(v, ast.Constant)}
    return looked_up, marked


@pytest.mark.parametrize(
    ("module", "at_least"),
    [("report.py", 20), ("report_tables.py", 20), ("report_text.py", 5), ("report_html.py", 10)],
)
def test_every_report_text_is_visible_to_lupdate(module, at_least):
    looked_up, marked = _literal_texts(REPO / "sv3dvision" / "app" / module)
    assert len(looked_up) > at_least
    assert looked_up - marked == set()
