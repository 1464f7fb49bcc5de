"""Command line: ``sv3dvision <command> ...``.

Each command is a module of this package with ``NAME``, ``HELP``, ``add_arguments(parser)``
and ``run(args) -> int``; adding one (analyze, export, report, gui) is one module plus one
entry in :data:`COMMANDS`. A command module imports heavy or GUI dependencies (Qt,
pyvista) inside ``run`` only: the command line must start on a machine with no display,
and tests/test_layers.py imports every module of this package with Qt blocked.

``sv3dvision IMAGE|PROJECT`` (no command) is ``sv3dvision gui IMAGE|PROJECT``.

Exit codes: 0 success; 1 the solve reported errors (the JSON is still written, its
"problems" say why); 2 unusable input (bad project file, unreadable image, bad arguments).
A user error is one line on stderr, never a Python traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from ..io.atomic import OutputRefused
from ..version import program_version
from .common import (
    EXIT_INPUT,
    EXIT_SOLVE,
    CommandError,
    error,
    give_held_lines,
    lines_held,
    warning,
)
from .streams import library_output_captured, quiet_libraries, safe_streams

COMMANDS = ("measure", "analyze", "calibrate", "export", "report", "gui")

# What `pip install sv3dvision` leaves out (the `gui` extra): gui and report need them.
DESKTOP_MODULES = ("PySide6", "shiboken6", "pyvista", "pyvistaqt", "vtk", "vtkmodules")

EPILOG = """exit codes: 0 success; 1 the solve reported errors (the JSON still says why);
2 unusable input (bad project file, unreadable image, bad arguments)."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sv3dvision",
        description="Metric analysis of a scene from a single photograph.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"sv3dvision {program_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        module = importlib.import_module(f"{__name__}.{name}")
        p = sub.add_parser(
            module.NAME,
            help=module.HELP,
            description=module.__doc__,
            epilog=EPILOG,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        module.add_arguments(p)
        p.set_defaults(run=module.run)
    return parser


def default_to_gui(argv: list[str]) -> list[str]:
    """``sv3dvision IMAGE|PROJECT`` opens the window: when the first argument is neither a
    command nor an option (``--help``, ``--version``), ``gui`` is put in front of it."""
    if argv and argv[0] not in COMMANDS and not argv[0].startswith("-"):
        return ["gui", *argv]
    return list(argv)


def missing_desktop_library(err: ImportError) -> str | None:
    """The one-line message for an import of the desktop stack that failed, or None when
    ``err`` is about something else (a bug, which must not be hidden)."""
    name = (getattr(err, "name", None) or "").split(".")[0]
    if isinstance(err, ModuleNotFoundError) and name in DESKTOP_MODULES:
        return (
            f"this command needs the desktop libraries ({name} is not installed): "
            "pip install 'sv3dvision[gui]'"
        )
    text = str(err)
    if "cannot open shared object file" in text:
        library = text.split(":")[0].strip()
        return (
            f"the desktop libraries could not load ({library} is missing): on Debian or "
            "Ubuntu run scripts/install-system-packages.sh --gui"
        )
    return None


def main(argv: list[str] | None = None) -> int:
    safe_streams()
    parser = build_parser()
    args = parser.parse_args(default_to_gui(sys.argv[1:] if argv is None else argv))
    if not getattr(args, "run", None):
        parser.print_help(sys.stderr)
        return EXIT_INPUT
    if args.command == "gui":  # the window runs for hours and shows its own messages
        return run_command(args)
    quiet_libraries()
    with lines_held() as held:
        try:
            with library_output_captured() as chatter:
                code = run_command(args)
        except BaseException:  # a program error: what was said before its traceback
            give_held_lines(held, EXIT_SOLVE)
            raise
        give_held_lines(held, code)
    if chatter and code != EXIT_INPUT:  # after an error its line stays the only one
        warning(args.command, chatter[0])
    return code


def run_command(args) -> int:
    """``args.run(args)`` with every user error as one line and its exit code."""
    try:
        return args.run(args)
    except CommandError as err:
        error(args.command, str(err))
        return err.exit_code
    except OutputRefused as err:  # the output rule, from wherever a file is written
        error(args.command, str(err))
        return EXIT_INPUT
    except ImportError as err:
        message = missing_desktop_library(err)
        if message is None:
            raise
        error(args.command, message)
        return EXIT_INPUT
    except KeyboardInterrupt:
        error(args.command, "interrupted")
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
