"""Autosave and crash recovery: periodic snapshots of an open project, found again by the
next session after a crash (killed process, power cut, frozen machine).

Where: one folder per user, ``platformdirs.user_state_dir("sv3dvision")/autosave`` (or the
folder given), never beside the project: evidence folders are often read-only or on a
write-protected share, and a stray file there would be one more file to account for.

What: each open project (one :class:`Autosaver`) has a *session id*; its snapshot
``<id>.autosave.json`` holds the project document (schema of a project file, image path
absolute) wrapped with what the recovery prompt shows: the project file it belongs to (None
if never saved), when, by which process on which machine, and the program version. Writes
are atomic (:mod:`.atomic`), so a crash during a snapshot leaves the previous snapshot.
The undo history is not kept: a recovery is the project state of the last snapshot.

Whose: a session holds an exclusive OS lock on ``<id>.lock`` for as long as it lives. The
OS drops the lock when the process dies, however it dies, so a snapshot whose lock can be
taken is an orphan (its session crashed) and is offered for recovery; the snapshot of a
session still running (a second window) is not. Process ids are not used: they are reused.

Cleanup: :meth:`Autosaver.discard` deletes the snapshot after a normal save or a close that
discards the changes; :func:`discard_recovery` after the user recovered or declined one.

Recovering: :func:`recovery_edit` turns a snapshot into one undoable edit applied on top of
the project as last saved (or a new project on the same image), so the window shows unsaved
changes and Undo goes back to the file.
"""

from __future__ import annotations

import copy
import os
import socket
import sys
import uuid
from dataclasses import dataclass, fields
from datetime import UTC, datetime
from pathlib import Path
from typing import IO, Any

import platformdirs

from ..model.commands import Edit
from ..model.project import Project
from ..version import program_version
from .atomic import atomic_write_text
from .jsonio import JSONInputError, dumps_finite, loads_strict
from .project import ProjectError, document_from_project, project_from_document

FORMAT = "sv3dvision.autosave"
FORMAT_VERSION = 1
SUFFIX = ".autosave.json"
DEFAULT_INTERVAL_S = 30.0


def autosave_folder() -> Path:
    """The user's autosave folder (created on first snapshot). ``SV3DVISION_AUTOSAVE_DIR``
    overrides it (tests; a station that wants it on a local disk)."""
    override = os.environ.get("SV3DVISION_AUTOSAVE_DIR")
    return (
        Path(override) if override else Path(platformdirs.user_state_dir("sv3dvision")) / "autosave"
    )


# --- the session lock -------------------------------------------------------------------------


class _Lock:
    """An exclusive, non-blocking lock on a file, released by the OS when the process dies."""

    def __init__(self, path: Path):
        self.path = path
        self._file: IO[bytes] | None = None

    def acquire(self) -> bool:
        f = open(self.path, "a+b")
        try:
            if sys.platform == "win32":  # (os.name "nt"; a test mypy understands)
                import msvcrt

                f.seek(0)
                msvcrt.locking(f.fileno(), msvcrt.LK_NBLCK, 1)
            else:
                import fcntl

                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            return False
        self._file = f
        return True

    def release(self) -> None:
        if self._file is None:
            return
        try:
            if sys.platform == "win32":  # (os.name "nt"; a test mypy understands)
                import msvcrt

                self._file.seek(0)
                msvcrt.locking(self._file.fileno(), msvcrt.LK_UNLCK, 1)
        except OSError:
            pass
        self._file.close()  # closing drops a POSIX flock
        self._file = None


def _session_alive(lock_path: Path) -> bool:
    """True while the session owning ``lock_path`` still runs (its lock cannot be taken)."""
    if not lock_path.exists():
        return False
    probe = _Lock(lock_path)
    if probe.acquire():
        probe.release()
        return False
    return True


# --- writing ------------------------------------------------------------------------------------


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def snapshot_document(project: Project, project_path: Path | None) -> dict[str, Any]:
    """The autosave document of ``project``: the project document with the image path made
    absolute (the snapshot lives elsewhere than the project) and the recovery details."""
    where = (
        Path(project_path)
        if project_path
        else Path(os.path.abspath(project.image.path)).parent / "untitled.json"
    )
    doc = document_from_project(project, where)
    doc["image"]["path"] = Path(os.path.abspath(project.image.path)).as_posix()
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "saved_at": _now(),
        "host": socket.gethostname(),
        "pid": os.getpid(),
        "program": f"sv3dvision {program_version()}",
        "project_path": None if project_path is None else os.path.abspath(project_path),
        "project": doc,
    }


