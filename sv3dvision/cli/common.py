"""What every command shares: exit codes, one-line messages, writing JSON output."""
from __future__ import annotations

import sys
from pathlib import Path

from ..io.atomic import OutputRefused, atomic_write_text
from ..io.jsonio import dumps_finite

EXIT_OK = 0
EXIT_SOLVE = 1
EXIT_INPUT = 2


def solve_guarded(controller_factory):
    """``controller_factory()`` (which solves), with a geometry error that escaped the solver
    turned into a one-line CommandError (exit 1): the solver is meant to return such cases as
    problems, so this is a program error to report, but the user gets words, not a traceback."""
    from ..core.problems import GeometryError
    try:
        return controller_factory()
    except GeometryError as err:
        raise CommandError(f"the solver stopped on a case it does not handle ({err}); nothing was "
                           "measured. Please report this with the project file", EXIT_SOLVE) from None


class CommandError(Exception):
    """A user error: printed as one line, no traceback."""

    def __init__(self, message: str, exit_code: int = EXIT_INPUT):
        super().__init__(" ".join(message.split()))  # one line, whatever the message held
        self.exit_code = exit_code


def _say(command: str | None, level: str, message: str) -> None:
    prefix = f"sv3dvision {command}" if command else "sv3dvision"
    print(f"{prefix}: {level}: {' '.join(str(message).split())}", file=sys.stderr)


def error(command: str | None, message: str) -> None:
    _say(command, "error", message)


def warning(command: str | None, message: str) -> None:
    _say(command, "warning", message)


def refuse_overwrite(out: str | None, option: str, force: bool = False, *,
                     keep_projects: bool = True, **protected) -> None:
    """Check the output path ``out`` by the output rule (sv3dvision.app.outputs): never one
    of the ``protected`` files (the project read, the evidence image), a folder or a
    missing folder, nor (``keep_projects``, for every output that is not a project) an
    existing project file; an existing file only with ``force`` (--force). Raises
    CommandError."""
    if out is None or out == "-":
        return
    from ..app.outputs import OutputRefused, plan_outputs
    shields = {what.replace("_", " "): path for what, path in protected.items()}
    try:
        plan_outputs([out], shields, force=force, keep_projects=keep_projects)
    except OutputRefused as err:
        raise CommandError(f"{option} {err}") from None


def checked_output_file(out: str, option: str, force: bool = False, **protected) -> Path:
    """The path of a file output, checked by :func:`refuse_overwrite` before any work is
    spent on it."""
    refuse_overwrite(out, option, force, **protected)
    return Path(out)


def add_force_argument(parser) -> None:
    parser.add_argument("--force", action="store_true",
                        help="replace output files that exist already (never the photo or "
                             "the project read)")


def write_json(data, out: str | None) -> None:
    """``data`` as JSON (finite numbers only) to the file ``out`` (atomically) or stdout."""
    text = dumps_finite(data)
    if out is None or out == "-":
        try:
            sys.stdout.write(text)
            sys.stdout.flush()
        except BrokenPipeError:  # e.g. piped into `head`; not an error of ours
            pass
        return
    try:
        atomic_write_text(Path(out), text)
    except OutputRefused as err:
        raise CommandError(str(err)) from None
    except OSError as err:
        raise CommandError(f"{out}: cannot write the output ({err.strerror or err})") from None


def audit(command: str, **fields) -> None:
    """Append what ``command`` computed to the audit log
    (:func:`sv3dvision.io.audit_log.record_computation`, same keywords). A log that cannot
    be written is a warning, never a failure of the command."""
    from ..io import audit_log
    problem = audit_log.record_computation(command, argv=sys.argv[1:], **fields)
    if problem:
        warning(command, problem)
