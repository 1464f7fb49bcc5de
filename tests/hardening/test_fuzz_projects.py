"""Hostile project files: the loader raises ProjectError (one line) or gives a project that
solves without an exception, with no NaN or infinity anywhere in the solution and no
measurement left without a value unless a problem says why: never a crash, never a silent
wrong answer. (tests/io/test_project.py fuzzes the loader's structure; these push numbers
to extremes, build constraint graphs with cycles, and run the solver on what loads.)

The fuzzers are derandomized (the same examples every run) so CI is reproducible; to hunt
for new cases run them with another seed, e.g. ``pytest --hypothesis-seed=N`` after
removing ``derandomize``, and keep what they find as regressions below."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sv3dvision.io.project import ProjectError, parse_project_text
from sv3dvision.model.controller import Controller

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text(encoding="utf-8"))


def _numeric_paths(doc, prefix=()):
    if isinstance(doc, bool):
        return
    if isinstance(doc, (int, float)) and prefix != ("schema_version",):
        yield prefix
    elif isinstance(doc, dict):
        for k, v in doc.items():
            yield from _numeric_paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _numeric_paths(v, prefix + (i,))


NUMERIC_PATHS = list(_numeric_paths(GOLDEN))
# Numbers a file may hold that are valid JSON but absurd: huge, tiny, negative, subnormal,
# exact zero; and values near the legitimate ones, which must keep working.
HOSTILE = (
    st.sampled_from(
        [
            0.0,
            -0.0,
            1e308,
            -1e308,
            1e-308,
            5e-324,
            1e15,
            -1e15,
            1e-12,
            2.0**53 + 1,
            9_007_199_254_740_993,
        ]
    )
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.floats(-1e4, 1e4)
)


def _set(doc, path, value):
    target = doc
    for key in path[:-1]:
        target = target[key]
    target[path[-1]] = value


def _solution_is_honest(project) -> None:
    solution = Controller(project).solution
    out = solution.as_dict()
    json.dumps(out, allow_nan=False)  # raises on any NaN or infinity
    for p in out["problems"]:
        assert p["message"] and "\n" not in p["message"]
        assert "nan" not in p["message"].lower().split(), p
    unexplained = [m["id"] for m in out["measurements"] if m["value"] is None]
    if unexplained:
        assert out["problems"], f"measurements {unexplained} have no value and no problem says why"
    for m in out["measurements"]:
        if m["value"] is not None:
            assert math.isfinite(m["value"])
            assert m["sigma"] is None or (math.isfinite(m["sigma"]) and m["sigma"] >= 0)
    if not out["ok"]:
        assert any(p["severity"] == "error" for p in out["problems"])


def _load_solve(doc) -> None:
    try:
        project, _ = parse_project_text(json.dumps(doc, allow_nan=False), DATA)
    except ProjectError as err:
        assert str(err) and "\n" not in str(err)
        return
    _solution_is_honest(project)


@settings(
    max_examples=60,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(st.lists(st.tuples(st.sampled_from(NUMERIC_PATHS), HOSTILE), min_size=1, max_size=3))
def test_extreme_numbers_are_refused_or_solved_honestly(changes):
    doc = copy.deepcopy(GOLDEN)
    for path, value in changes:
        _set(doc, path, value)
    _load_solve(doc)


POINTS = sorted(GOLDEN["points"])


@settings(
    max_examples=40,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(
    st.dictionaries(
        st.sampled_from(POINTS),
        st.tuples(
            st.sampled_from(["vertical_line", "horizontal", "X", "Y", "Z"]), st.sampled_from(POINTS)
        ),
        min_size=1,
        max_size=5,
    )
)
def test_constraint_graphs_with_cycles_are_refused_naming_the_cycle(links):
    doc = copy.deepcopy(GOLDEN)
    for name, (on, through) in links.items():
        doc["points"][name] = {"xy": doc["points"][name]["xy"], "on": on, "through": through}
    try:
        project, _ = parse_project_text(json.dumps(doc), DATA)
    except ProjectError as err:
        assert "\n" not in str(err)
        return
    # Loaded: then the graph has no cycle (a point following the chain returns to no one).
    for start in project.points:
        seen, name = set(), start
        while isinstance(project.points[name].through, str) and name not in seen:
            seen.add(name)
            name = project.points[name].through
            assert name in project.points
        assert name not in seen or not isinstance(project.points[name].through, str)
    _solution_is_honest(project)


def test_a_two_point_cycle_is_named():
    doc = copy.deepcopy(GOLDEN)
    doc["points"]["H"] = {"xy": doc["points"]["H"]["xy"], "on": "vertical_line", "through": "T"}
    doc["points"]["T"] = {"xy": doc["points"]["T"]["xy"], "on": "horizontal", "through": "H"}
    try:
        parse_project_text(json.dumps(doc), DATA)
    except ProjectError as err:
        assert "constraint cycle" in str(err) and "H" in str(err) and "T" in str(err)
    else:
        raise AssertionError("a cycle H -> T -> H was accepted")


def test_regressions_of_the_number_fuzzer():
    # Values the fuzzer found interesting, kept so they are tried on every run.
    for path, value in (
        ((("vanishing_lines", "X", 0, 0)), 1e308),
        (("points", "A", "xy", 0), -1e308),
        (("references", 0, "length"), 5e-324),
        (("references", 0, "sigma"), 1e308),
        (("camera", "k1"), 1e15),
        (("point_sigma_px",), 1e-308),
        (("line_sigma_px",), 1e308),
    ):
        doc = copy.deepcopy(GOLDEN)
        _set(doc, path, value)
        _load_solve(doc)


def test_a_reference_shorter_than_a_micrometre_is_refused():
    # Found by the number fuzzer: 5e-324 m loaded, and the solve then failed with
    # "degenerate wall" and "behind camera", reasons that were not the cause.
    doc = copy.deepcopy(GOLDEN)
    doc["references"][0]["length"] = 5e-324
    try:
        parse_project_text(json.dumps(doc), DATA)
    except ProjectError as err:
        assert "references[0].length" in str(err) and "micrometre" in str(err)
    else:
        raise AssertionError("a 5e-324 m reference was accepted")
    doc["references"][0]["length"] = 1e-3  # a millimetre is a length
    project, _ = parse_project_text(json.dumps(doc), DATA)
    assert Controller(project).solution.ok


def _point_near_the_horizon(doc):
    # Found by the number fuzzer: the nominal solve places H, but a step of the numerical
    # Jacobian (uncertainty propagation) puts it behind the camera.
    doc["vanishing_lines"]["X"][1][3] = 25.40625
    doc["points"]["H"]["xy"][0] = -2399.5


def test_a_point_whose_uncertainty_step_crosses_the_horizon_is_a_problem_not_an_exception():
    doc = copy.deepcopy(GOLDEN)
    _point_near_the_horizon(doc)
    project, _ = parse_project_text(json.dumps(doc), DATA)
    _solution_is_honest(project)


def test_the_command_line_reports_a_point_at_the_horizon_in_one_line(tmp_path, capsys):
    import shutil

    from sv3dvision.cli import main

    doc = copy.deepcopy(GOLDEN)
    _point_near_the_horizon(doc)
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    (tmp_path / "p.json").write_text(json.dumps(doc))
    assert main(["measure", str(tmp_path / "p.json")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and '"H"' in err[0] and "horizon" in err[0]
