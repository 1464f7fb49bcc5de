"""Several photos of one scene in one adjustment (issue 19), on synthetic ground truth: two
cameras of different focal length, principal point and distortion, noisy marks and lines."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from sv3dvision.core import multiphoto as mp
from sv3dvision.core.multiphoto import MultiPhotoInputs, solve_photos
from sv3dvision.core.photo_tie import QUARTER_TURNS, resect_centre
from sv3dvision.core.problems import GeometryError, Problems
from sv3dvision.core.scene import (
    CameraPrior,
    MeasurementSpec,
    PointSpec,
    ReferenceSpec,
    SceneInputs,
)
from sv3dvision.core.solve import solve_scene
from tests.core.synthetic import (
    MEASUREMENTS,
    POINT_SPECS,
    WORLD,
    default_camera,
    make_lines,
    truth_value,
)

CAMS = (
    dict(),
    dict(
        f=1100.0, cx=805.0, cy=596.0, yaw=125.0, pitch=17.0, roll=-1.0, C=(4.6, 0.5, 1.5), k1=-0.05
    ),
)
REF = [ReferenceSpec(("A", "B"), 0.9, 0.001)]
MEAS = [MeasurementSpec(i, k, p) for i, k, p in MEASUREMENTS]


def photo(k: int, rng, noise=0.7, hidden=(), relabel=None, line_rng=None) -> SceneInputs:
    cam = default_camera(**CAMS[k])
    lines = make_lines(cam, 8, np.random.default_rng(100 + k), 0.0)
    lines = {  # the same lines, their noise drawn from line_rng (default: fixed)
        a: s + (line_rng or np.random.default_rng(200 + k)).normal(0.0, 0.5, s.shape)
        for a, s in lines.items()
    }
    if relabel:  # the user named this photo's axes otherwise
        lines = {relabel.get(a, a): s for a, s in lines.items()}
    pts = {}
    for pid, spec in POINT_SPECS.items():
        if pid in hidden:
            continue
        uv = cam.project(np.array(WORLD[pid], float))[0] + rng.normal(0.0, noise, 2)
        pts[pid] = PointSpec(pid, (float(uv[0]), float(uv[1])), **spec)
    return SceneInputs(
        cam.width,
        cam.height,
        lines=lines,
        line_sigma_px=0.5,
        camera=CameraPrior(k1=cam.k1, k2=cam.k2),
        points=pts,
    )


def scene(photos, **kw) -> MultiPhotoInputs:
    pts = {pid: PointSpec(pid, (0.0, 0.0), **spec) for pid, spec in POINT_SPECS.items()}
    return MultiPhotoInputs(photos, pts, list(REF), list(MEAS), **kw)


def truth(m) -> float:
    return truth_value(m.kind, m.points)


def test_two_photos_recover_the_truth_within_the_intervals():
    rng = np.random.default_rng(5)
    sol = solve_photos(scene([photo(0, rng), photo(1, rng)]))
    assert sol.ok, sol.problems
    assert len(sol.photos) == 2 and sol.dof > 0
    assert 0.4 < sol.sigma0 < 1.6
    for m in sol.measurements:
        assert abs(m.value - truth(m)) < 4 * m.sigma, (m.id, m.value, truth(m), m.sigma)
    cams = [default_camera(**c) for c in CAMS]
    A = np.array(WORLD["A"])
    for c, s in zip(cams, sol.photos):
        assert abs(s.camera.f - c.f) < 0.02 * c.f
        # the datum: the first reference's first point at X = Y = 0
        assert np.allclose(s.camera.C, c.C - [A[0], A[1], 0.0], atol=0.05)
    assert sol.points["A"].xyz[:2] == pytest.approx([0.0, 0.0], abs=1e-9)


def test_two_photos_are_more_precise_than_one():
    rng = np.random.default_rng(6)
    p0, p1 = photo(0, rng), photo(1, rng)
    one = solve_scene(replace(p0, references=list(REF), measurements=list(MEAS)))
    two = solve_photos(scene([p0, p1]))
    assert one.ok and two.ok
    ratios = [b.sigma / a.sigma for a, b in zip(one.measurements, two.measurements)]
    assert np.median(ratios) < 0.85, ratios


def test_a_point_hidden_in_photo_0_is_measured_from_photo_1():
    rng = np.random.default_rng(7)
    sol = solve_photos(scene([photo(0, rng, hidden={"T1"}), photo(1, rng, hidden={"A"})]))
    assert sol.ok, sol.problems
    assert sol.marked_in["T1"] == [1] and sol.marked_in["A"] == [0]
    m = next(m for m in sol.measurements if m.id == "table_h")
    assert m.value == pytest.approx(0.75, abs=4 * m.sigma)
    assert sol.points["T1"].cov is not None


def test_a_blunder_is_flagged_and_left_out_not_averaged_in():
    rng = np.random.default_rng(8)
    p1 = photo(1, rng)
    u, v = p1.points["Ph"].xy
    p1.points["Ph"] = replace(p1.points["Ph"], xy=(u + 12.0, v - 9.0))
    sol = solve_photos(scene([photo(0, rng), p1]))
    assert [(b.photo, b.point) for b in sol.blunders] == [(1, "Ph")]
    assert any(p.code == "mark_blunder" and p.where == "Ph" for p in sol.problems)
    assert all(not (m.photo == 1 and m.point == "Ph") for m in sol.marks)
    person = next(m for m in sol.measurements if m.id == "person")
    assert person.value == pytest.approx(1.8, abs=4 * person.sigma)


def test_good_marks_are_not_flagged():
    rng = np.random.default_rng(9)
    sol = solve_photos(scene([photo(0, rng), photo(1, rng)]))
    assert sol.blunders == []
    assert all(m.test_ratio <= 1.0 for m in sol.marks)


def test_a_mark_nothing_else_checks_is_not_tested():
    """A floor point marked in one photo only, which nothing else uses: its mark alone
    decides it (redundancy 0), so it is neither tested nor flagged, whatever its error."""
    rng = np.random.default_rng(14)
    p0, p1 = photo(0, rng), photo(1, rng)
    p1.points["lone"] = PointSpec("lone", (700.0, 900.0), on="floor")
    inp = scene([p0, p1])
    inp.points["lone"] = PointSpec("lone", (0.0, 0.0), on="floor")
    sol = solve_photos(inp)
    assert sol.ok and sol.blunders == []
    lone = next(m for m in sol.marks if m.point == "lone")
    assert lone.T_critical == 0.0 and lone.test_ratio == 0.0
    assert np.all(lone.redundancy < 1e-6) and np.allclose(lone.residual_px, 0.0, atol=1e-3)


def test_axes_named_otherwise_in_another_photo_are_tied_by_the_shared_points():
    rng = np.random.default_rng(10)
    p1 = photo(1, rng, relabel={"X": "Y", "Y": "X"})
    sol = solve_photos(scene([photo(0, rng), p1]))
    assert sol.ok, sol.problems
    for m in sol.measurements:
        assert abs(m.value - truth(m)) < 4 * m.sigma, m.id


def test_one_camera_for_both_photos():
    rng = np.random.default_rng(11)
    shared = dict(CAMS[1], f=1400.0, cx=812.0, cy=590.0, k1=0.0)
    cam1 = default_camera(**shared)
    p1 = photo(1, rng)
    p1 = replace(
        p1,
        lines=make_lines(cam1, 8, np.random.default_rng(101), 0.5),
        points={
            pid: replace(
                s, xy=tuple(cam1.project(np.array(WORLD[pid], float))[0] + rng.normal(0, 0.7, 2))
            )
            for pid, s in p1.points.items()
        },
        camera=CameraPrior(),
    )
    sol = solve_photos(scene([photo(0, rng), p1], shared_camera=True))
    assert sol.ok, sol.problems
    f0, f1 = (s.camera.f for s in sol.photos)
    assert f0 == f1 and abs(f0 - 1400.0) < 20.0


def test_a_photo_without_shared_points_is_refused_in_words():
    rng = np.random.default_rng(12)
    p1 = replace(photo(1, rng), points={})
    sol = solve_photos(scene([photo(0, rng), p1]))
    assert not sol.ok
    assert any(p.code == "photo_not_tied" for p in sol.problems)


def test_resection_picks_the_quarter_turn_and_the_centre():
    cam = default_camera(**CAMS[1])
    names = ["A", "B", "P", "Ph", "W1"]
    X = {n: np.array(WORLD[n], float) for n in names}
    marks = {n: cam.project(X[n][None, :], distorted=False)[0] for n in names}
    for P in QUARTER_TURNS:  # the photo's own frame is the scene's turned by P^T
        res = resect_centre(X, marks, cam.K, cam.R @ P)
        assert np.allclose(res.P, P, atol=1e-12)
        assert np.allclose(res.C, cam.C, atol=1e-9) and res.rms_px < 1e-6 < res.runner_up_rms_px
    with pytest.raises(GeometryError):
        resect_centre(X, {"A": marks["A"]}, cam.K, cam.R)


def test_a_point_only_another_photo_marks_starts_on_its_constraint():
    """Placed before the adjustment from photo 1's ray on the floor (not on a wall)."""
    rng = np.random.default_rng(15)
    inp = scene([photo(0, rng, hidden={"T1"}), photo(1, rng, hidden={"A"})])
    probs = Problems()
    alone = mp._solve_alone(inp, probs)
    assert alone is not None, probs.items
    placed = alone[3]
    A = np.array(WORLD["A"])
    assert np.allclose(placed["T1"], np.array(WORLD["T1"]) - [A[0], A[1], 0.0], atol=0.05)


@pytest.mark.slow
def test_the_sigmas_match_the_monte_carlo_spread():
    """Every measurement's σ against the spread of its value over 60 noise draws of the
    marks (1 px) and the lines (0.5 px) of two photos. The measurements share the scale and
    the cameras, so their ratios move together from one set of draws to another (40 draws
    of other seeds gave 0.74-0.99): the bounds are for this seeded set."""
    values, sigmas = [], []
    for i in range(60):
        rng = np.random.default_rng(7000 + i)
        p0 = photo(0, rng, noise=1.0, line_rng=rng)
        p1 = photo(1, rng, noise=1.0, line_rng=rng)
        sol = solve_photos(scene([p0, p1]))
        assert sol.ok, sol.problems
        values.append([m.value for m in sol.measurements])
        sigmas.append([m.sigma for m in sol.measurements])
    spread = np.std(values, axis=0, ddof=1)
    ratio = spread / np.mean(sigmas, axis=0)
    # 60 draws: the spread's own relative σ is about 9 %
    assert np.all((0.75 < ratio) & (ratio < 1.3)), ratio
    assert 0.85 < np.median(ratio) < 1.15, ratio
