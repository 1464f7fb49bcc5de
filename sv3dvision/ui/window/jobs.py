"""When the GUI solves: the one solve scheduler.

How a solve is scheduled
------------------------
The window's controller has ``auto_solve`` off, so an edit only changes the project. The
:class:`SolveScheduler` follows the controller: every change of the inputs (a new project,
an edit, an undo or a redo) is a *request*. A request starts a solve at once when none is
running; while one runs, further requests only mark the result stale, and when the running
solve ends one new solve starts from the latest project (after a pause as long as the solve
took, so a drag never queues work and redraws stay fluid). Each solve runs the controller's
own solver (:attr:`Controller.solver <sv3dvision.model.controller.Controller.solver>`) on
one worker thread, on a snapshot of the inputs, and hands the result back through
:meth:`Controller.accept_solution <sv3dvision.model.controller.Controller.accept_solution>`,
which refuses a result computed for an older revision. Nothing else in the GUI starts a
solve: the measuring tools and the canvas only edit (a drag is one gesture), and the
timers of the faces and of the 3-D view only redraw after a ``solved`` notification.

Solving is mostly Python, so on the worker thread it competes with the GUI thread for the
interpreter lock; the gap between back-to-back solves keeps redraws fluid.
(A solver *process* was measured too: no gain on a 2-core machine, and a slower first solve.)
"""

from __future__ import annotations

import time
import traceback

from PySide6.QtCore import QCoreApplication, QEventLoop, QObject, QThread, QTimer, Signal, Slot

from ...app.translate import translate
from ...core.problems import Problem

# the controller's changes that change the inputs of a solve
INPUT_CHANGES = ("project", "edit", "undo", "redo")


class _SolveWorker(QObject):
    """Lives on the worker thread; one solve per call."""

    done = Signal(int, object, object)  # revision, Solution | None, error text | None

    @Slot(int, object, object)
    def solve(self, revision: int, inputs, solver) -> None:
        try:
            self.done.emit(revision, solver(inputs), None)
        except Exception:  # a bug in the solver must not take the window down
            self.done.emit(revision, None, traceback.format_exc(limit=3))


class SolveScheduler(QObject):
    """Keeps the controller's solution up to date without blocking the GUI thread (see the
    module doc for when it solves).

    busy_changed(bool) : a solve started / everything is solved.
    """

    busy_changed = Signal(bool)
    _request = Signal(int, object, object)
    RESOLVE_GAP_MS = 40

    def __init__(self, parent: QObject | None = None):
        super().__init__(parent)
        self.controller = None
        self._unsubscribe = None
        self._busy = False
        self._pending = False
        self._solving_for = None  # the controller of the running solve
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
        """A solve is running or will start (the solution shown is not the latest)."""
        return self._busy or self._pending

    def set_controller(self, controller) -> None:
        """Follow ``controller`` (another document) and solve it."""
        self.detach()
        self.controller = controller
        self._unsubscribe = controller.subscribe(self._on_change)
        self.request()

    def detach(self) -> None:
        """Stop following the controller (a running solve's result is dropped)."""
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
        self.controller = None

    def _on_change(self, controller, change) -> None:
        if change.kind in INPUT_CHANGES:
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
        self._solving_for = controller
        self._started_at = time.perf_counter()
        self.busy_changed.emit(True)
        self._request.emit(revision, inputs, controller.solver)

    @Slot(int, object, object)
    def _on_done(self, revision: int, solution, error: str | None) -> None:
        self._busy = False
        self.last_duration_s = time.perf_counter() - self._started_at
        controller = self.controller
        if controller is None:
            return
        if self._solving_for is not controller:
            # solved for the document open before: its revision numbers mean nothing here
            self._pending = True
            self._start_if_pending()
            return
        if solution is None:
            from ...core.solve import Solution

            solution = Solution(
                0,
                0,
                problems=[
                    Problem(
                        "internal_error",
                        translate(
                            "SolveScheduler",
                            "the solver failed unexpectedly; please report this: {error}",
                        ).format(error=(error or "").strip().splitlines()[-1]),
                    )
                ],
            )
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
        self.detach()
        if self._thread.isRunning():
            self._thread.quit()
            self._thread.wait()
