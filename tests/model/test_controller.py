"""The controller: edits, re-solves, notifications; and Project -> SceneInputs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sv3dvision.core.scene import SceneInputs
from sv3dvision.io.project import load_project
from sv3dvision.model import commands as cmd
from sv3dvision.model.commands import ModelError
from sv3dvision.model.controller import Change, Controller
from sv3dvision.model.project import ImageRef, Point, Project, scene_inputs

DATA = Path(__file__).parent.parent / "io" / "data"
TRUTH = json.loads((DATA / "project_v1.truth.json").read_text())


def golden_project() -> Project:
    return load_project(DATA / "project_v1.json").project


def values(controller: Controller) -> dict[str, float]:
    return {m.id: m.value for m in controller.solution.measurements}


def test_scene_inputs_mirror_the_project():
    p = golden_project()
    inp = scene_inputs(p)
    assert isinstance(inp, SceneInputs)
    assert (inp.width, inp.height) == (640, 480)
    assert inp.lines["X"].shape == (4, 4)
    np.testing.assert_array_equal(inp.lines["Z"], np.array(p.vanishing_lines["Z"]))
    assert inp.camera.k1 == -0.05 and inp.camera.mode == "3vp" and inp.camera.focal_px is None
    assert inp.points["W"].through == ["A", "B"] and inp.points["H"].through == "A"
    assert inp.points["A"].xy == p.points["A"].xy
    assert inp.references[0].points == ("A", "B") and inp.references[0].sigma == 0.002
    assert [m.id for m in inp.measurements] == [m.id for m in p.measurements]
    assert inp.point_sigma_px == 1.0 and inp.line_weighting == "uniform"


def test_axis_absent_is_not_passed_and_empty_axis_is_empty():
    p = golden_project()
    del p.vanishing_lines["Y"]
    p.vanishing_lines["Z"] = []
    inp = scene_inputs(p)
    assert "Y" not in inp.lines and inp.lines["Z"].shape == (0, 4)


def test_scene_inputs_need_the_image_size():
    p = Project(image=ImageRef(path="/x.jpg"))
    with pytest.raises(ValueError, match="image.width/height"):
        scene_inputs(p)


def test_solves_on_creation_and_matches_the_truth():
    c = Controller(golden_project())
    assert c.solution is not None and c.solution.ok
    for mid, value in values(c).items():
        assert value == pytest.approx(TRUTH["measurements"][mid], rel=1e-6), mid
    assert c.solution.camera.f == pytest.approx(TRUTH["camera"]["focal_px"], rel=1e-6)


def test_edit_resolves_notifies_and_undo_restores_the_result():
    c = Controller(golden_project())
    seen: list[Change] = []
    c.subscribe(lambda ctl, change: seen.append(change))
    before = values(c)
    x, y = c.project.points["H"].xy
    c.apply(cmd.move_point("H", (x, y - 20.0)))
    assert [ch.kind for ch in seen] == ["edit", "clean", "solved"]
    assert seen[0].label == "Move point H"
    assert values(c)["pole"] > before["pole"] + 0.05  # moved up: taller
    assert c.dirty
    seen.clear()
    assert c.undo() == "Move point H"
    assert [ch.kind for ch in seen] == ["undo", "clean", "solved"]
    assert values(c) == pytest.approx(before)
    assert not c.dirty
    assert c.redo() == "Move point H"
    assert values(c)["pole"] > before["pole"] + 0.05


def test_refused_edit_does_not_notify_or_change():
    c = Controller(golden_project())
    seen = []
    c.subscribe(lambda ctl, change: seen.append(change))
    before = c.project.copy()
    with pytest.raises(ModelError):
        c.apply(cmd.remove_point("A"))
    assert seen == [] and c.project == before and not c.dirty


def test_unsubscribe_and_mark_saved():
    c = Controller(golden_project())
    seen = []
    unsubscribe = c.subscribe(lambda ctl, change: seen.append(change.kind))
    c.apply(cmd.set_settings(point_sigma_px=2.0))
    c.mark_saved()
    assert seen[-1] == "clean" and not c.dirty
    unsubscribe()
    c.apply(cmd.set_settings(point_sigma_px=3.0))
    assert seen.count("edit") == 1


def test_larger_point_sigma_gives_larger_sigmas():
    c = Controller(golden_project())
    s1 = {m.id: m.sigma for m in c.solution.measurements}
    c.apply(cmd.set_settings(point_sigma_px=2.0))
    s2 = {m.id: m.sigma for m in c.solution.measurements}
    assert all(s2[k] > s1[k] for k in s1)


def test_auto_solve_off_leaves_the_solution_stale_until_solve():
    calls = []

    def solver(inputs):
        calls.append(inputs)
        from sv3dvision.core.solve import solve_scene

        return solve_scene(inputs)

    c = Controller(golden_project(), auto_solve=False, solver=solver)
    assert c.solution is None and c.solution_stale and calls == []
    c.apply(cmd.move_point("A", (100.0, 400.0)))
    assert calls == [] and c.solution_stale
    c.solve()
    assert len(calls) == 1 and not c.solution_stale and c.solution is not None
    assert calls[0].points["A"].xy == (100.0, 400.0)


def test_unknown_image_size_is_an_input_problem_not_a_crash():
    p = Project(image=ImageRef(path="/missing.jpg"))
    p.points["A"] = Point(xy=(1.0, 2.0))
    c = Controller(p)
    assert c.solution is None
    assert [pr.code for pr in c.input_problems] == ["image_size_unknown"]
    assert c.input_problems[0].where == "image.width/height"


def test_replace_starts_a_clean_history():
    c = Controller(golden_project())
    c.apply(cmd.move_point("A", (1.0, 1.0)))
    kinds = []
    c.subscribe(lambda ctl, change: kinds.append(change.kind))
    c.replace(golden_project())
    assert kinds == ["project", "solved"]
    assert not c.dirty and not c.stack.can_undo()


def test_background_solution_is_accepted_only_for_its_revision():
    from sv3dvision.core.solve import solve_scene

    c = Controller(golden_project(), auto_solve=False)
    revision, inputs = c.inputs_for_background_solve()
    c.apply(cmd.move_point("H", (300.0, 100.0)))  # the user edits while the worker runs
    late = solve_scene(inputs)
    assert c.accept_solution(revision, late) is False and c.solution is None
    revision, inputs = c.inputs_for_background_solve()
    inputs_points_before = dict(inputs.points)
    c.project.points["A"].xy = (0.0, 0.0)  # the snapshot is independent of the live project
    assert inputs.points["A"].xy == inputs_points_before["A"].xy != (0.0, 0.0)
    assert c.accept_solution(revision, solve_scene(inputs)) is True
    assert c.solution is not None and not c.solution_stale


def test_a_gesture_is_solved_once_at_its_end_with_auto_solve():
    calls = []

    def solver(inputs):
        calls.append(inputs)
        from sv3dvision.core.solve import solve_scene

        return solve_scene(inputs)

    c = Controller(golden_project(), solver=solver)
    assert len(calls) == 1 and c.solver is solver
    c.begin_gesture()
    for k in range(3):  # a drag: several moves, one undo step
        c.apply(cmd.move_point("A", (100.0 + k, 400.0), gesture=1))
    assert len(calls) == 1 and c.solution_stale
    c.end_gesture()
    assert len(calls) == 2 and not c.solution_stale
    assert calls[-1].points["A"].xy == (102.0, 400.0)
    c.end_gesture()  # a release without a gesture (a line's endpoint) solves nothing more
    assert len(calls) == 2
    c.undo()  # the whole drag
    assert len(calls) == 3 and c.project.points["A"].xy != (102.0, 400.0)


def test_a_gesture_without_auto_solve_leaves_solving_to_the_owner():
    calls = []
    c = Controller(golden_project(), auto_solve=False, solver=lambda inputs: calls.append(1))
    c.begin_gesture()
    c.apply(cmd.move_point("A", (100.0, 400.0), gesture=1))
    c.end_gesture()
    assert calls == [] and c.solution_stale
