"""The automatic extraction's result enters the project: lines of the axes left out, and a
k1 it estimated, with its σ, so the solve propagates it (not "taken as exact")."""

from __future__ import annotations

import numpy as np

from sv3dvision.core.auto import analyze_image
from sv3dvision.model.autolines import apply_auto_lines
from sv3dvision.model.project import ImageRef, Project, scene_inputs
from tests.fixtures.auto import box_room


def _distorted_room_result():
    rm = box_room.render(width=640, height=480, f=420.0, k1=-0.1, seed=4)
    r = analyze_image(rm.image)
    assert r.ok and r.distortion.applied, r.distortion.reason
    return r


def test_an_estimated_k1_enters_the_project_with_its_sigma_even_without_k2():
    r = _distorted_room_result()
    p = Project(image=ImageRef("room.png", width=640, height=480))
    filled = apply_auto_lines(p, r)
    assert sorted(filled) == ["X", "Y", "Z"] and p.line_weighting == "length"
    assert p.camera.k1 == r.distortion.k1 and p.camera.k2 == r.distortion.k2
    sk1 = r.distortion.sigma_k1
    assert p.camera.k_sigma is not None and p.camera.k_sigma[0] == sk1 > 0
    expected_sk2 = r.distortion.sigma_k2 if np.isfinite(r.distortion.sigma_k2) else 0.0
    assert p.camera.k_sigma[1] == expected_sk2
    assert scene_inputs(p).camera.k_sigma == p.camera.k_sigma  # the solver is told


def test_a_project_with_its_own_k1_keeps_it():
    r = _distorted_room_result()
    p = Project(image=ImageRef("room.png", width=640, height=480))
    p.camera.k1 = -0.02
    apply_auto_lines(p, r)
    assert p.camera.k1 == -0.02 and p.camera.k_sigma is None


def test_extracted_axes_are_recorded_and_their_vp_sigma_is_capped_in_the_solve():
    # extracted segments share errors: the project solve caps the VP covariance of the axes
    # the extraction filled (as the automatic pipeline does), hand-drawn axes keep the formal
    from dataclasses import replace

    from sv3dvision.core.auto_uncertainty import N_INDEPENDENT, effective_number
    from sv3dvision.core.solve import solve_scene

    r = _distorted_room_result()
    p = Project(image=ImageRef("room.png", width=640, height=480))
    p.vanishing_lines["Z"] = [
        tuple(s) for s in np.asarray(r.segments)[np.asarray(r.labels) == "Z"][:6]
    ]
    filled = apply_auto_lines(p, r)
    assert filled == ["X", "Y"] and p.extracted_axes == ["X", "Y"]
    inp = scene_inputs(p)
    assert inp.extracted_axes == ("X", "Y")
    capped = solve_scene(inp).vanishing_points
    formal = solve_scene(replace(inp, extracted_axes=())).vanishing_points
    for a in ("X", "Y"):
        k = max(1.0, effective_number(formal[a].weights) / N_INDEPENDENT)
        assert k > 2  # many segments: the cap bites
        assert np.allclose(capped[a].cov_tangent, k * formal[a].cov_tangent, rtol=1e-9)
        assert capped[a].n_independent == N_INDEPENDENT and formal[a].n_independent is None
    assert (
        np.allclose(capped["Z"].cov_tangent, formal["Z"].cov_tangent)
        and capped["Z"].n_independent is None
    )
