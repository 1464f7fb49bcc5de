"""Undoable edits of a Project and the stack that records them (plain Python, no Qt).

Every change the user makes is a :class:`Command` pushed on a :class:`CommandStack`:
``do`` applies it, ``undo`` restores the state before it. The concrete command,
:class:`Edit`, is snapshot based: it records the project before and after the change, so
undo is exact whatever the change touched (renaming a point rewrites every reference to
it). Projects are small (hundreds of points), so a snapshot costs little, and consecutive
drags of the same thing merge into one command.

An edit that would leave the project inconsistent (a 'through' naming a missing point, a
cycle, a measurement with the wrong number of points) is refused with :class:`ModelError`
and the project is left as it was.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Hashable
from dataclasses import dataclass, fields, replace
from typing import Any

from ..core import AXES
from .project import (
    FaceSpec,
    Measurement,
    Point,
    Project,
    Reference,
    Segment,
    Take,
    as_pair,
    as_segment,
)
from .validate import Finding, check_project


class ModelError(Exception):
    """An edit refused because it would make the project inconsistent.

    ``findings`` lists every problem; ``str(err)`` is the first as one line.
    """

    def __init__(self, findings: list[Finding] | str):
        if isinstance(findings, str):
            findings = [Finding("project", findings)]
        self.findings = list(findings)
        first = str(self.findings[0])
        more = len(self.findings) - 1
        super().__init__(first + (f" (and {more} more)" if more else ""))


def _restore(project: Project, snapshot: Project) -> None:
    """Make ``project`` equal to ``snapshot`` in place (callers keep their reference)."""
    for f in fields(Project):
        setattr(project, f.name, copy.deepcopy(getattr(snapshot, f.name)))


class Command:
    """Base of undoable commands. ``label`` is shown in the Edit menu ("Undo Move point A")."""

    label: str = ""
    merge_key: Hashable | None = None

    def do(self, project: Project) -> None:
        raise NotImplementedError

    def undo(self, project: Project) -> None:
        raise NotImplementedError

    def merge(self, other: Command) -> bool:
        """Absorb ``other`` (already done, right after self) into self; True if absorbed."""
        return False


class Edit(Command):
    """A change made by ``mutate(project)``, undone by restoring the snapshot before it.

    merge_key : edits with the same non-None key pushed one after the other merge into one
        (a drag produces many moves but one undo step).
    validate : check the project after the change and refuse (ModelError) if inconsistent.
    """

    def __init__(
        self,
        label: str,
        mutate: Callable[[Project], None],
        *,
        merge_key: Hashable | None = None,
        validate: bool = True,
    ):
        self.label = label
        self.merge_key = merge_key
        self._mutate = mutate
        self._validate = validate
        self._before: Project | None = None
        self._after: Project | None = None

    def do(self, project: Project) -> None:
        if self._after is not None:  # redo
            _restore(project, self._after)
            return
        before = project.copy()
        try:
            self._mutate(project)
            if self._validate:
                findings = check_project(project)
                if findings:
                    raise ModelError(findings)
        except BaseException:
            _restore(project, before)
            raise
        self._before = before
        self._after = project.copy()

    def undo(self, project: Project) -> None:
        assert self._before is not None, "undo of a command that was never done"
        _restore(project, self._before)

    def merge(self, other: Command) -> bool:
        if (
            self.merge_key is None
            or not isinstance(other, Edit)
            or other.merge_key != self.merge_key
            or other._after is None
        ):
            return False
        self._after = other._after
        return True


class CommandStack:
    """Linear undo history with a clean (saved) mark.

    ``index`` is the number of commands currently applied. The clean mark is the index at
    the last save; the project is dirty whenever the index differs from it (or the history
    that led to the mark was discarded).
    """

    def __init__(self, max_depth: int = 1000):
        self._commands: list[Command] = []
        self._index = 0
        self._clean: int | None = 0
        self._sealed = True  # nothing to merge into at the start
        self.max_depth = max_depth

    # --- state -------------------------------------------------------------------------
    @property
    def index(self) -> int:
        return self._index

    def __len__(self) -> int:
        return len(self._commands)

    def can_undo(self) -> bool:
        return self._index > 0

    def can_redo(self) -> bool:
        return self._index < len(self._commands)

    def undo_label(self) -> str | None:
        return self._commands[self._index - 1].label if self.can_undo() else None

    def redo_label(self) -> str | None:
        return self._commands[self._index].label if self.can_redo() else None

    def is_clean(self) -> bool:
        return self._clean == self._index

    def set_clean(self) -> None:
        """Mark the current state as saved."""
        self._clean = self._index
        self._sealed = True  # a later drag must not merge into the saved state

    def seal(self) -> None:
        """End the current gesture: the next command will not merge into the last one."""
        self._sealed = True

    def clear(self) -> None:
        self._commands.clear()
        self._index = 0
        self._clean = 0
        self._sealed = True

    # --- changes -----------------------------------------------------------------------
    def push(self, command: Command, project: Project) -> bool:
        """Do ``command`` on ``project`` and record it. Returns True if it merged into the
        previous command. If ``do`` raises, nothing is recorded (and the command must leave
        the project unchanged, as :class:`Edit` does)."""
        command.do(project)
        del self._commands[self._index :]
        if self._clean is not None and self._clean > self._index:
            self._clean = None  # the saved state was in the discarded redo history
        top = self._commands[-1] if self._commands else None
        if top is not None and not self._sealed and top.merge(command):
            if self._clean == self._index:
                self._clean = None  # the saved state itself was changed by the merge
            return True
        self._commands.append(command)
        self._index += 1
        self._sealed = False
        if len(self._commands) > self.max_depth:
            drop = len(self._commands) - self.max_depth
            del self._commands[:drop]
            self._index -= drop
            if self._clean is not None:
                self._clean = self._clean - drop if self._clean >= drop else None
        return False

    def undo(self, project: Project) -> str | None:
        """Undo the last command; returns its label (None if there was nothing to undo)."""
        if not self.can_undo():
            return None
        self._index -= 1
        command = self._commands[self._index]
        command.undo(project)
        self._sealed = True
        return command.label

    def redo(self, project: Project) -> str | None:
        if not self.can_redo():
            return None
        command = self._commands[self._index]
        command.do(project)
        self._index += 1
        self._sealed = True
        return command.label


# --- the edits the program offers --------------------------------------------------------


def _require_point(project: Project, name: str) -> Point:
    if name not in project.points:
        raise ModelError([Finding(f"points.{name}", f'no point named "{name}"')])
    return project.points[name]


def add_point(name: str, point: Point) -> Edit:
    def mutate(project: Project) -> None:
        if name in project.points:
            raise ModelError([Finding(f"points.{name}", f'a point named "{name}" already exists')])
        project.points[name] = copy.deepcopy(point)

    return Edit(f"Add point {name}", mutate)


def move_point(name: str, xy: tuple[float, float], gesture: Hashable = None) -> Edit:
    """Move a point's image position; consecutive moves of the same point merge (pass a
    ``gesture`` id, e.g. a press counter, to keep separate drags apart)."""

    def mutate(project: Project) -> None:
        _require_point(project, name).xy = (float(xy[0]), float(xy[1]))

    return Edit(f"Move point {name}", mutate, merge_key=("move_point", name, gesture))


def set_point(name: str, point: Point) -> Edit:
    """Replace a point (constraint, through, known xyz)."""

    def mutate(project: Project) -> None:
        _require_point(project, name)
        project.points[name] = copy.deepcopy(point)

    return Edit(f"Change point {name}", mutate)


def remove_point(name: str) -> Edit:
    """Remove a point. Refused while other points, references or measurements use it: the
    user removes those first, so nothing disappears without being seen."""

    def mutate(project: Project) -> None:
        _require_point(project, name)
        users = project.dependents(name)
        if users:
            raise ModelError([Finding(f"points.{name}", f"still used by {', '.join(users)}")])
        del project.points[name]

    return Edit(f"Remove point {name}", mutate)


@dataclass(frozen=True)
class Removal:
    """What deleting a point takes with it: the point, the points constructed from it
    (directly or not, in dependency order, the point first), the measurements and faces
    (ids) and the references (indices) that use any of them."""

    points: tuple[str, ...]
    measurements: tuple[str, ...]
    references: tuple[int, ...]
    faces: tuple[str, ...]

    @property
    def others(self) -> int:
        """How many things go besides the point itself."""
        return (
            len(self.points) - 1 + len(self.measurements) + len(self.references) + len(self.faces)
        )


def removal_of(project: Project, name: str) -> Removal:
    """What :func:`remove_point_with_dependents` of ``name`` removes (nothing is changed)."""
    _require_point(project, name)
    gone = [name]
    changed = True
    while changed:
        changed = False
        for other, p in project.points.items():
            if other not in gone and any(q in gone for q in p.through_ids()):
                gone.append(other)
                changed = True
    used = set(gone)
    return Removal(
        tuple(gone),
        tuple(m.id for m in project.measurements if used & set(m.points)),
        tuple(i for i, r in enumerate(project.references) if used & set(r.points)),
        tuple(f.id for f in project.faces if used & set(f.points)),
    )


def remove_point_with_dependents(name: str) -> Edit:
    """Delete point ``name`` and everything :func:`removal_of` lists, as one undo step (the
    GUI first tells the user what goes)."""

    def mutate(project: Project) -> None:
        plan = removal_of(project, name)
        gone = set(plan.points)
        project.measurements = [m for m in project.measurements if m.id not in plan.measurements]
        project.references = [
            r for i, r in enumerate(project.references) if i not in plan.references
        ]
        project.faces = [f for f in project.faces if f.id not in plan.faces]
        project.points = {k: v for k, v in project.points.items() if k not in gone}

    return Edit(f"Delete point {name}", mutate)


def set_constraint(name: str, on: str, through: str | tuple[str, str] | None = None) -> Edit:
    """Put point ``name`` on another constraint (its image position and, for a known point,
    its world position kept); refused when inconsistent (a cycle, a missing point)."""

    def mutate(project: Project) -> None:
        p = _require_point(project, name)
        p.on = on
        p.through = through if through is None or isinstance(through, str) else as_pair(through)
        if on != "known":
            p.xyz = p.sigma_xyz = None

    return Edit(f"Change the constraint of point {name}", mutate)


def rename_point(old: str, new: str) -> Edit:
    """Rename a point and every reference to it, keeping the point order."""

    def mutate(project: Project) -> None:
        _require_point(project, old)
        if new in project.points:
            raise ModelError([Finding(f"points.{new}", f'a point named "{new}" already exists')])

        def sub(n: str) -> str:
            return new if n == old else n

        project.points = {sub(k): v for k, v in project.points.items()}
        for p in project.points.values():
            if isinstance(p.through, str):
                p.through = sub(p.through)
            elif p.through is not None:
                p.through = as_pair(tuple(sub(n) for n in p.through))
        for r in project.references:
            r.points = as_pair(tuple(sub(n) for n in r.points))
        for m in project.measurements:
            m.points = tuple(sub(n) for n in m.points)
        for f in project.faces:
            f.points = tuple(sub(n) for n in f.points)

    return Edit(f"Rename point {old} to {new}", mutate)


def _require_axis(axis: str) -> None:
    if axis not in AXES:
        raise ModelError(
            [Finding("vanishing_lines", f'unknown axis "{axis}" (expected X, Y or Z)')]
        )


def add_line(axis: str, segment: Segment) -> Edit:
    def mutate(project: Project) -> None:
        _require_axis(axis)
        project.vanishing_lines.setdefault(axis, []).append(as_segment(segment))

    return Edit(f"Add {axis} line", mutate)


def move_line(axis: str, index: int, segment: Segment, gesture: Hashable = None) -> Edit:
    """Move a line (or one endpoint); consecutive moves of the same line merge."""

    def mutate(project: Project) -> None:
        _require_axis(axis)
        lines = project.vanishing_lines.get(axis, [])
        if not 0 <= index < len(lines):
            raise ModelError([Finding(f"vanishing_lines.{axis}[{index}]", "no such line")])
        lines[index] = as_segment(segment)

    return Edit(f"Move {axis} line", mutate, merge_key=("move_line", axis, index, gesture))


def remove_line(axis: str, index: int) -> Edit:
    def mutate(project: Project) -> None:
        _require_axis(axis)
        lines = project.vanishing_lines.get(axis, [])
        if not 0 <= index < len(lines):
            raise ModelError([Finding(f"vanishing_lines.{axis}[{index}]", "no such line")])
        del lines[index]

    return Edit(f"Remove {axis} line", mutate)


def set_lines(axis: str, segments: list[Segment] | None, label: str | None = None) -> Edit:
    """Replace all lines of an axis (e.g. with automatically extracted ones); None removes
    the axis, which means "extract automatically"."""

    def mutate(project: Project) -> None:
        _require_axis(axis)
        if segments is None:
            project.vanishing_lines.pop(axis, None)
        else:
            project.vanishing_lines[axis] = [as_segment(s) for s in segments]

    return Edit(label or f"Set {axis} lines", mutate)


def set_camera(**changes: Any) -> Edit:
    """Change what is known of the camera: focal_px, principal_point, k1, k2, k_sigma, mode."""

    def mutate(project: Project) -> None:
        try:
            project.camera = replace(project.camera, **changes)
        except TypeError as err:
            raise ModelError([Finding("camera", str(err))]) from None

    return Edit("Change camera", mutate)


def set_settings(**changes: Any) -> Edit:
    """Change point_sigma_px, line_sigma_px or line_weighting."""
    allowed = {"point_sigma_px", "line_sigma_px", "line_weighting"}

    def mutate(project: Project) -> None:
        for key, value in changes.items():
            if key not in allowed:
                raise ModelError([Finding(key, "not a setting")])
            setattr(project, key, value)

    return Edit("Change settings", mutate)


def add_reference(reference: Reference) -> Edit:
    def mutate(project: Project) -> None:
        project.references.append(copy.deepcopy(reference))

    return Edit(f"Add reference {'-'.join(reference.points)}", mutate)


def set_reference(index: int, reference: Reference) -> Edit:
    def mutate(project: Project) -> None:
        if not 0 <= index < len(project.references):
            raise ModelError([Finding(f"references[{index}]", "no such reference")])
        project.references[index] = copy.deepcopy(reference)

    return Edit(f"Change reference {'-'.join(reference.points)}", mutate)


def remove_reference(index: int) -> Edit:
    def mutate(project: Project) -> None:
        if not 0 <= index < len(project.references):
            raise ModelError([Finding(f"references[{index}]", "no such reference")])
        del project.references[index]

    return Edit("Remove reference", mutate)


def _measurement_index(project: Project, mid: str) -> int:
    for i, m in enumerate(project.measurements):
        if m.id == mid:
            return i
    raise ModelError([Finding("measurements", f'no measurement "{mid}"')])


def add_measurement(measurement: Measurement) -> Edit:
    def mutate(project: Project) -> None:
        project.measurements.append(copy.deepcopy(measurement))

    return Edit(f"Add measurement {measurement.id}", mutate)


def set_measurement(mid: str, measurement: Measurement) -> Edit:
    def mutate(project: Project) -> None:
        project.measurements[_measurement_index(project, mid)] = copy.deepcopy(measurement)

    return Edit(f"Change measurement {mid}", mutate)


def remove_measurement(mid: str) -> Edit:
    def mutate(project: Project) -> None:
        del project.measurements[_measurement_index(project, mid)]

    return Edit(f"Remove measurement {mid}", mutate)


def remove_measurements(ids: list[str]) -> Edit:
    """Delete several measurements in one undo step."""
    chosen = list(ids)

    def mutate(project: Project) -> None:
        for mid in chosen:
            del project.measurements[_measurement_index(project, mid)]

    label = f"Remove measurement {chosen[0]}" if len(chosen) == 1 else "Remove measurements"
    return Edit(label, mutate)


def set_measurement_label(mid: str, label: str | None) -> Edit:
    """Give a measurement a display label (None or empty: show its id)."""

    def mutate(project: Project) -> None:
        project.measurements[_measurement_index(project, mid)].label = label or None

    return Edit(f"Label measurement {mid}", mutate)


def set_reference_value(mid: str, value: float | None) -> Edit:
    """Type the true value of a measurement (None: unknown)."""

    def mutate(project: Project) -> None:
        project.measurements[_measurement_index(project, mid)].reference_value = (
            None if value is None else float(value)
        )

    return Edit(f"Set reference value of {mid}", mutate)


def add_take(mid: str, take: Take | None = None, operator: str | None = None) -> Edit:
    """Record a repeated taking of measurement ``mid``. Without ``take``, the current image
    positions of its points are recorded (the operator has just placed them)."""

    def mutate(project: Project) -> None:
        m = project.measurements[_measurement_index(project, mid)]
        if take is not None:
            new = copy.deepcopy(take)
        else:
            xy = {q: _require_point(project, q).xy for q in m.points}
            new = Take(  # a point photo 0 does not show (xy None) keeps no position
                xy={q: as_pair(v) for q, v in xy.items() if v is not None}, operator=operator
            )
        m.takes.append(new)

    return Edit(f"Record take of {mid}", mutate)


def remove_take(mid: str, index: int) -> Edit:
    def mutate(project: Project) -> None:
        m = project.measurements[_measurement_index(project, mid)]
        if not 0 <= index < len(m.takes):
            raise ModelError([Finding(f"measurements.{mid}.takes[{index}]", "no such take")])
        del m.takes[index]

    return Edit(f"Remove take of {mid}", mutate)


def _face_index(project: Project, fid: str) -> int:
    for i, f in enumerate(project.faces):
        if f.id == fid:
            return i
    raise ModelError([Finding("faces", f'no face "{fid}"')])


def add_face(face: FaceSpec) -> Edit:
    """Record a planar face (a proposal the user ticked, or a polygon of their own). A face
    whose id is already recorded is refused (validation names the duplicate)."""

    def mutate(project: Project) -> None:
        project.faces.append(copy.deepcopy(face))

    return Edit(f"Add face {face.id}", mutate)


def rename_face(old: str, new: str) -> Edit:
    """Give a recorded face another id (refused when taken or empty)."""

    def mutate(project: Project) -> None:
        face = project.faces[_face_index(project, old)]
        if not new.strip():
            raise ModelError([Finding("faces", "a face needs a name")])
        if any(f.id == new for f in project.faces):
            raise ModelError([Finding("faces", f'there is already a face "{new}"')])
        face.id = new

    return Edit(f"Rename face {old} to {new}", mutate)


def remove_face(fid: str) -> Edit:
    def mutate(project: Project) -> None:
        del project.faces[_face_index(project, fid)]

    return Edit(f"Remove face {fid}", mutate)


def confirm_faces(faces: list[FaceSpec], label: str = "Confirm faces") -> Edit:
    """Replace the recorded faces with ``faces`` in one undo step (the user confirms a set
    of proposals at once; an empty list goes back to exporting the proposals)."""
    chosen = copy.deepcopy(list(faces))

    def mutate(project: Project) -> None:
        project.faces = copy.deepcopy(chosen)

    return Edit(label, mutate)


def compound(label: str, edits: list[Edit]) -> Edit:
    """One undo step made of several edits done in order (a tool that creates two points
    and a measurement with one gesture). Validated once, after all of them."""
    parts = list(edits)

    def mutate(project: Project) -> None:
        for e in parts:
            e._mutate(project)

    return Edit(label, mutate)
