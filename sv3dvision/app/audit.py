"""The audit records the two shells write (:mod:`sv3dvision.io.audit_log` keeps the file).

A record never stops the work: each function returns None, or a one-line message saying
why the log could not be written, for the shell to show as a warning.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..io import audit_log

if TYPE_CHECKING:
    from ..core.solve import Solution
    from ..model.project import Project


def record_command(command: str, *, argv: list[str] | None = None, **fields: Any) -> str | None:
    """What a command (``measure``, ``analyze``, ``export``, ``report``) computed: the input
    files with their SHA-256, the inputs, the results, the outputs with their SHA-256, and
    the command line (``argv``, default ``sys.argv[1:]``). ``fields`` are those of
    :func:`~sv3dvision.io.audit_log.record_computation` (``loaded=`` takes a
    :class:`~sv3dvision.app.document.Document`)."""
    return audit_log.record_computation(
        command, argv=sys.argv[1:] if argv is None else argv, **fields
    )


def record_window(
    event: str,
    project: Project,
    solution: Solution | None,
    *,
    project_path: str | os.PathLike[str] | None,
    unsaved_changes: bool,
    outputs: Iterable[str | os.PathLike[str]],
    **extra: Any,
) -> str | None:
    """What left the window (``export``, ``report``): the files written (absolute paths),
    the project file (None: not saved yet), whether the project had unsaved changes, a
    summary of the inputs and of the results, and ``extra`` (e.g. ``format=``, ``case=``);
    ``source`` is "gui"."""
    return audit_log.record(
        event,
        source="gui",
        outputs=[str(Path(f).resolve()) for f in outputs],
        project_file=None if project_path is None else str(project_path),
        unsaved_changes=unsaved_changes,
        inputs=audit_log.inputs_summary(project),
        results=None if solution is None else audit_log.results_summary(solution.as_dict()),
        **extra,
    )
