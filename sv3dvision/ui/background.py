"""Solving off the GUI thread.

A solve takes ~0.1–1 s, far too long for a mouse move. :class:`BackgroundSolver` runs
:func:`sv3dvision.core.solve.solve_scene` on one worker QThread with the controller's
snapshot of the inputs and hands the result back through
:meth:`Controller.accept_solution`, which refuses a result computed for an older revision.
Requests coalesce: while a solve runs, further requests only mark "dirty" and one new solve
starts from the latest project when the running one ends, so a drag never queues work.

Solving is mostly Python, so on the worker thread it competes with the GUI thread for the
interpreter lock; a gap as long as the last solve between back-to-back solves (a drag)
keeps redraws fluid.
(A solver *process* was measured too: no gain on a 2-core machine, and a slower first solve.)
"""
from __future__ import annotations

import time
import traceback

from PySide6.QtCore import QCoreApplication, QEventLoop, QObject, QThread, QTimer, Signal, Slot

from ..core.problems import Problem


class _SolveWorker(QObject):
    """Lives on the worker thread; one solve per call."""

    done = Signal(int, object, object)  # revision, Solution | None, error text | None

    @Slot(int, object)
    def solve(self, revision: int, inputs) -> None:
        from ..core.solve import solve_scene  # heavy (scipy.stats): first needed here
        try:
            self.done.emit(revision, solve_scene(inputs), None)
        except Exception:  # a bug in the solver must not take the window down
            self.done.emit(revision, None, traceback.format_exc(limit=3))


class BackgroundSolver(QObject):
    """Keeps the controller's solution up to date without blocking the GUI thread.

    busy_changed(bool) : a solve started / everything is solved.
    """

    busy_changed = Signal(bool)
    _request = Signal(int, object)
    RESOLVE_GAP_MS = 40

    def __init__(self, parent: QObject | None = None):
        super().__init__(parent)
        self.controller = None
        self._busy = False
        self._pending = False
        self.last_duration_s: float | None = None
        self._started_at = 0.0
        self._thread = QThread(self)
        self._thread.setObjectName("sv3dvision-solver")
        self._worker = _SolveWorker()
        self._worker.moveToThread(self._thread)
        self._request.connect(self._worker.solve)
        self._worker.done.connect(self._on_done)
        self._thread.finished.connect(self._worker.deleteLater)
        self._thread.start()

    @property
    def busy(self) -> bool:
        return self._busy or self._pending

    def set_controller(self, controller) -> None:
        self.controller = controller
        self.request()

    def request(self) -> None:
        """The project changed: solve it (now, or as soon as the running solve ends)."""
        if self.controller is None:
            return
        if self._busy:
            self._pending = True
            return
        self._start()

    def _start(self) -> None:
        controller = self.controller
        try:
            revision, inputs = controller.inputs_for_background_solve()
        except ValueError:
            controller.solve()  # fails fast and records why (input_problems), then notifies
            return
        self._busy = True
        self._pending = False
        self._started_at = time.perf_counter()
        self.busy_changed.emit(True)
        self._request.emit(revision, inputs)

    @Slot(int, object, object)
    def _on_done(self, revision: int, solution, error: str | None) -> None:
        self._busy = False
        self.last_duration_s = time.perf_counter() - self._started_at
        controller = self.controller
        if controller is None:
            return
        if solution is None:
            from ..core.solve import Solution
            solution = Solution(0, 0, problems=[Problem(
                "internal_error", "the solver failed unexpectedly; please report this: "
                + (error or "").strip().splitlines()[-1])])
        controller.accept_solution(revision, solution)
        if self._pending or revision != controller.revision:
            # a breath between back-to-back solves (a drag), as long as the solve took: the
            # solver then holds the interpreter at most half the time and redraws stay
            # fluid; the VPs still follow several times a second
            self._pending = True
            gap = max(self.RESOLVE_GAP_MS, int(1000 * (self.last_duration_s or 0)))
            QTimer.singleShot(gap, self._start_if_pending)
        else:
            self.busy_changed.emit(False)

    def _start_if_pending(self) -> None:
        if self._pending and not self._busy and self.controller is not None:
            self._start()

    def wait_idle(self, timeout_s: float = 30.0) -> bool:
        """Process events until no solve is running or pending (tests, screenshots)."""
        end = time.perf_counter() + timeout_s
        app = QCoreApplication.instance()
        while self.busy and time.perf_counter() < end:
            app.processEvents(QEventLoop.AllEvents, 20)
            QThread.msleep(2)
        return not self.busy

    def shutdown(self) -> None:
        """Stop the worker thread (waits for a running solve to end)."""
        self.controller = None
        if self._thread.isRunning():
            self._thread.quit()
            self._thread.wait()
