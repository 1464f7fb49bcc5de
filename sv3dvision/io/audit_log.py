"""The audit log: what was computed, from what, by which program, for later checking.

One JSON object per line (JSON Lines) in ``audit.log`` in the platform's log folder,
``platformdirs.user_log_dir("sv3dvision")`` (``SV3DVISION_LOG_DIR`` overrides it, e.g. for a
station's central folder). Each record holds the time (UTC), the program version, the user,
machine and process, the event (``measure``, ``analyze``, ``export``, ``report``, a GUI
solve or save), the input files with their SHA-256 (the project file's bytes and the image's,
recorded and found), a summary of the inputs (line counts, points, references), and the
results (camera, measurements with σ, problems).

The file rotates at :data:`MAX_BYTES` and keeps :data:`BACKUPS` old files (``audit.log.1``
...), so it never fills a disk. Writing it never stops a computation: a failure is returned
as a one-line message for the caller to show (the command line prints it as a warning).

Several processes may append at once: each record is one ``write`` of one line to a file
opened for appending, which POSIX and Windows keep whole; a rotation racing another process
can at worst start a new file early.
"""

from __future__ import annotations

import getpass
import json
import logging
import logging.handlers
import os
import socket
import threading
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

import platformdirs

from ..version import program_version
from .atomic import STREAM, OutputRefused, output_kind, resolved
from .jsonio import finite_json
from .reading import regular_file_sha256

if TYPE_CHECKING:
    from ..model.project import Project
    from .image import ImageFile
    from .project import LoadedProject

MAX_BYTES = 5 * 2**20
BACKUPS = 20
LOG_NAME = "audit.log"

_lock = threading.Lock()
_handler = None
_handler_path: Path | None = None


def log_folder() -> Path:
    override = os.environ.get("SV3DVISION_LOG_DIR")
    return Path(override) if override else Path(platformdirs.user_log_dir("sv3dvision"))


def log_path() -> Path:
    return log_folder() / LOG_NAME


def file_sha256(path: str | os.PathLike[str]) -> str | None:
    """SHA-256 of a regular file's bytes, or None when it cannot be read or is a device or
    FIFO (``--json /dev/null``, a named pipe: never read back, a FIFO would block)."""
    return regular_file_sha256(path)


class _Handler(logging.handlers.RotatingFileHandler):
    """Rotating file handler whose errors reach the caller (logging's default prints a
    traceback to stderr and goes on, which would hide a log that is not being written)."""

    def handleError(self, record: logging.LogRecord) -> None:  # noqa: N802 - logging's name
        raise  # called inside emit's except block: re-raises the error being handled


def _get_handler(max_bytes: int, backups: int) -> _Handler:
    global _handler, _handler_path
    path = resolved(log_path())  # a link: the file it points to is appended and rotated
    if _handler is None or _handler_path != path or _handler.maxBytes != max_bytes:
        if _handler is not None:
            _handler.close()
        _handler = _Handler(
            path, maxBytes=max_bytes, backupCount=backups, encoding="utf-8", delay=True
        )
        _handler.setFormatter(logging.Formatter("%(message)s"))
        _handler_path = path
    return _handler


def _user() -> str | None:
    try:
        return getpass.getuser()
    except Exception:  # noqa: BLE001 - no user name (a service account): not an error
        return None


def record(
    event: str, *, max_bytes: int = MAX_BYTES, backups: int = BACKUPS, **fields: Any
) -> str | None:
    """Append one record; returns None, or a one-line message when it could not be written."""
    entry = {
        "time": datetime.now(UTC).isoformat(timespec="milliseconds"),
        "event": event,
        "program": f"sv3dvision {program_version()}",
        "user": _user(),
        "host": socket.gethostname(),
        "pid": os.getpid(),
        **fields,
    }
    try:
        line = json.dumps(finite_json(entry), ensure_ascii=False, allow_nan=False)
        # a file name that is not UTF-8 (lone surrogates): its JSON escape, valid UTF-8
        line = line.encode("utf-8", "backslashreplace").decode("utf-8")
    except (TypeError, ValueError) as err:
        return f"the audit log record could not be written ({err})"
    with _lock:
        try:
            log_folder().mkdir(parents=True, exist_ok=True)
            if output_kind(log_path()) == STREAM:  # /dev/null, a FIFO: in place, no rotation
                _append_to_stream(log_path(), line)
                return None
            handler = _get_handler(max_bytes, backups)
            handler.emit(
                logging.LogRecord("sv3dvision.audit", logging.INFO, __file__, 0, line, None, None)
            )
        except OutputRefused as err:
            return f"cannot write the audit log: {err}"
        except OSError as err:
            return f"cannot write the audit log {log_path()} ({err.strerror or err})"
    return None