class Autosaver:
    """Snapshots of one open project. Create one per opened document; call :meth:`snapshot`
    periodically while there are unsaved changes, :meth:`discard` after a save or a discard,
    and :meth:`close` when the document is closed (also discards).

    folder : the autosave folder (default :func:`autosave_folder`).
    """

    def __init__(self, folder: str | os.PathLike[str] | None = None, session_id: str | None = None):
        self.folder = Path(folder) if folder is not None else autosave_folder()
        self.session_id = session_id or uuid.uuid4().hex
        self.path = self.folder / f"{self.session_id}{SUFFIX}"
        self._lock = _Lock(self.folder / f"{self.session_id}.lock")
        self._locked = False
        self._last_revision: object = None
        self.last_error: str | None = None

    def _ensure_lock(self) -> None:
        if not self._locked:
            self.folder.mkdir(parents=True, exist_ok=True)
            if not self._lock.acquire():
                raise OSError(f"the autosave lock {self._lock.path} is held by another process")
            self._locked = True

    def snapshot(
        self, project: Project, project_path: str | os.PathLike[str] | None, revision: object = None
    ) -> bool:
        """Write a snapshot (atomically). With ``revision`` (e.g. Controller.revision), a
        snapshot of the same revision as the last one is skipped. Returns True when written.
        A failure (disk full, folder not writable) never raises: it is kept in
        :attr:`last_error` for the caller to show, and the next call tries again."""
        if revision is not None and revision == self._last_revision and self.path.exists():
            return False
        try:
            self._ensure_lock()
            text = dumps_finite(
                snapshot_document(project, None if project_path is None else Path(project_path))
            )
            atomic_write_text(self.path, text)
        except (OSError, ValueError, TypeError) as err:
            self.last_error = (
                f"autosave failed ({getattr(err, 'strerror', None) or err}); "
                f"save the project to keep the changes"
            )
            return False
        self._last_revision = revision
        self.last_error = None
        return True

    def discard(self) -> None:
        """Delete the snapshot (the changes were saved or deliberately discarded)."""
        try:
            self.path.unlink()
        except FileNotFoundError:
            pass
        self._last_revision = None

    def close(self) -> None:
        """The document is closed normally: delete the snapshot and release the lock."""
        self.discard()
        self._lock.release()
        self._locked = False
        try:
            self._lock.path.unlink()
        except OSError:
            pass


# --- finding and recovering --------------------------------------------------------------------


@dataclass
class Recovery:
    """An orphaned snapshot: its session ended without saving or discarding.

    project : the recovered project, or None when the snapshot cannot be read (``error``
        says why; such a file is still listed so that nothing is lost silently).
    project_newer : the project file was modified after the snapshot (the user saved it
        in another session since): the snapshot may be older than the file.
    """

    path: Path
    saved_at: str | None
    project_path: str | None
    image_path: str | None
    host: str | None
    program: str | None
    project: Project | None
    error: str | None = None
    project_newer: bool = False

    @property
    def title(self) -> str:
        """Which document it is, for the prompt."""
        if self.project_path:
            return Path(self.project_path).name
        return (
            f"unsaved project on {Path(self.image_path).name}"
            if self.image_path
            else "unsaved project"
        )


def _read_recovery(path: Path) -> Recovery:
    try:
        wrapper = loads_strict(path.read_text(encoding="utf-8"))
        if not isinstance(wrapper, dict) or wrapper.get("format") != FORMAT:
            raise ValueError("not an autosave file")
        if wrapper.get("format_version") != FORMAT_VERSION:
            raise ValueError(f"autosave format {wrapper.get('format_version')!r} is not understood")
    except (OSError, UnicodeDecodeError, JSONInputError, ValueError) as err:
        return Recovery(path, None, None, None, None, None, None, error=f"{path.name}: {err}")
    doc = wrapper.get("project")
    image_path = doc.get("image", {}).get("path") if isinstance(doc, dict) else None
    rec = Recovery(
        path,
        wrapper.get("saved_at"),
        wrapper.get("project_path"),
        image_path,
        wrapper.get("host"),
        wrapper.get("program"),
        None,
    )
    try:
        rec.project, _ = project_from_document(doc, path.parent)
    except ProjectError as err:
        rec.error = f"{path.name}: {err}"
    if rec.project_path and rec.saved_at:
        try:
            saved = datetime.fromisoformat(rec.saved_at).timestamp()
            rec.project_newer = os.path.getmtime(rec.project_path) > saved + 1.0
        except (OSError, ValueError):
            pass
    return rec


def find_recoveries(folder: str | os.PathLike[str] | None = None) -> list[Recovery]:
    """Snapshots of sessions that ended without saving or discarding, newest first.
    Snapshots of sessions still running are left alone."""
    folder = Path(folder) if folder is not None else autosave_folder()
    if not folder.is_dir():
        return []
    out = []
    for path in folder.glob(f"*{SUFFIX}"):
        session = path.name[: -len(SUFFIX)]
        if _session_alive(folder / f"{session}.lock"):
            continue
        out.append(_read_recovery(path))
    out.sort(key=lambda r: r.saved_at or "", reverse=True)
    return out


def discard_recovery(recovery: Recovery) -> None:
    """Delete a snapshot the user recovered (and saved) or declined, and its lock file."""
    for p in (recovery.path, recovery.path.with_name(recovery.path.name[: -len(SUFFIX)] + ".lock")):
        try:
            p.unlink()
        except FileNotFoundError:
            pass


def recovery_edit(recovered: Project) -> Edit:
    """One undoable edit that turns the project as opened (the saved file, or a new project
    on the same image) into the recovered one."""
    snapshot = recovered.copy()

    def restore(project: Project) -> None:
        for f in fields(Project):
            setattr(project, f.name, copy.deepcopy(getattr(snapshot, f.name)))

    return Edit("Recover autosaved changes", restore)
