"""Writing output files: the one rule for what is at the path, and atomic writes.

What is at the path decides how it is written (:func:`output_kind`); a symbolic link is
followed first and the rule applied to what it points to (a dangling link: to the path it
names), so a link keeps pointing where it did:

* nothing, or a **regular file**: written atomically. The bytes go to a temporary file in
  the *same folder* (so the final rename stays on one file system), are flushed and
  fsync'ed, then ``os.replace`` swaps them in; the folder is fsync'ed too where the platform
  allows, so the rename itself survives a power cut. A crash or a full disk never leaves a
  half-written file.
* a **character device or a FIFO** (``/dev/null``, ``/dev/stdout``, a named pipe): written
  to in place, never replaced -- replacing ``/dev/null`` with a regular file breaks every
  later program on the machine. A FIFO with no reader blocks, as a shell redirection does.
* a **folder, a block device, a socket**: refused (:class:`OutputRefused`, one line).

:func:`write_files` writes a whole set (an export and its textures) so that either all of
it arrives or none of it: every regular file goes to a temporary folder beside its
destination and is moved in only when all are complete.
"""

from __future__ import annotations

import os
import re
import shutil
import stat
import tempfile
from collections.abc import Iterable
from pathlib import Path

from .reading import file_kind

NEW, FILE, STREAM = "new", "file", "stream"


class OutputRefused(OSError):
    """An output path that must not be written; the message is one line naming it."""

    def __init__(self, message: str):
        super().__init__(" ".join(str(message).split()))

    def __str__(self) -> str:
        return str(self.args[0])


def resolved(path: str | os.PathLike[str]) -> Path:
    """``path`` with every symbolic link followed (absolute); a dangling link gives the
    path it names."""
    return Path(os.path.realpath(os.fspath(path)))


# The process's own streams: written in place whatever they are redirected to (a regular
# file too: replacing it would detach the shell's redirection from the output).
FD_ALIASES = re.compile(r"^/(dev/(stdout|stderr|fd/\d+)|proc/(self|\d+)/fd/\d+)$")
_STD_FD = {"/dev/stdout": 1, "/dev/stderr": 2}


def output_kind(path: str | os.PathLike[str]) -> str:
    """How ``path`` is written: :data:`NEW` (nothing there), :data:`FILE` (a regular file,
    replaced atomically) or :data:`STREAM` (a character device or FIFO, or one of the
    process's streams such as ``/dev/stdout``: written in place). Symbolic links are
    followed. Raises OutputRefused for anything else, and when the folder does not exist or
    the path cannot be examined."""
    if os.name == "posix" and FD_ALIASES.match(os.path.abspath(os.fspath(path))):
        return STREAM
    try:
        st = os.stat(path)
    except FileNotFoundError:
        target = resolved(path)
        if not target.parent.is_dir():
            raise OutputRefused(f"{path}: the folder does not exist ({target.parent})") from None
        return NEW
    except OSError as err:  # a name too long, a folder without permission, a loop of links
        raise OutputRefused(f"{path}: cannot be written ({err.strerror or err})") from None
    mode = st.st_mode
    if stat.S_ISREG(mode):
        return FILE
    if stat.S_ISCHR(mode) or stat.S_ISFIFO(mode):
        return STREAM
    raise OutputRefused(
        f"{path}: is {file_kind(mode)}; an output must be a file (or a character "
        "device or FIFO such as /dev/null)"
    )


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write ``data`` to ``path`` by the rule of this module: a new path or a regular file
    atomically (replacing the file), a character device or FIFO in place."""
    write_files([(path, data)])


def atomic_write_text(path: str | os.PathLike[str], text: str, encoding: str = "utf-8") -> None:
    atomic_write_bytes(path, text.encode(encoding))


def write_files(files: Iterable[tuple[str | os.PathLike[str], bytes]]) -> list[Path]:
    """Write a set of files, all or nothing: ``files`` is a sequence of (path, bytes).

    Every regular file (or new path) is first written in full to a temporary folder beside
    its destination, then all are moved in, in the order given (give the file that refers
    to the others last, so it never points to a missing one). A failure before the moves
    (a full disk) leaves every destination as it was. Character devices and FIFOs are
    written in place after the moves. Returns the paths as given."""
    plan = [(Path(p), resolved(p), output_kind(p), data) for p, data in files]
    regular = [(target, data) for _, target, kind, data in plan if kind != STREAM]
    if len(regular) == 1:  # one file: its temporary file beside it, as every save
        _write_one(*regular[0])
    elif regular:
        _write_set(regular)
    for path, _, kind, data in plan:
        if kind == STREAM:
            _write_stream(path, data)
    return [p for p, _, _, _ in plan]


def _write_one(target: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    os.close(fd)
    try:
        _write_new(Path(tmp), data, _mode_for(target), exists_ok=True)
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    _fsync_folder(target.parent)


def _write_set(files: list[tuple[Path, bytes]]) -> None:
    """Several files: all complete in a temporary folder beside each destination first."""
    staging: dict[Path, Path] = {}
    moves: list[tuple[Path, Path]] = []
    try:
        for target, data in files:
            folder = target.parent
            if folder not in staging:
                staging[folder] = Path(tempfile.mkdtemp(dir=folder, prefix=".sv3dvision-"))
            tmp = staging[folder] / f"{len(moves)}.tmp"
            _write_new(tmp, data, _mode_for(target))
            moves.append((tmp, target))
        for tmp, target in moves:
            os.replace(tmp, target)
    finally:
        for folder in staging.values():
            shutil.rmtree(folder, ignore_errors=True)
    for folder in staging:
        _fsync_folder(folder)


def _mode_for(target: Path) -> int:
    """The permissions of the file being replaced, else what a new file gets."""
    try:
        return os.stat(target).st_mode & 0o7777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _write_new(tmp: Path, data: bytes, mode: int, exists_ok: bool = False) -> None:
    excl = 0 if exists_ok else os.O_EXCL  # mkstemp made it (0600, empty)
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | excl | getattr(os, "O_BINARY", 0), 0o600)
    with os.fdopen(fd, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.chmod(tmp, mode)


def _write_stream(path: Path, data: bytes) -> None:
    """Write to a character device or FIFO in place (no truncation, no replacement),
    opened by the path as given (``/dev/stdout`` is a link into /proc that only ``open``
    follows right). What was opened is checked again: a block device is refused."""
    own = _own_fd(path)
    if own is not None:  # the open descriptor itself: keeps its offset (a `>>` redirection)
        import sys

        for stream in (sys.stdout, sys.stderr):
            if stream is not None:
                stream.flush()
        _write_all(own, data)
        return
    fd = os.open(path, os.O_WRONLY | getattr(os, "O_BINARY", 0))
    try:
        if stat.S_ISBLK(os.fstat(fd).st_mode):
            raise OutputRefused(f"{path}: is a block device; an output must be a file")
        _write_all(fd, data)
    finally:
        os.close(fd)


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _own_fd(path: Path) -> int | None:
    """The descriptor number when ``path`` names one of this process's open descriptors."""
    text = os.path.abspath(os.fspath(path))
    if os.name != "posix" or not FD_ALIASES.match(text):
        return None
    if text in _STD_FD:
        return _STD_FD[text]
    parts = text.split("/")
    if parts[1] == "proc" and parts[2] not in ("self", str(os.getpid())):
        return None
    return int(parts[-1])


def _fsync_folder(folder: Path) -> None:
    # Directories cannot be opened for fsync on Windows; there the rename is already durable
    # enough for our purpose (NTFS journals metadata).
    if os.name != "posix":
        return
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
