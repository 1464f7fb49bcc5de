"""Bad geometry ends with a clear problem, never an exception or a NaN."""

import json

import numpy as np

from sv3dvision.core.scene import PointSpec, ReferenceSpec, SceneInputs
from sv3dvision.core.solve import solve_scene

from .synthetic import default_camera, make_scene


def codes(sol):
    return {p.code for p in sol.problems}


def no_nan(sol):
    text = json.dumps(sol.as_dict(), allow_nan=False)  # raises on NaN/inf
    return bool(text)


def test_too_few_lines():
    inp = SceneInputs(1000, 800, lines={"X": np.array([[0, 0, 100, 10.0]])})
    sol = solve_scene(inp)
    assert not sol.ok and {"too_few_lines", "too_few_vps"} <= codes(sol) and no_nan(sol)


def test_parallel_lines_in_two_directions_is_not_a_camera():
    # X lines all parallel (VP at infinity) and Y lines parallel too: no finite VP -> no focal
    x = np.array([[0, 0, 500, 0], [0, 100, 500, 100], [0, 300, 500, 300.0]])
    y = np.array([[0, 0, 0, 500], [100, 0, 100, 500], [300, 0, 300, 500.0]])
    sol = solve_scene(SceneInputs(1000, 800, lines={"X": x, "Y": y}))
    assert not sol.ok and "too_few_finite_vps" in codes(sol) and no_nan(sol)


def test_obtuse_vp_triangle_in_3vp_mode():
    cam = default_camera()
    inp = make_scene(cam)
    inp.lines["Z"] = inp.lines["Y"].copy() + np.array([40.0, 5.0, 40.0, 5.0])  # wrong lines
    inp.camera.mode = "3vp"
    sol = solve_scene(inp)
    assert not sol.ok and no_nan(sol)
    assert codes(sol) & {"obtuse_triangle", "focal_imaginary", "collinear_vps", "vps_coincide"}


def test_lines_of_two_directions_pointing_the_same_way():
    cam = default_camera()
    inp = make_scene(cam)
    inp.lines["Y"] = inp.lines["X"] + 0.2  # the Y lines drawn on the X lines
    sol = solve_scene(inp)
    assert not sol.ok and "vps_coincide" in codes(sol) and no_nan(sol)
    msg = next(p.message for p in sol.problems if p.code == "vps_coincide")
    assert "X and Y" in msg


def test_floor_point_above_horizon_is_dropped_with_its_dependents():
    cam = default_camera()
    inp = make_scene(cam)
    inp.points["P"] = PointSpec("P", (800.0, 20.0), on="floor")  # above the horizon
    sol = solve_scene(inp)
    assert "behind_camera" in codes(sol) and no_nan(sol)
    person = next(m for m in sol.measurements if m.id == "person")
    assert person.value is None
    table = next(m for m in sol.measurements if m.id == "table_h")
    assert table.value is not None


def test_constraint_cycle_and_missing_point():
    cam = default_camera()
    inp = make_scene(cam)
    inp.points["T1"] = PointSpec("T1", inp.points["T1"].xy, on="horizontal", through="T4")
    sol = solve_scene(inp)
    assert "constraint_cycle" in codes(sol) and no_nan(sol)
    inp = make_scene(cam)
    inp.references = [ReferenceSpec(("A", "nowhere"), 1.0, 0.0)]
    sol = solve_scene(inp)
    assert "missing_point" in codes(sol) and no_nan(sol)


def test_zero_length_reference():
    cam = default_camera()
    inp = make_scene(cam)
    inp.references = [ReferenceSpec(("A", "B"), 0.0, 0.0)]
    sol = solve_scene(inp)
    assert "zero_reference" in codes(sol) and no_nan(sol)
