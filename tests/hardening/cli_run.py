"""The real executable and the invariants every solve must keep (issue 12).

``run_cli`` runs ``python -m sv3dvision`` in a subprocess and returns the bytes of stdout and
stderr as the user sees them (``capsys`` misses whatever C libraries write to descriptor 2).
``assert_one_line_error`` is the promise for unusable input; ``assert_honest_result`` the one
for a solve: no NaN or infinity, and a result with ``ok`` true has every asked-for value or a
problem naming why it is missing. Every CLI test that reads a solve's JSON should call it."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from dataclasses import dataclass

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@dataclass
class Run:
    code: int
    out: bytes
    err: bytes

    def err_lines(self) -> list[bytes]:
        return self.err.splitlines()


def cli_env(**extra) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = REPO + os.pathsep + env.get("PYTHONPATH", "")
    env.update(extra)
    return env


def run_cli(*args, cwd=None, timeout: float = 120, env=None) -> Run:
    """``sv3dvision ARGS`` (str or bytes arguments: a file name that is not UTF-8 is bytes)."""
    argv = [
        sys.executable,
        "-m",
        "sv3dvision",
        *(a if isinstance(a, bytes) else str(a) for a in args),
    ]
    r = subprocess.run(argv, cwd=cwd, capture_output=True, timeout=timeout, env=env or cli_env())
    return Run(r.returncode, r.stdout, r.stderr)


def assert_one_line_error(run: Run, *words: str, code: int = 2) -> str:
    """Exit ``code`` and stderr exactly one line ``sv3dvision ...: error: ...`` holding every
    one of ``words``; returns that line."""
    text = run.err.decode("utf-8", "backslashreplace")
    assert run.code == code, (run.code, text)
    assert run.err.count(b"\n") == 1 and run.err.endswith(b"\n"), text
    assert run.err.startswith(b"sv3dvision ") and b": error: " in run.err, text
    for w in words:
        assert w in text, (w, text)
    return text.strip()


def assert_clean_stderr(run: Run) -> None:
    """Every stderr line is one of ours (no library chatter, no traceback)."""
    for line in run.err_lines():
        assert line.startswith(b"sv3dvision "), run.err.decode("utf-8", "backslashreplace")


def _no_constants(name):
    raise AssertionError(f"{name} in the JSON output")


def strict_json(data: bytes):
    return json.loads(data.decode("utf-8"), parse_constant=_no_constants)


def _finite_everywhere(value, where="") -> None:
    if isinstance(value, float):
        assert math.isfinite(value), where
    elif isinstance(value, dict):
        for k, v in value.items():
            _finite_everywhere(v, f"{where}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _finite_everywhere(v, f"{where}[{i}]")


# Problems about the whole solve (where None) or these fields explain every missing value.
GLOBAL_FIELDS = ("camera", "references", "vanishing_lines", "image")


def _explains(problem: dict, index: int, measurement: dict) -> bool:
    where = problem.get("where") or ""
    if not where:
        return True
    names = [measurement["id"], f"measurements[{index}]", *measurement.get("points", [])]
    return (
        any(n and n in where for n in names) or where.split(".")[0].split("[")[0] in GLOBAL_FIELDS
    )


def assert_honest_result(result: dict) -> None:
    """The invariant of every solve's JSON (measure, export json, analyze): finite numbers
    only, one-line problems, ``ok`` false only with an error, and each measurement without a
    value explained by a problem naming it, its points or the whole solve."""
    _finite_everywhere(result)
    problems = result.get("problems", [])
    for p in problems:
        assert p["message"] and "\n" not in p["message"], p
    if result.get("ok") is False:
        assert any(p["severity"] == "error" for p in problems), problems
    for i, m in enumerate(result.get("measurements", [])):
        if m.get("value") is None:
            assert any(_explains(p, i, m) for p in problems), (
                f"measurement {m['id']!r} has no value and no problem says why",
                problems,
            )
        elif m.get("sigma") is not None:
            assert m["sigma"] >= 0, m
