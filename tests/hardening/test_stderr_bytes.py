"""Issue 12 D12: the promise "one line on stderr" holds for the bytes the process writes,
including what C libraries (libjpeg, OpenCV, Qt) and NumPy write behind Python's back;
capsys would not see them, so these run the real executable."""

from __future__ import annotations

import subprocess
import sys
import textwrap

from sv3dvision.cli.streams import relayed

from .cli_run import assert_clean_stderr, assert_one_line_error, cli_env, run_cli
from .images import corrupt_jpeg


def test_a_corrupt_jpeg_is_one_warning_line_of_ours(tmp_path):
    photo = tmp_path / "damaged.jpg"
    photo.write_bytes(corrupt_jpeg())
    r = run_cli("analyze", photo, "--project", tmp_path / "damaged.json")
    assert r.code in (0, 1), r.err
    assert_clean_stderr(r)
    said = [ln for ln in r.err_lines() if b"Corrupt JPEG data" in ln]
    assert len(said) == 1 and said[0].startswith(b"sv3dvision analyze: warning: a library")
    # measure reads the same photo again: the decoder's words, then an error: one line only
    (tmp_path / "folder").mkdir()
    r = run_cli("measure", tmp_path / "damaged.json", "--json", tmp_path / "folder")
    assert_one_line_error(r, "--json")


def _main_with(body: str, *args: str) -> subprocess.CompletedProcess:
    """The real entry point in a subprocess, with the measure command replaced by ``body``
    (which writes to descriptor 2 the way a C library does)."""
    code = "\n".join(
        [
            "import os, sys, warnings",
            "import numpy as np",
            "import sv3dvision.cli.measure as measure",
            "from sv3dvision.cli.common import CommandError",
            "def run(args):",
            textwrap.indent(textwrap.dedent(body), "    "),
            "measure.run = run",
            "from sv3dvision.cli import main",
            f"sys.exit(main(['measure', 'x.json', *{list(args)!r}]))",
        ]
    )
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, timeout=120, env=cli_env()
    )


LIBRARIES = """\
os.write(2, b"[ WARN:0@0.021] global loadsave.cpp:244 findDecoder imread_: can't open\\n")
os.write(2, b"libpng warning: iCCP: known incorrect sRGB profile\\n")
os.write(2, b"This plugin does not support propagateSizeHints()\\n")
np.float64(0.0) / np.float64(0.0)
np.log(np.zeros(3))
"""


def test_library_lines_and_numpy_warnings_never_follow_an_error():
    r = _main_with(LIBRARIES + "raise CommandError('x.json: bad')\n")
    assert r.returncode == 2
    assert r.stderr == b"sv3dvision measure: error: x.json: bad\n", r.stderr


def test_library_lines_after_a_success_are_one_warning_line():
    r = _main_with(LIBRARIES + "print('{}'); return 0\n")
    assert r.returncode == 0 and r.stdout == b"{}\n"
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(b"sv3dvision measure: warning: a library reported: [ WARN")
    assert b"libpng warning" in lines[0] and b"propagateSizeHints" not in lines[0]
    assert b"RuntimeWarning" not in r.stderr


def test_a_program_error_still_shows_its_traceback():
    # a bug is not hidden by the capture: Python's traceback reaches the real stderr
    r = _main_with("os.write(2, b'noise\\n'); raise RuntimeError('a bug')\n")
    assert r.returncode == 1
    assert b"Traceback" in r.stderr and b"RuntimeError: a bug" in r.stderr


def test_relayed_drops_qt_noise_and_repeats():
    assert relayed("QStandardPaths: XDG_RUNTIME_DIR not set\n") is None
    line = relayed("Corrupt JPEG data: 4 extraneous bytes\nCorrupt JPEG data: 4 extraneous bytes\n")
    assert line == "a library reported: Corrupt JPEG data: 4 extraneous bytes"
    assert len(relayed("x" * 5000)) < 450
