"""The controller both the GUI and the command line drive.

It owns the :class:`~sv3dvision.model.project.Project`, pushes edits through the
:class:`~sv3dvision.model.commands.CommandStack`, re-solves with
:func:`sv3dvision.core.solve.solve_scene` after every change and tells subscribers through
plain callbacks (no Qt signals, so it runs and is tested without a GUI). Reading and writing
files is not done here: io loads a Project and hands it over (:meth:`Controller.replace`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..core.problems import Problem
from ..core.scene import SceneInputs
from ..core.solve import Solution, solve_scene
from .commands import Command, CommandStack
from .project import Project, scene_inputs

# What changed, for subscribers: "project" (a new project was set), "edit", "undo", "redo",
# "solved" (a new solution), "clean" (saved/dirty state changed).
EVENTS = ("project", "edit", "undo", "redo", "solved", "clean")


@dataclass(frozen=True)
class Change:
    """One notification. ``label`` is the command's label for edit/undo/redo."""

    kind: str
    label: str | None = None


Subscriber = Callable[["Controller", Change], None]


class Controller:
    """Project + undo stack + latest solution.

    auto_solve : re-solve synchronously after every change, except inside a gesture
        (:meth:`begin_gesture` .. :meth:`end_gesture`, a drag), which is solved once at its
        end. The GUI turns it off: its solve scheduler (``ui.window.jobs``) solves in the
        background instead, with :attr:`solver`.
    solver : ``SceneInputs -> Solution`` (default :func:`~sv3dvision.core.solve.solve_scene`).
    """

    def __init__(
        self,
        project: Project,
        *,
        auto_solve: bool = True,
        solver: Callable[[SceneInputs], Solution] = solve_scene,
    ):
        self.project = project
        self.stack = CommandStack()
        self.auto_solve = auto_solve
        self._solver = solver
        self._subscribers: list[Subscriber] = []
        self.solution: Solution | None = None
        # Problems of the inputs that stop a solve before the solver runs (unknown image size).
        self.input_problems: list[Problem] = []
        self._solution_stale = True
        self._in_gesture = False
        # Bumped on every change of the project: a solution computed elsewhere (a worker
        # thread) is only accepted for the revision it was computed from.
        self.revision = 0
        if auto_solve:
            self.solve()

    # --- subscriptions -------------------------------------------------------------------
    def subscribe(self, callback: Subscriber) -> Callable[[], None]:
        """Call ``callback(controller, change)`` on every change; returns an unsubscribe."""
        self._subscribers.append(callback)

        def unsubscribe() -> None:
            if callback in self._subscribers:
                self._subscribers.remove(callback)

        return unsubscribe

    def _notify(self, kind: str, label: str | None = None) -> None:
        change = Change(kind, label)
        for callback in list(self._subscribers):
            callback(self, change)

    # --- state ---------------------------------------------------------------------------
    @property
    def dirty(self) -> bool:
        """True when the project differs from what was last saved or loaded."""
        return not self.stack.is_clean()

    @property
    def solver(self) -> Callable[[SceneInputs], Solution]:
        """The solver this controller was made with (``SceneInputs -> Solution``)."""
        return self._solver

    @property
    def solution_stale(self) -> bool:
        """True when the project changed since the last solve."""
        return self._solution_stale

    def mark_saved(self) -> None:
        was_dirty = self.dirty
        self.stack.set_clean()
        if was_dirty:
            self._notify("clean")

    def replace(self, project: Project) -> None:
        """Start over with ``project`` (a file was opened): history cleared, state clean."""
        self.project = project
        self.stack.clear()
        self.revision += 1
        self._solution_stale = True
        self._notify("project")
        if self.auto_solve:
            self.solve()

    # --- edits ---------------------------------------------------------------------------
    def _changed(self, kind: str, label: str | None, was_dirty: bool) -> None:
        self.revision += 1
        self._solution_stale = True
        self._notify(kind, label)
        if self.dirty != was_dirty:
            self._notify("clean")
        if self.auto_solve and not self._in_gesture:
            self.solve()

    def apply(self, command: Command) -> None:
        """Do ``command`` and record it. A refused edit raises ModelError, changes nothing
        and notifies no one."""
        was_dirty = self.dirty
        self.stack.push(command, self.project)
        self._changed("edit", command.label, was_dirty)

    def begin_gesture(self) -> None:
        """A drag starts: with :attr:`auto_solve`, its edits are solved once, at its end."""
        self._in_gesture = True

    def end_gesture(self) -> None:
        """The mouse was released: the next move starts a new undo step; with
        :attr:`auto_solve`, the gesture's edits are solved now."""
        self.stack.seal()
        was_in_gesture, self._in_gesture = self._in_gesture, False
        if was_in_gesture and self.auto_solve and self._solution_stale:
            self.solve()

    def undo(self) -> str | None:
        was_dirty = self.dirty
        label = self.stack.undo(self.project)
        if label is not None:
            self._changed("undo", label, was_dirty)
        return label

    def redo(self) -> str | None:
        was_dirty = self.dirty
        label = self.stack.redo(self.project)
        if label is not None:
            self._changed("redo", label, was_dirty)
        return label

    # --- solving -------------------------------------------------------------------------
    def inputs_for_background_solve(self) -> tuple[int, SceneInputs]:
        """``(revision, SceneInputs)`` of the current project, independent of later edits, for
        solving off the GUI thread; hand the result to :meth:`accept_solution`. Raises
        ValueError when the image size is unknown."""
        return self.revision, scene_inputs(self.project.copy())

    def accept_solution(self, revision: int, solution: Solution) -> bool:
        """Take a solution computed from :meth:`inputs_for_background_solve`; refused (False)
        when the project changed since, so a late result never shows for newer inputs."""
        if revision != self.revision:
            return False
        self.input_problems = []
        self.solution = solution
        self._solution_stale = False
        self._notify("solved")
        return True

    def solve(self) -> Solution | None:
        """Solve the current project; the result is also kept in :attr:`solution`.

        Returns None (and sets :attr:`input_problems`) when the inputs cannot even be formed,
        e.g. the image size is unknown because the image could not be read.
        """
        try:
            inputs = scene_inputs(self.project)
        except ValueError as err:
            field, _, message = str(err).partition(": ")
            self.input_problems = [Problem("image_size_unknown", message or str(err), field)]
            self.solution = None
        else:
            self.input_problems = []
            self.solution = self._solver(inputs)
        self._solution_stale = False
        self._notify("solved")
        return self.solution
