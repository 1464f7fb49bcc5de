"""The block-sparse propagation (core.uncertainty): its pieces and that its work is linear."""

from __future__ import annotations

import numpy as np
import pytest

from sv3dvision.core import centre_model
from sv3dvision.core.measurements import _numeric_gradient, measure, measurement_gradient
from sv3dvision.core.points import ancestors, descendants
from sv3dvision.core.propagation import Layout
from sv3dvision.core.scene import MeasurementSpec, PointSpec
from sv3dvision.core.solve import solve_scene

from .synthetic import POINT_SPECS, default_camera, make_scene


def test_layout_names_blocks_and_refuses_a_duplicate():
    lay = Layout()
    assert lay.add(("vp", "X"), 2) == slice(0, 2)
    assert lay.add(("length", 0), 1) == slice(2, 3)
    assert ("length", 0) in lay and lay.size == 3
    assert list(lay.indices([("length", 0), ("vp", "X")])) == [2, 0, 1]
    with pytest.raises(ValueError):
        lay.add(("vp", "X"), 2)


@pytest.mark.parametrize(
    "kind, pts",
    [
        ("distance", [[0, 0, 0], [1.0, 2.0, 0.5]]),
        ("height", [[0.3, 0.1, 0.2], [0.5, 0.2, 1.9]]),
        ("area", [[0, 0, 0], [2, 0, 0.1], [2.2, 1, 0.2], [0.1, 1.3, 0]]),
        ("area", [[3 + np.cos(t), 2 + np.sin(t), 0.0] for t in np.linspace(0, 6, 9)]),
        ("angle", [[1, 0, 0], [0, 0, 0], [0.3, 1, 0.2]]),
        ("angle", [[0, 0, 0], [1, 0.2, 0], [0, 1, 0], [0.4, 2, 0.3]]),
        ("angle", [[0, 0, 0], [1, 0.2, 0], [0, 0, 0], [0, 1, 0]]),  # a point used twice
    ],
)
def test_measurement_gradients_are_the_derivatives_of_the_measurements(kind, pts):
    P = [np.array(p, float) for p in pts]
    analytic = measurement_gradient(kind, P)
    numeric = _numeric_gradient(kind, P)
    assert len(analytic) == len(P)
    for a, n in zip(analytic, numeric):
        assert np.allclose(a, n, rtol=1e-6, atol=1e-8 * max(1.0, abs(measure(kind, P))))


def test_descendants_and_ancestors_follow_the_constraints():
    pts = {pid: PointSpec(pid, (0.0, 0.0), **spec) for pid, spec in POINT_SPECS.items()}
    order = list(pts)
    d = descendants(pts, order)
    assert d["T1"] == ["T1", "T1t", "T2", "T3", "T4"]
    assert d["W1"] == ["W1", "Wp", "Wq"] and d["Wp"] == ["Wp"]
    assert ancestors(pts, ["T3"]) == {"T3", "T1t", "T1"}


def _with_points(n: int):
    """The synthetic scene with ``n`` more floor points, each with a distance to A."""
    cam = default_camera()
    inp = make_scene(cam, rng=np.random.default_rng(3), point_noise=0.5, ref_sigma=0.002)
    rng = np.random.default_rng(n)
    X = np.column_stack([rng.uniform(1.5, 4.5, n), rng.uniform(1.2, 3.8, n), np.zeros(n)])
    for i, uv in enumerate(cam.project(X)):
        inp.points[f"q{i}"] = PointSpec(f"q{i}", (float(uv[0]), float(uv[1])), on="floor")
        inp.measurements.append(MeasurementSpec(f"m{i}", "distance", ["A", f"q{i}"]))
    return inp


def test_the_propagation_rebuilds_each_point_a_bounded_number_of_times(monkeypatch):
    """The dense Jacobian re-solved every point for every input (work ~ N^2); the
    block-sparse one rebuilds each point a number of times that does not grow with N."""
    counts = []
    real = centre_model.reconstruct_points

    def counting(C, rays, points, order, *a, **kw):
        counts[-1] += len(order)
        return real(C, rays, points, order, *a, **kw)

    per_point = {}
    for n in (10, 80):
        counts.append(0)
        monkeypatch.setattr("sv3dvision.core.solve.reconstruct_points", counting)
        monkeypatch.setattr("sv3dvision.core.centre_model.reconstruct_points", counting)
        sol = solve_scene(_with_points(n))
        assert sol.ok and all(m.sigma > 0 for m in sol.measurements)
        per_point[n] = counts[-1] / (n + 13)
    assert per_point[80] < 1.2 * per_point[10]


def test_the_sigma0_floor_of_extracted_axes_is_a_parameter_of_the_solve():
    from sv3dvision.core.auto_uncertainty import SIGMA0_FLOOR_PX

    inp = make_scene(default_camera(), rng=np.random.default_rng(2), line_noise=0.05)
    inp.line_weighting, inp.extracted_axes = "length", ("X", "Y", "Z")
    plain = solve_scene(inp)
    inp.vp_sigma0_floor_px = SIGMA0_FLOOR_PX
    floored = solve_scene(inp)
    for a in "XYZ":  # lines fitted far better than 0.35 px: the floor widens every VP
        assert np.trace(floored.vanishing_points[a].cov_tangent) > 1.5 * np.trace(
            plain.vanishing_points[a].cov_tangent
        )
