"""What every command shares: exit codes, one-line messages, writing JSON output."""
from __future__ import annotations

import sys
from pathlib import Path

from ..io.atomic import atomic_write_text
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


def refuse_overwrite(out: str | None, option: str, **protected) -> None:
    """Refuse an output path that is one of the ``protected`` files (the project read, the
    evidence image): a typo must not destroy an input."""
    if out is None or out == "-":
        return
    target = Path(out).resolve()
    for what, path in protected.items():
        if path is not None and target == Path(path).resolve():
            raise CommandError(f"{option} {out}: refusing to overwrite the {what.replace('_', ' ')}")


def checked_output_file(out: str, option: str, **protected) -> Path:
    """The path of a file output: not one of the ``protected`` inputs, in a folder that
    exists (said before any work is spent on it)."""
    refuse_overwrite(out, option, **protected)
    path = Path(out)
    if not path.parent.is_dir():
        raise CommandError(f"{option} {out}: the folder does not exist")
    return path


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
