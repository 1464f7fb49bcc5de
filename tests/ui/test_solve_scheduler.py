"""ui.window.jobs.SolveScheduler, the one place the GUI starts a solve: it runs the
controller's own solver off the GUI thread, follows the controller's edits, coalesces a
burst into one more solve, and never shows a result computed for another document."""

from __future__ import annotations

import threading

import pytest

from sv3dvision.core.solve import solve_scene
from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.resources import resource_path
from sv3dvision.ui.window.jobs import SolveScheduler

SAMPLE = resource_path("samples", "room.project.json")


class CountingSolver:
    """solve_scene, counted, optionally held until released (a slow solve)."""

    def __init__(self, hold: bool = False):
        self.calls = []
        self.threads = set()
        self.gate = threading.Event()
        if not hold:
            self.gate.set()

    def __call__(self, inputs):
        self.threads.add(threading.get_ident())
        self.calls.append(inputs)
        assert self.gate.wait(30.0)
        return solve_scene(inputs)


def _controller(solver) -> Controller:
    project = load_project(SAMPLE, with_image=False).project
    return Controller(project, auto_solve=False, solver=solver)


@pytest.fixture
def scheduler(qtbot):  # qtbot: the QApplication the worker thread's signals need
    s = SolveScheduler()
    yield s
    s.shutdown()
    s.deleteLater()


def _wait(scheduler):
    assert scheduler.wait_idle(60.0)


def test_it_runs_the_controllers_own_solver_off_the_gui_thread(scheduler):
    solver = CountingSolver()
    c = _controller(solver)
    scheduler.set_controller(c)
    _wait(scheduler)
    assert len(solver.calls) == 1 and c.solution is not None and not c.solution_stale
    assert threading.get_ident() not in solver.threads
    # an edit of the controller is a request: the scheduler follows it by itself
    c.apply(commands.move_point("person_head", (1010.0, 300.0)))
    _wait(scheduler)
    assert len(solver.calls) == 2 and solver.calls[-1].points["person_head"].xy == (1010.0, 300.0)
    scheduler.detach()
    c.apply(commands.move_point("person_head", (1020.0, 300.0)))
    _wait(scheduler)
    assert len(solver.calls) == 2 and c.solution_stale


def test_a_burst_of_edits_during_a_solve_is_one_more_solve(scheduler):
    solver = CountingSolver(hold=True)
    c = _controller(solver)
    scheduler.set_controller(c)
    assert scheduler.busy
    for k in range(5):  # a drag while the first solve runs
        c.apply(commands.move_point("person_head", (1000.0 + k, 300.0), gesture=1))
    solver.gate.set()
    _wait(scheduler)
    assert len(solver.calls) == 2
    assert solver.calls[-1].points["person_head"].xy == (1004.0, 300.0)
    assert c.solution is not None and not c.solution_stale


def test_a_result_for_the_previous_document_is_never_shown(scheduler, qtbot):
    slow = CountingSolver(hold=True)
    first = _controller(slow)
    scheduler.set_controller(first)
    qtbot.waitUntil(lambda: len(slow.calls) == 1)  # the first document's solve is running
    shown = []
    second = _controller(CountingSolver())
    second.subscribe(lambda c, change: change.kind == "solved" and shown.append(c.solution))
    # both documents are at revision 0: only the controller tells their solves apart
    assert first.revision == second.revision == 0
    scheduler.set_controller(second)
    slow.gate.set()
    _wait(scheduler)
    assert first.solution is None  # dropped, not given to either document
    assert len(shown) == 1 and shown[0] is second.solution
    assert len(second.solver.calls) == 1 and second.solver.calls[0] is not slow.calls[0]


def test_the_window_solves_only_through_its_scheduler(make_window, qtbot):
    from .conftest import settle

    w = make_window()
    assert w.open_path(SAMPLE)
    settle(w)
    c = w.controller
    assert not c.auto_solve
    calls = []
    real = c.solve
    c.solve = lambda: calls.append("sync") or real()
    # a point dragged with the measuring tools: live values while it moves, one undo step
    tools = w.measure_tools
    xy = c.project.points["person_head"].xy
    tools.drag_start("person_head")
    for k in range(3):
        tools.drag_move((xy[0] + k, xy[1]))
    tools.drag_end()
    settle(w)
    assert calls == []  # nothing solved on the GUI thread
    assert not c.solution_stale and c.solution is not None
