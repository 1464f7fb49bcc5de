"""Issue 12 D5: the window survives every hostile file the command line refuses.

One real main window (in a child process, Qt offscreen: a C++ abort such as the lone
surrogate's ``std::logic_error``, exit 134, must fail the test, not kill the test run) opens
each file below through its own open path (``MainWindow.open_path``: File > Open, the recent
files, ``sv3dvision FILE``). For each refused file: exactly one message, on one line, with the
reason the command line gives (``measure`` for a project, ``analyze`` for a photo); the window
still shown and usable (the sample opens afterwards); nothing written in the folder; the
evidence photo unchanged. Accepted oddities (a file name that is not UTF-8) open."""

from __future__ import annotations

import copy
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from .cli_run import cli_env, run_cli
from .images import jpeg, png_bomb, scene

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "tests" / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text(encoding="utf-8"))


def _project(change) -> str:
    doc = copy.deepcopy(GOLDEN)
    change(doc)
    return json.dumps(doc)


def _nested(depth: int) -> str:
    doc = copy.deepcopy(GOLDEN)
    doc["generator"] = "NEST"
    return json.dumps(doc).replace('"NEST"', "[" * depth + "1" + "]" * depth)


def _points(n: int):
    def change(d):
        for k in range(n):
            d["points"][f"P{k}"] = {"xy": [100 + k % 400, 100 + k // 400], "on": "floor"}

    return change


# name -> (bytes or text of the file, the command line that refuses it)
PROJECTS = {
    "surrogate_name.json": (json.dumps(GOLDEN).replace('"A"', '"\\ud800"'), "measure"),
    "deep_nesting.json": (_nested(980), "measure"),
    "nul_in_path.json": (
        _project(lambda d: d["image"].__setitem__("path", "project\x00v1.png")),
        "measure",
    ),
    "subnormal_sigma.json": (
        _project(lambda d: d["references"][0].__setitem__("sigma", 5e-324)),
        "measure",
    ),
    "tiny_focal.json": (
        _project(lambda d: d.setdefault("camera", {}).__setitem__("focal_px", 1e-300)),
        "measure",
    ),
    "ten_thousand_points.json": (_project(_points(10_000)), "measure"),
    "control_character.json": (
        _project(lambda d: d["measurements"][0].__setitem__("label", "a\u200eb")),
        "measure",
    ),
    "truncated.json": (json.dumps(GOLDEN)[:200], "measure"),
    "wrong_schema.json": (json.dumps({"schema": "something.else", "schema_version": 1}), "measure"),
    "wrong_types.json": (_project(lambda d: d.__setitem__("points", [1, 2, 3])), "measure"),
    "not_an_object.json": ("[1, 2, 3]", "measure"),
    "not_utf8.json": (b'{"schema": "sv3dvision.project", "x": "\xff\xfe"}', "measure"),
    "nan.json": (json.dumps(GOLDEN).replace('"sigma": 0.002', '"sigma": NaN', 1), "measure"),
    "empty.json": ("", "measure"),
}
PHOTOS = {
    "empty.jpg": (b"", "analyze"),
    "truncated.jpg": (jpeg(scene(300, 400))[:3000], "analyze"),
    "text.jpg": (b"a text file renamed\n" * 10, "analyze"),
    "bomb.png": (png_bomb(40_000, 40_000, real_data=False), "analyze"),
    "zero_by_zero.png": (png_bomb(0, 0, real_data=False), "analyze"),
}


def _make_special_files(folder: Path) -> dict[str, tuple[str, str]]:
    """Special files made here: name -> (what the test expects, the command that refuses it)."""
    made = {}
    os.mkfifo(folder / "fifo.json")
    os.mkfifo(folder / "fifo.jpg")
    made["fifo.json"] = ("FIFO", "measure")
    made["fifo.jpg"] = ("FIFO", "analyze")
    (folder / "zero.jpg").symlink_to("/dev/zero")  # a device behind a photo's name
    made["zero.jpg"] = ("regular file", "analyze")
    (folder / "null.json").symlink_to("/dev/null")
    made["null.json"] = ("regular file", "measure")
    (folder / "loop_a.json").symlink_to(folder / "loop_b.json")
    (folder / "loop_b.json").symlink_to(folder / "loop_a.json")
    made["loop_a.json"] = ("", "measure")
    (folder / "a_folder.json").mkdir()
    made["a_folder.json"] = ("", "measure")
    made["missing.json"] = ("", "measure")  # nothing at that path
    return made


def _snapshot(folder: Path) -> dict[str, tuple]:
    out = {}
    for entry in os.scandir(folder):
        st = entry.stat(follow_symlinks=False)
        out[entry.name] = (st.st_mode, st.st_size, st.st_mtime_ns)
    return out


@pytest.fixture(scope="module")
def gui_run(tmp_path_factory):
    """The child's report {name: line} on every hostile file, the folder before and after,
    and the photo's SHA-256 before and after."""
    root = tmp_path_factory.mktemp("gui_hostile")
    folder = root / "files"
    folder.mkdir()
    photo = folder / "project_v1.png"
    photo.write_bytes((DATA / "project_v1.png").read_bytes())
    for name, (data, _) in {**PROJECTS, **PHOTOS}.items():
        (folder / name).write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))
    special = _make_special_files(folder)
    # a photo whose name is not UTF-8 (seized media): accepted, opened
    odd = os.path.join(os.fsencode(folder), b"\xff\xfe.png")
    with open(odd, "wb") as f:
        f.write((DATA / "project_v1.png").read_bytes())
    sample = root / "sample"
    sample.mkdir()
    for name in ("project_v1.json", "project_v1.png"):
        (sample / name).write_bytes((DATA / name).read_bytes())
    files: list = [str(folder / n) for n in [*PROJECTS, *PHOTOS, *special]]
    files.append(list(odd))
    manifest = root / "manifest.json"
    manifest.write_text(
        json.dumps(
            {
                "settings": str(root / "settings.ini"),
                "sample": str(sample / "project_v1.json"),
                "files": files,
            }
        ),
        encoding="utf-8",
    )
    sha_before = hashlib.sha256(photo.read_bytes()).hexdigest()
    before = _snapshot(folder)
    env = cli_env(QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(REPO))
    run = subprocess.run(
        [sys.executable, "-m", "tests.hardening.gui_child", str(manifest)],
        cwd=REPO,
        env=env,
        capture_output=True,
        timeout=600,
    )
    lines = {}
    for line in run.stdout.decode("utf-8", "backslashreplace").splitlines():
        if line.startswith("{"):
            entry = json.loads(line)
            lines[entry["name"]] = entry
    return {
        "run": run,
        "lines": lines,
        "folder": folder,
        "special": special,
        "before": before,
        "after": _snapshot(folder),
        "sha": (sha_before, hashlib.sha256(photo.read_bytes()).hexdigest()),
    }


