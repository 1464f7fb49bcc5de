"""What every command shares: exit codes, one-line messages, writing JSON output, the
app layer's errors as exit codes."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from ..app import audit as app_audit
from ..app import document
from ..io.atomic import OutputRefused, atomic_write_text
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
        raise CommandError(
            str(err), EXIT_SOLVE if err.kind == document.SOLVE else EXIT_INPUT
        ) from None


# While a command runs (cli.main) its lines are held, in order, and given when it ends: all
# of them, or only the error when it ends with an unusable input (exit 2), whose one line
# must stay the only one ("image file not found" before "nothing can be measured" was two).
_held: list[tuple[str, str]] | None = None


def _say(command: str | None, level: str, message: str) -> None:
    prefix = f"sv3dvision {command}" if command else "sv3dvision"
    line = f"{prefix}: {level}: {' '.join(str(message).split())}"
    if _held is not None:
        _held.append((level, line))
    else:
        print(line, file=sys.stderr)


@contextmanager
def lines_held() -> Iterator[list[tuple[str, str]]]:
    """Hold the lines :func:`error` and :func:`warning` print during the block; yields the
    list of ``(level, line)`` for :func:`give_held_lines`."""
    global _held
    outer, _held = _held, []
    try:
        yield _held
    finally:
        _held = outer


def give_held_lines(held: list[tuple[str, str]], exit_code: int) -> None:
    """Print the held lines: every one, or on exit 2 only the last error (the one line)."""
    if exit_code == EXIT_INPUT:
        errors = [line for level, line in held if level == "error"]
        held = [("error", errors[-1])] if errors else []
    for _, line in held:
        print(line, file=sys.stderr)
    held.clear()


def stop_holding_lines() -> None:
    """Print what is held and print the next lines at once: for a batch, whose lines report
    each input as it goes and are not one command's one line."""
    global _held
    if _held is not None:
        for _, line in _held:
            print(line, file=sys.stderr)
        _held.clear()
    _held = None


def error(command: str | None, message: str) -> None:
    _say(command, "error", message)


def warning(command: str | None, message: str) -> None:
    _say(command, "warning", message)


def say_problems(command: str | None, problems) -> None:
    """Each problem (core.problems.Problem) as one line, "WHERE: MESSAGE", at its severity."""
    for p in problems:
        (error if p.severity == "error" else warning)(
            command, (f"{p.where}: " if p.where else "") + p.message
        )


def refuse_overwrite(
    out: str | None, option: str, force: bool = False, *, keep_projects: bool = True, **protected
) -> None:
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
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace output files that exist already (never the photo or the project read)",
    )


LANGUAGES = ("en", "es")  # as sv3dvision.ui.i18n.LANGUAGES (the CLI starts without Qt)


def add_lang_argument(parser) -> None:
    parser.add_argument(
        "--lang",
        choices=LANGUAGES,
        help="the language of the window or the report (default: the setting chosen in the "
        "window, else the system's); JSON and the project file are the same in every language",
    )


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
    (:func:`sv3dvision.app.audit.record_command`, same keywords). A log that cannot
    be written is a warning, never a failure of the command."""
    problem = app_audit.record_command(command, **fields)
    if problem:
        warning(command, problem)
