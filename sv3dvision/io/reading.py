"""Reading input files safely: regular files only, with a size limit checked while reading.

A device or a FIFO given as a photo or a project (``/dev/zero``, a named pipe) must be
refused at once: ``/dev/zero`` never ends (13.5 GB in 25 s was seen) and a FIFO with no
writer blocks forever. ``st_size`` cannot tell (it is 0 for both), so the file is opened
without blocking (``O_NONBLOCK``: opening a FIFO then returns at once), what was opened is
checked to be a regular file, and the bytes are counted as they are read: a file that grows
past the limit while being read is refused too.
"""

from __future__ import annotations

import os
import stat

CHUNK = 1 << 20


class ReadRefused(OSError):
    """The file cannot be read as an input; the message is one line (without the path,
    which the caller puts in front)."""

    def __init__(self, message: str):
        super().__init__(message)

    def __str__(self) -> str:
        return str(self.args[0])


def file_kind(mode: int) -> str:
    """What a file that is not a regular one is, in words ("a FIFO (named pipe)", "a folder"
    ...), from its ``st_mode``: the one wording of the input rule (here) and the output rule
    (:func:`sv3dvision.io.atomic.output_kind`)."""
    return (
        "a folder"
        if stat.S_ISDIR(mode)
        else "a FIFO (named pipe)"
        if stat.S_ISFIFO(mode)
        else "a character device"
        if stat.S_ISCHR(mode)
        else "a block device"
        if stat.S_ISBLK(mode)
        else "a socket"
        if stat.S_ISSOCK(mode)
        else "not a regular file"
    )


def read_regular_file(path: str | os.PathLike[str], max_bytes: int) -> bytes:
    """The bytes of the regular file at ``path`` (symbolic links followed), at most
    ``max_bytes``. Raises ReadRefused for anything that is not a regular file or is larger
    than the limit, FileNotFoundError / IsADirectoryError / OSError as ``open`` does."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
    fd = os.open(os.fspath(path), flags)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise ReadRefused(f"is {file_kind(st.st_mode)}, not a regular file")
        if st.st_size > max_bytes:  # trustworthy for a regular file: refuse before reading
            raise ReadRefused(_too_big(st.st_size, max_bytes))
        parts, total = [], 0
        while True:
            block = os.read(fd, min(CHUNK, max_bytes + 1 - total))
            if not block:
                break
            parts.append(block)
            total += len(block)
            if total > max_bytes:
                raise ReadRefused(_too_big(None, max_bytes))
        return b"".join(parts)
    finally:
        os.close(fd)


def regular_file_sha256(path: str | os.PathLike[str]) -> str | None:
    """SHA-256 of a regular file's bytes, or None when it is not one or cannot be read (a
    device or FIFO output is never read back: /dev/zero never ends, a FIFO blocks)."""
    import hashlib

    try:
        fd = os.open(
            os.fspath(path), os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
        )
    except OSError:
        return None
    h = hashlib.sha256()
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        while block := os.read(fd, CHUNK):
            h.update(block)
    except OSError:
        return None
    finally:
        os.close(fd)
    return h.hexdigest()


def _too_big(size: int | None, limit: int) -> str:
    def mb(n: int) -> str:
        return f"{n / 2**20:.0f} MB"

    got = f"is {mb(size)}, " if size is not None else ""
    return f"the file {got}more than the limit of {mb(limit)}"


def is_regular_file(path: str | os.PathLike[str]) -> bool:
    try:
        return stat.S_ISREG(os.stat(path).st_mode)
    except OSError:
        return False


def one_line(text: str) -> str:
    """``text`` with control characters (newlines from a key or id in the file) escaped, so
    a message is always exactly one line."""
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in str(text))
