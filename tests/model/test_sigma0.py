"""The clicks' σ from the data: several references predicted from each other (model.sigma0)."""

from __future__ import annotations

import numpy as np

from sv3dvision.core.scene import ReferenceSpec
from sv3dvision.core.solve import solve_scene
from sv3dvision.model.sigma0 import CLICK_SIGMA0, ClickSigma0Solver, click_sigma0

from ..core.synthetic import WORLD, default_camera, make_scene

PAIRS = [("A", "B"), ("T1", "P"), ("W1", "W2"), ("A", "W2"), ("B", "T1")]


def _scene(point_noise: float, point_sigma_px: float, seed: int = 5):
    inp = make_scene(
        default_camera(),
        rng=np.random.default_rng(seed),
        line_noise=0.3,
        point_noise=point_noise,
        point_sigma_px=point_sigma_px,
    )
    inp.references = [
        ReferenceSpec(p, float(np.linalg.norm(np.subtract(WORLD[p[0]], WORLD[p[1]]))))
        for p in PAIRS
    ]
    return inp


def test_clicks_noisier_than_stated_raise_their_sigma_with_a_warning():
    inp = _scene(point_noise=3.0, point_sigma_px=0.3)  # the operator claims 0.3 px
    s0, n = click_sigma0(inp, solve_scene)
    assert n == len(PAIRS) and s0 > 3.0
    plain = solve_scene(inp)
    solved = ClickSigma0Solver(solve_scene)(inp)
    warn = [p for p in solved.problems if p.code == CLICK_SIGMA0]
    assert len(warn) == 1 and warn[0].severity == "warning" and "σ0" in warn[0].message
    for a, b in zip(plain.measurements, solved.measurements):
        assert b.sigma > 2.0 * a.sigma  # the σ the data support, not the claim


def test_clicks_as_noisy_as_stated_keep_their_sigma():
    inp = _scene(point_noise=0.5, point_sigma_px=1.0)
    s0, _ = click_sigma0(inp, solve_scene)
    assert s0 < 1.0
    solved = ClickSigma0Solver(solve_scene)(inp)
    assert not [p for p in solved.problems if p.code == CLICK_SIGMA0]
    assert [m.sigma for m in solved.measurements] == [
        m.sigma for m in solve_scene(inp).measurements
    ]


def test_one_reference_has_no_redundancy():
    inp = _scene(point_noise=3.0, point_sigma_px=0.3)
    inp.references = inp.references[:1]
    assert click_sigma0(inp, solve_scene) is None
