"""What reaches the user's terminal: our lines only, each one line.

C libraries under the program write to file descriptor 2 behind Python's back: libjpeg
("Corrupt JPEG data: premature end of data segment"), libpng, libtiff, OpenCV's "[ WARN:0@..."
lines, Qt's offscreen plugin. They would break the promise of one line on stderr for an
error, and what the decoders say about a damaged photo matters to the user. So, for a
command of the command line (not the window, which runs for hours), descriptor 2 is pointed
at a temporary file while the command runs and Python's own stderr at the real one; at the
end what the libraries wrote is given as one warning line (not after an error, whose line
must stay the only one). Qt's chatter about its platform plugin is dropped. NumPy's
RuntimeWarnings are silenced here: every output is checked for finite numbers instead."""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
import warnings

# Lines that say nothing about the input (Qt's offscreen platform, its settings folder).
NOISE = ("This plugin does not support", "QStandardPaths:", "qt.qpa.", "propagateSizeHints")
MAX_RELAYED = 400  # characters of library messages relayed in the one warning line


def safe_streams() -> None:
    """stdout and stderr write any text: a file name that is not UTF-8 (seized media) reaches
    Python as lone surrogates, which the strict encoder of stdout refuses with a traceback;
    written as backslash escapes (stderr's own default) the line stays one line of text."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):  # a closed or detached stream: leave it
                pass


def quiet_libraries() -> None:
    """OpenCV logs errors only; NumPy's floating-point RuntimeWarnings are not printed
    (unless the user asked for warnings with python -W)."""
    os.environ.setdefault("OPENCV_LOG_LEVEL", "ERROR")
    cv2 = sys.modules.get("cv2")
    if cv2 is not None:
        with contextlib.suppress(Exception):
            cv2.setLogLevel(2)  # ERROR (the env variable is read only when cv2 is imported)
    if not sys.warnoptions:
        warnings.filterwarnings("ignore", category=RuntimeWarning)


def relayed(text: str) -> str | None:
    """The one line to give for what the libraries wrote (None: nothing worth saying)."""
    lines = [" ".join(ln.split()) for ln in text.splitlines()]
    lines = [ln for ln in lines if ln and not any(n in ln for n in NOISE)]
    unique = list(dict.fromkeys(lines))
    if not unique:
        return None
    joined = " | ".join(unique)
    if len(joined) > MAX_RELAYED:
        joined = joined[:MAX_RELAYED] + " ..."
    return f"a library reported: {joined}"


@contextlib.contextmanager
def library_output_captured():
    """Descriptor 2 to a temporary file for the block, Python's sys.stderr to the real one.
    Yields a list that holds, after the block, the one line to relay (or nothing)."""
    result: list[str] = []
    try:
        sys.stderr.flush()
        saved = os.dup(2)
        capture = tempfile.TemporaryFile()
    except (OSError, ValueError, AttributeError):  # no descriptor 2 (pythonw): nothing to do
        yield result
        return
    original = sys.stderr
    try:
        on_fd2 = original.fileno() == 2
    except (OSError, ValueError, AttributeError):  # replaced (a test's capture): leave it
        on_fd2 = False
    ours = open(
        saved,
        "w",
        encoding=getattr(original, "encoding", None) or "utf-8",
        errors="backslashreplace",
        buffering=1,
        closefd=False,
    )
    os.dup2(capture.fileno(), 2)
    if on_fd2:
        sys.stderr = ours
    try:
        yield result
    finally:
        with contextlib.suppress(Exception):
            ours.flush()
            ours.close()
        os.dup2(saved, 2)
        os.close(saved)
        sys.stderr = original
        capture.seek(0)
        line = relayed(capture.read(1 << 20).decode("utf-8", "backslashreplace"))
        capture.close()
        if line:
            result.append(line)
