"""What every command shares: exit codes, one-line messages, writing JSON output, the
app layer's errors as exit codes."""
from __future__ import annotations

import sys
from contextlib import contextmanager
from pathlib import Path

from ..app import audit as app_audit
from ..app import document
from ..io.atomic import atomic_write_text
from ..io.jsonio import dumps_finite

EXIT_OK = 0
EXIT_SOLVE = 1
EXIT_INPUT = 2


class CommandError(Exception):
    """A user error: printed as one line, no traceback."""

    def __init__(self, message: str, exit_code: int = EXIT_INPUT):
        super().__init__(" ".join(message.split()))  # one line, whatever the message held
        self.exit_code = exit_code


@contextmanager
def app_errors():
    """An app DocumentError raised inside becomes a CommandError (exit 1 when the solver
    stopped, 2 for an unusable input)."""
    try:
        yield
    except document.DocumentError as err:
        raise CommandError(str(err), EXIT_SOLVE if err.kind == document.SOLVE
                           else EXIT_INPUT) from None


def _say(command: str | None, level: str, message: str) -> None:
    prefix = f"sv3dvision {command}" if command else "sv3dvision"
    print(f"{prefix}: {level}: {' '.join(str(message).split())}", file=sys.stderr)


def error(command: str | None, message: str) -> None:
    _say(command, "error", message)


def warning(command: str | None, message: str) -> None:
    _say(command, "warning", message)


def say_problems(command: str | None, problems) -> None:
    """Each problem (core.problems.Problem) as one line, "WHERE: MESSAGE", at its severity."""
    for p in problems:
        (error if p.severity == "error" else warning)(
            command, (f"{p.where}: " if p.where else "") + p.message)


def refuse_overwrite(out: str | None, option: str, **protected) -> None:
    """Refuse an output path that is one of the ``protected`` files (the project read, the
    evidence image): a typo must not destroy an input (app.document.refuse_overwrite)."""
    with app_errors():
        document.refuse_overwrite(out, option, **protected)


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
    (:func:`sv3dvision.app.audit.record_command`, same keywords). A log that cannot
    be written is a warning, never a failure of the command."""
    problem = app_audit.record_command(command, **fields)
    if problem:
        warning(command, problem)