def _why(gui_run) -> str:
    run = gui_run["run"]
    return f"exit {run.returncode}; stderr: {run.stderr.decode('utf-8', 'replace')[-1500:]}"


def test_the_window_survives_every_file_and_is_still_usable(gui_run):
    run = gui_run["run"]
    assert run.returncode == 0, _why(gui_run)
    assert b"Traceback" not in run.stderr, _why(gui_run)
    sample = gui_run["lines"]["<sample>"]
    assert sample["opened"] and sample["errors"] == [] and sample["visible"]
    assert "<closed>" in gui_run["lines"]


def _refused_names(gui_run) -> list[str]:
    return [*PROJECTS, *PHOTOS, *gui_run["special"]]


def test_each_refused_file_is_one_message_on_one_line(gui_run):
    lines = gui_run["lines"]
    bad = []
    for name in _refused_names(gui_run):
        got = lines.get(name)
        if got is None:
            bad.append(f"{name}: no report (the window died on it?)")
        elif got["opened"] or len(got["errors"]) != 1 or "\n" in got["errors"][0]:
            bad.append(f"{name}: {got}")
        elif not got["visible"]:
            bad.append(f"{name}: the window is gone")
        elif not got["has_document"]:
            bad.append(f"{name}: the document open before it was lost")
    assert not bad, "\n".join(bad) + "\n" + _why(gui_run)


def test_the_special_files_are_refused_at_once_naming_what_they_are(gui_run):
    lines = gui_run["lines"]
    for name, (words, _) in gui_run["special"].items():
        got = lines[name]
        assert got["seconds"] < 10, got  # a FIFO or /dev/zero never blocks or fills memory
        assert words in got["errors"][0], got


def test_nothing_is_written_and_the_photo_is_unchanged(gui_run):
    assert gui_run["after"] == gui_run["before"]
    assert gui_run["sha"][0] == gui_run["sha"][1]


def test_a_photo_whose_name_is_not_utf8_opens(gui_run):
    got = gui_run["lines"][os.fsdecode(b"\xff\xfe.png")]
    assert got["opened"] and got["errors"] == [] and got["visible"], got


def _cli_reason(command: str, path: Path) -> str:
    """The reason in the command line's one error line (after ``error: ``)."""
    r = run_cli(command, path, timeout=120)
    assert r.code == 2, (command, path.name, r.code, r.err)
    line = r.err.decode("utf-8", "backslashreplace").strip().splitlines()[-1]
    return line.split(": error: ", 1)[1]


@pytest.mark.parametrize(
    "name",
    [
        "surrogate_name.json",
        "deep_nesting.json",
        "nul_in_path.json",
        "subnormal_sigma.json",
        "ten_thousand_points.json",
        "wrong_schema.json",
        "truncated.json",
        "fifo.json",
        "bomb.png",
        "truncated.jpg",
    ],
)
def test_the_window_gives_the_reason_the_command_line_gives(gui_run, name):
    command = {**PROJECTS, **PHOTOS}.get(name, gui_run["special"].get(name, ("", "")))[1]
    reason = _cli_reason(command, gui_run["folder"] / name)
    # the reason names the file by its path on the command line, by its name in the window
    reason = reason.replace(str(gui_run["folder"]) + os.sep, "")
    message = gui_run["lines"][name]["errors"][0]
    assert reason in message, (reason, message)
