"""Degenerate measurements are named (never a silent 0), one degenerate measurement does not
stop the solve, and a measurement joining unrelated kinds of constraint carries a warning
(issue 14, items 3 and the mixed-constraint warning)."""

from __future__ import annotations

import numpy as np
import pytest

from sv3dvision.core.measurements import measurement_problems, mixed_constraints
from sv3dvision.core.scene import MeasurementSpec, PointSpec
from sv3dvision.core.solve import solve_scene

from .synthetic import make_scene


def _solve_with(points=None, measurements=()):
    inp = make_scene()
    for pid, spec in (points or {}).items():
        inp.points[pid] = spec
    inp.measurements += [MeasurementSpec(*m) for m in measurements]
    return solve_scene(inp)


def _result(sol, mid):
    return next(m for m in sol.measurements if m.id == mid)


def _problem(sol, mid):
    return [p for p in sol.problems if p.where == mid]


def test_height_between_two_floor_points_has_no_value_and_a_problem():
    # was 0.0000 ± 0.0000 m, silently
    sol = _solve_with(measurements=[("hx", "height", ["A", "P"])])
    r = _result(sol, "hx")
    assert r.value is None and r.sigma is None
    (p,) = _problem(sol, "hx")
    assert p.code == "height_zero" and p.severity == "warning"
    assert "same height" in p.message
    assert sol.ok and _result(sol, "person").value is not None


def test_height_between_two_points_of_one_horizontal_plane_has_no_value():
    sol = _solve_with(measurements=[("hx", "height", ["T2", "T3"])])
    assert _result(sol, "hx").value is None
    assert [p.code for p in _problem(sol, "hx")] == ["height_zero"]


def test_area_of_collinear_points_has_no_value():
    inp = make_scene()
    a, b = np.array(inp.points["A"].xy), np.array(inp.points["B"].xy)
    mid = PointSpec("M", tuple((a + b) / 2), on="floor")
    sol = _solve_with({"M": mid}, [("ax", "area", ["A", "M", "B"])])
    assert _result(sol, "ax").value is None
    assert [p.code for p in _problem(sol, "ax")] == ["area_collinear"]


def test_angle_with_coincident_points_is_named_and_the_rest_still_solves():
    # was: the whole solve failed with "zero_length" (no point, no measurement)
    inp = make_scene()
    twin = PointSpec("A2", inp.points["A"].xy, on="floor")
    sol = _solve_with({"A2": twin}, [("gx", "angle", ["A", "A2", "B"])])
    assert sol.camera is not None and sol.points["P"].xyz is not None
    assert _result(sol, "gx").value is None
    assert [p.code for p in _problem(sol, "gx")] == ["angle_coincident_points"]
    assert sol.ok


def test_genuine_measurements_are_not_flagged():
    sol = solve_scene(make_scene())
    assert [p for p in sol.problems if p.code != "no_scale"] == []
    assert all(m.value is not None for m in sol.measurements)


def _spec(on, through=None):
    return PointSpec("x", (0.0, 0.0), on=on, through=through)


@pytest.mark.parametrize(
    "names, mixed",
    [
        (["F1", "F2"], False),  # both on the floor
        (["F1", "V1"], False),  # a height: the top is built on the foot
        (["Tt", "H1"], False),  # a table top: one plane through one point
        (["H1", "F2"], True),  # the table top and a rug corner: the case
        (["K", "H1"], False),  # a known point is given, not placed on a surface
        (["W", "Xq"], False),  # both built on W1
    ],
)
def test_mixed_constraints(names, mixed):
    points = {
        "F1": _spec("floor"),
        "F2": _spec("floor"),
        "F3": _spec("floor"),
        "V1": _spec("vertical_line", "F1"),
        "Tt": _spec("vertical_line", "F3"),
        "H1": _spec("horizontal", "Tt"),
        "K": _spec("known"),
        "W": _spec("vertical", ("F1", "F2")),
        "Xq": _spec("X", "F1"),
    }
    assert bool(mixed_constraints(points, names)) is mixed


def test_mixed_constraint_warning_names_what_each_point_lies_on():
    points = {
        "F3": _spec("floor"),
        "Tt": _spec("vertical_line", "F3"),
        "Q": _spec("horizontal", "Tt"),
        "rug": _spec("floor"),
    }

    class R:
        id, kind, points, value, sigma = "d1", "distance", ["Q", "rug"], 1.2, 0.02

    (p,) = measurement_problems(points, [R()], {"Q": None, "rug": None})
    assert p.code == "mixed_constraints" and p.where == "d1" and p.severity == "warning"
    assert "Q on the horizontal plane through Tt" in p.message
    assert "rug on the floor" in p.message


def test_the_live_value_of_an_angle_with_coincident_points_is_none():
    # a drag that puts two points of an angle together: no value, not NaN, not a crash
    from sv3dvision.io.project import load_project
    from sv3dvision.model.controller import Controller
    from sv3dvision.model.live import LiveEvaluator
    from sv3dvision.model.project import Measurement
    from sv3dvision.resources import resource_path

    project = load_project(resource_path("samples", "room.project.json"), with_image=False).project
    project.image.width, project.image.height = 1920, 1080
    project.measurements.append(Measurement("gx", "angle", ("rug_0", "rug_2", "rug_1")))
    c = Controller(project)
    project.points["rug_2"].xy = project.points["rug_0"].xy
    values = LiveEvaluator(c.solution).evaluate(project).values
    assert values["gx"] is None and values["rug_length"] is not None