def _append_to_stream(path: Path, line: str) -> None:
    """One line to a character device or FIFO; a FIFO nobody reads is an error, not a hang
    (O_NONBLOCK: opening it then fails with ENXIO)."""
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | getattr(os, "O_NONBLOCK", 0))
    try:
        os.write(fd, (line + "\n").encode("utf-8"))
    finally:
        os.close(fd)


def record_computation(
    event: str,
    *,
    project_file: str | os.PathLike[str] | None = None,
    loaded: LoadedProject | None = None,
    image: ImageFile | None = None,
    project: Project | None = None,
    solution: dict[str, Any] | None = None,
    outputs: Iterable[str | os.PathLike[str]] = (),
    **extra: Any,
) -> str | None:
    """Record a computation: the input files with their SHA-256, the inputs and the results.
    For the command line (cli.common.audit) and the GUI (a solve the user accepts, a save,
    an export). ``loaded`` is a LoadedProject (gives project_file, image and project),
    ``image`` an ImageFile, ``solution`` the dict of ``Solution.as_dict()``, ``outputs`` the
    files written. Returns None, or a one-line message when the log could not be written."""
    fields: dict[str, Any] = {}
    if loaded is not None:
        project_file = project_file or loaded.path
        image = image if image is not None else loaded.image
        project = project if project is not None else loaded.project
        fields["migrated_from_schema_versions"] = loaded.migrated_from
        fields["load_warnings"] = [w.as_dict() for w in loaded.warnings]
    if project_file is not None:
        fields["project_file"] = {
            "path": str(Path(project_file).resolve()),
            "sha256": file_sha256(project_file),
        }
    if image is not None:
        fields["image_found"] = {
            "path": str(image.path),
            "sha256": image.sha256,
            "width": image.width,
            "height": image.height,
        }
        if project is not None:
            fields["image_verified"] = image.sha256 == project.image.sha256
    elif project is not None:
        fields["image_found"] = None
        fields["image_verified"] = False
    if project is not None:
        fields["inputs"] = inputs_summary(project)
    if solution is not None:
        fields["results"] = results_summary(solution)
    if outputs:
        fields["outputs"] = [
            {"path": str(Path(o).resolve()), "sha256": file_sha256(o)} for o in outputs
        ]
    fields.update(extra)
    return record(event, **fields)


def read_records(path: str | os.PathLike[str] | None = None) -> list[dict[str, Any]]:
    """The records of one log file (the current one by default), oldest first."""
    path = Path(path) if path is not None else log_path()
    with open(path, encoding="utf-8") as f:
        return [json.loads(line) for line in f if line.strip()]


# --- summaries --------------------------------------------------------------------------------


def inputs_summary(project: Project) -> dict[str, Any]:
    """What the computation started from (a :class:`~sv3dvision.model.project.Project`)."""
    cam = project.camera
    return {
        "image": {
            "path": project.image.path,
            "sha256_recorded": project.image.sha256,
            "width": project.image.width,
            "height": project.image.height,
        },
        "camera_knowns": {
            "focal_px": cam.focal_px,
            "principal_point": cam.principal_point,
            "k1": cam.k1,
            "k2": cam.k2,
            "mode": cam.mode,
        },
        "lines": {axis: len(segs) for axis, segs in project.vanishing_lines.items()},
        "points": len(project.points),
        "references": [
            {"points": list(r.points), "length": r.length, "sigma": r.sigma}
            for r in project.references
        ],
        "measurements": [m.id for m in project.measurements],
    }


def results_summary(solution_dict: dict[str, Any]) -> dict[str, Any]:
    """The results of a solve (the dict of ``Solution.as_dict``), without the bulk."""
    cam = solution_dict.get("camera") or {}
    keep = (
        "focal_px",
        "focal_px_sigma",
        "principal_point",
        "k1",
        "k2",
        "calibration_mode",
        "tilt_deg",
        "swing_deg",
        "center",
        "center_sigma",
    )
    return {
        "ok": solution_dict.get("ok"),
        "camera": {k: cam.get(k) for k in keep if k in cam} or None,
        "measurements": [
            {k: m.get(k) for k in ("id", "kind", "value", "sigma", "ci95", "unit")}
            for m in solution_dict.get("measurements", [])
        ],
        "problems": [
            {k: p.get(k) for k in ("severity", "code", "where", "message")}
            for p in solution_dict.get("problems", [])
        ],
    }
