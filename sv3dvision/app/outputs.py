"""The output rule: every file a command or the window writes is planned, then checked,
before anything is written.

    plan = plan_outputs([out, *side_files], protected={"image": photo, "project file": proj},
                        force=args.force)
    write_files([(o.path, data) for o, data in zip(plan, contents)])   # io.atomic

:func:`plan_outputs` refuses, with one :class:`OutputRefused` (one line, exit 2 on the command
line), a path that

* is one of the ``protected`` inputs -- the photo, the project read -- (also through a
  symbolic or hard link), even with ``force``: evidence is never overwritten;
* is written twice in one plan (two outputs, or a side file and the main one);
* is a folder, a block device or a socket, or lies in a folder that does not exist;
* is an existing project file, when the output is not a project (``keep_projects``), even
  with ``force``: `analyze --out-dir` once replaced a project with a summary;
* holds a regular file already, unless ``force`` (``--force``, or the window's
  confirmation naming the files): :class:`OutputExists`, whose ``outputs`` are the files
  that would be replaced.

A character device or FIFO (``/dev/null``, ``/dev/stdout``, a named pipe) is written in
place and never counts as "existing". Symbolic links are followed and the rule applied to
their target (see :mod:`sv3dvision.io.atomic` and resources/docs/robustness.md).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from ..io.atomic import FILE, NEW, STREAM, OutputRefused, output_kind, resolved, write_files
from ..io.project import is_project_file

__all__ = [
    "FILE",
    "NEW",
    "STREAM",
    "Output",
    "OutputExists",
    "OutputRefused",
    "plan_outputs",
    "write_files",
]


@dataclass(frozen=True)
class Output:
    """One planned output. path: as given; target: with symbolic links followed; kind:
    NEW, FILE (an existing regular file, replaced atomically) or STREAM (written in place)."""

    path: Path
    target: Path
    kind: str

    @property
    def replaces(self) -> bool:
        return self.kind == FILE


class OutputExists(OutputRefused):
    """Files of the plan exist already; ``outputs`` lists them (the window names them in its
    confirmation, the command line asks for --force)."""

    def __init__(self, outputs: list[Output]):
        self.outputs = list(outputs)
        first = self.outputs[0].path
        n = len(self.outputs) - 1
        more = f" (and {n} more file(s) of this output)" if n else ""
        super().__init__(f"{first}: the file exists{more}; use --force to replace it")


def _same_file(a: Path, b: Path) -> bool:
    if os.path.normcase(a) == os.path.normcase(b):
        return True
    try:
        return os.path.samefile(a, b)  # a hard link, a case-insensitive file system
    except OSError:
        return False


# What must not be written over: {label: path} or paths (labelled "input"); None is skipped.
_MaybePath = str | os.PathLike[str] | None
Protected = Mapping[str, _MaybePath] | Iterable[_MaybePath]


def _protected_items(protected: Protected) -> list[tuple[str, Path]]:
    items = (
        protected.items() if isinstance(protected, Mapping) else (("input", p) for p in protected)
    )
    return [(label, resolved(p)) for label, p in items if p is not None and str(p) not in ("", "-")]


def plan_outputs(
    paths: Iterable[str | os.PathLike[str]],
    protected: Protected = (),
    force: bool = False,
    keep_projects: bool = False,
) -> list[Output]:
    """The checked plan of ``paths`` (in order), or OutputRefused (see the module doc).

    protected : {label: path} (labels such as "image", "project file" name the input in the
    message) or paths; None entries are ignored. keep_projects : an existing project file
    is refused even with ``force`` (an output that is not a project -- a summary, an
    export, a report -- never replaces one). Nothing is written here."""
    shields = _protected_items(protected)
    plan: list[Output] = []
    for p in paths:
        path = Path(p)
        kind = output_kind(path)
        target = resolved(path)
        for label, shield in shields:
            if _same_file(target, shield):
                raise OutputRefused(f"{path}: refusing to overwrite the {label} ({shield})")
        for other in plan:
            if kind != STREAM and _same_file(target, other.target):
                raise OutputRefused(
                    f"{path}: written twice by one command (also as "
                    f"{other.path}); choose another name"
                )
        if keep_projects and kind == FILE and is_project_file(target):
            raise OutputRefused(
                f"{path}: is a project file; this output never replaces one (choose another name)"
            )
        plan.append(Output(path, target, kind))
    existing = [o for o in plan if o.replaces]
    if existing and not force:
        raise OutputExists(existing)
    return plan
