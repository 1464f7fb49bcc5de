"""Reported σ against the spread over noisy trials, and 95 % interval coverage (issue 2).

Seeded, so the figures are reproducible; the bounds leave room for the sampling error of
300 trials (σ of a coverage near 95 % over 2400 pooled intervals: 0.45 %).
"""

import numpy as np
import pytest

from sv3dvision.core.solve import solve_scene

from .synthetic import default_camera, make_scene, truth_value

# A Monte-Carlo run per case (a module fixture of a few minutes under load): deselect with
# -m "not slow" while editing; CI runs it.
pytestmark = pytest.mark.slow

TRIALS = 300


@pytest.fixture(scope="module")
def trials():
    cam = default_camera(k1=-0.05)
    rng = np.random.default_rng(2024)
    vals, sig = [], []
    for _ in range(TRIALS):
        inp = make_scene(cam, rng=rng, line_noise=1.0, point_noise=1.0, ref_sigma=0.002, n_lines=10)
        inp.references[0].length = 0.9 + rng.normal(0.0, 0.002)
        sol = solve_scene(inp)
        assert sol.ok
        vals.append([m.value for m in sol.measurements] + [sol.camera.f])
        sig.append([m.sigma for m in sol.measurements] + [np.sqrt(sol.camera.cov_intrinsics[0, 0])])
    truth = [truth_value(m.kind, m.points) for m in sol.measurements] + [cam.f]
    names = [m.id for m in sol.measurements] + ["focal"]
    return names, np.array(vals), np.array(sig), np.array(truth)


def test_reported_sigma_matches_monte_carlo_spread(trials):
    names, vals, sig, truth = trials
    mc = vals.std(axis=0, ddof=1)
    reported = np.sqrt(np.mean(sig**2, axis=0))
    ratio = reported / mc
    assert np.all((ratio > 0.8) & (ratio < 1.2)), dict(zip(names, ratio.round(3)))


def test_95_percent_intervals_cover_the_truth(trials):
    names, vals, sig, truth = trials
    inside = np.abs(vals[:, :-1] - truth[:-1]) <= 1.959964 * sig[:, :-1]
    pooled = inside.mean()
    assert 0.93 <= pooled <= 0.97, pooled
    per = inside.mean(axis=0)
    assert np.all(per >= 0.90), dict(zip(names, per.round(3)))


def test_estimates_are_unbiased(trials):
    names, vals, sig, truth = trials
    z = (vals.mean(axis=0) - truth) / (vals.std(axis=0, ddof=1) / np.sqrt(len(vals)))
    assert np.all(np.abs(z) < 4), dict(zip(names, z.round(2)))
