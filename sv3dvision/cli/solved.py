"""Open a project, fill missing vanishing lines automatically and solve (app.document), with
the warnings on stderr: what ``measure``, ``export`` and ``report`` share."""

from __future__ import annotations

from ..app.document import Solved, open_project, solve_document
from .common import CommandError, app_errors, refuse_overwrite, say_problems


def load_and_solve(
    path: str,
    command: str,
    *,
    no_auto: bool = False,
    strict: bool = False,
    output: tuple[str | None, str] | None = None,
    force: bool = False,
    require_ok: bool = True,
) -> Solved:
    """The project at ``path`` solved (:func:`~sv3dvision.app.document.solve_document`).

    Prints the load warnings (``strict``: the first one is an error instead) and the
    automatic lines' problems. ``output`` (path, option) is refused before any work when it
    is one of the inputs (or exists, without ``force``). With ``require_ok``, a solution with
    errors is a CommandError (exit 1) naming the first. Raises CommandError (one line) for
    unusable input."""
    with app_errors():
        loaded = open_project(path)
        if output is not None:
            refuse_overwrite(
                output[0],
                output[1],
                force,
                project_file=loaded.path,
                image=loaded.project.image.path,
            )
        say_problems(command, loaded.warnings)
        if strict and loaded.warnings:
            first = loaded.warnings[0]
            raise CommandError(f"--strict: {first.where}: {first.message}")
        solved = solve_document(loaded, auto=not no_auto)
    say_problems(command, solved.line_problems)
    solution = solved.solution
    if require_ok and not solution.ok:
        first = next(p for p in solution.problems if p.severity == "error")
        where = f"{first.where}: " if first.where else ""
        raise CommandError(f"the project does not solve: {where}{first.message}", exit_code=1)
    return solved
