"""Undoable edits of several vanishing lines at once (the GUI's line inspector).

Built on :class:`~sv3dvision.model.commands.Edit` (snapshot undo, validation), so each is
one undo step however many lines it touches. A line is named by ``(axis, index)`` into
``project.vanishing_lines[axis]``; indices refer to the project *before* the edit.
"""

from __future__ import annotations

from collections.abc import Iterable

from ..core import AXES
from ..core.auto import AutoResult
from .autolines import apply_auto_lines
from .commands import Edit, ModelError
from .project import Project, Segment, as_segment
from .validate import Finding

LineRef = tuple[str, int]


def _check_axis(axis: str) -> None:
    if axis not in AXES:
        raise ModelError(
            [Finding("vanishing_lines", f'unknown axis "{axis}" (expected X, Y or Z)')]
        )


def _take(project: Project, selection: list[LineRef]) -> list[Segment]:
    """Remove the selected lines from ``project``; returns them in selection order."""
    taken = []
    for axis, index in selection:
        _check_axis(axis)
        lines = project.vanishing_lines.get(axis, [])
        if not 0 <= index < len(lines):
            raise ModelError([Finding(f"vanishing_lines.{axis}[{index}]", "no such line")])
        taken.append(lines[index])
    # delete from the back so earlier indices stay valid
    for axis, index in sorted(set(selection), key=lambda r: (r[0], -r[1])):
        del project.vanishing_lines[axis][index]
    return taken


def _plural(n: int) -> str:
    return f"{n} line{'s' if n != 1 else ''}"


def reassign_lines(selection: list[LineRef], to_axis: str) -> Edit:
    """Move the selected lines to direction ``to_axis`` (appended, in selection order)."""
    selection = list(dict.fromkeys(selection))

    def mutate(project: Project) -> None:
        _check_axis(to_axis)
        moving = [r for r in selection if r[0] != to_axis]
        segs = _take(project, moving)
        project.vanishing_lines.setdefault(to_axis, []).extend(segs)

    return Edit(f"Reassign {_plural(len(selection))} to {to_axis}", mutate)


def remove_lines(selection: list[LineRef], label: str | None = None) -> Edit:
    """Remove the selected lines (e.g. delete, or mark as outliers: the solve ignores them)."""
    selection = list(dict.fromkeys(selection))

    def mutate(project: Project) -> None:
        _take(project, selection)

    return Edit(label or f"Delete {_plural(len(selection))}", mutate)


def add_lines(axis: str, segments: list[Segment], label: str | None = None) -> Edit:
    """Append ``segments`` (distorted px ``(u1, v1, u2, v2)``) to direction ``axis``."""
    segs = [as_segment(s) for s in segments]

    def mutate(project: Project) -> None:
        _check_axis(axis)
        project.vanishing_lines.setdefault(axis, []).extend(segs)

    return Edit(label or f"Add {_plural(len(segs))} to {axis}", mutate)


def use_auto_lines(result: AutoResult, axes: list[str]) -> Edit:
    """Replace the lines of ``axes`` with the automatic ones of ``result`` (one undo step).

    The other axes keep the user's lines; :func:`~sv3dvision.model.autolines.apply_auto_lines`
    decides the weighting and takes k1/k2 only when the project has none."""
    axes = list(axes)

    def mutate(project: Project) -> None:
        for a in axes:
            _check_axis(a)
            project.vanishing_lines.pop(a, None)
        filled = apply_auto_lines(project, result)
        for a in axes:
            if a not in filled:  # the extraction found no such direction: say so, keep none
                project.vanishing_lines[a] = []

    return Edit(f"Automatic lines ({', '.join(axes)})", mutate)


# --- outliers: kept in project.outlier_lines (saved), never solved ---------------------------


def _segments(segments: Iterable[Iterable[float]]) -> list[Segment]:
    return [as_segment(s) for s in segments]


def mark_outliers(selection: list[LineRef], label: str | None = None) -> Edit:
    """Take the selected lines out of the solve and keep them as outliers (one undo step)."""
    selection = list(dict.fromkeys(selection))

    def mutate(project: Project) -> None:
        project.outlier_lines.extend(_take(project, selection))

    return Edit(label or f"Mark {_plural(len(selection))} as outlier", mutate)


def add_outliers(segments: Iterable[Iterable[float]], label: str | None = None) -> Edit:
    """Record ``segments`` as outliers (e.g. those the automatic extraction rejected)."""
    segs = _segments(segments)

    def mutate(project: Project) -> None:
        known = set(project.outlier_lines)  # a re-run of the extraction finds them again
        project.outlier_lines.extend(s for s in dict.fromkeys(segs) if s not in known)

    return Edit(label or f"Add {_plural(len(segs))} as outliers", mutate)


def _drop_outliers(project: Project, segs: list[Segment]) -> None:
    drop = set(segs)
    project.outlier_lines = [s for s in project.outlier_lines if tuple(s) not in drop]


def forget_outliers(segments: Iterable[Iterable[float]], label: str | None = None) -> Edit:
    """Delete outlier lines (they are not solved either way; this forgets them)."""
    segs = _segments(segments)

    def mutate(project: Project) -> None:
        _drop_outliers(project, segs)

    return Edit(label or f"Delete {_plural(len(segs))} (outliers)", mutate)


def use_outliers(axis: str, segments: Iterable[Iterable[float]], label: str | None = None) -> Edit:
    """Give outlier lines the direction ``axis`` again (appended to its lines)."""
    segs = _segments(segments)

    def mutate(project: Project) -> None:
        _check_axis(axis)
        _drop_outliers(project, segs)
        project.vanishing_lines.setdefault(axis, []).extend(segs)

    return Edit(label or f"Use {_plural(len(segs))} (outliers) as {axis}", mutate)
