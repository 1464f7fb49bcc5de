"""The README's Quick start commands, as .ci/run and the fresh-machine test read them."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from scripts.readme_commands import quick_start_commands

ROOT = Path(__file__).resolve().parent.parent


def test_quick_start_has_the_three_commands_in_order():
    cmds = quick_start_commands((ROOT / "README.md").read_text(encoding="utf-8"))
    assert len(cmds) == 3
    assert cmds[0].endswith("sv3dvision measure resources/samples/room.project.json")
    assert cmds[1].startswith("scripts/install-system-packages.sh && ")
    assert "pytest" in cmds[1] and "xvfb-run" in cmds[1]
    assert cmds[2].startswith("scripts/install-system-packages.sh --gui && ")
    assert all("\n" not in c for c in cmds)


def test_parser_strips_list_indentation_and_ignores_other_sections():
    text = (
        "# T\n## Quick start\n1. a\n\n   ```sh\n   echo one\n   ```\n\n"
        "```sh\necho two\n```\n## Other\n```sh\necho no\n```\n"
    )
    assert quick_start_commands(text) == ["echo one", "echo two"]


def test_ci_runs_the_readme_command():
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "scripts/readme_commands.py 2" in ci
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "readme_commands.py"), "9"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and r.stderr.count("\n") == 1


def test_package_script_lists_the_gui_libraries_and_the_test_tools():
    script = ROOT / "scripts" / "install-system-packages.sh"
    gui = subprocess.run(
        ["bash", str(script), "--gui", "--list"], capture_output=True, text=True, check=True
    ).stdout.split()
    full = subprocess.run(
        ["bash", str(script), "--list"], capture_output=True, text=True, check=True
    ).stdout.split()
    assert "libegl1" in gui and "xvfb" not in gui
    assert set(gui) < set(full) and {"xvfb", "xauth", "poppler-utils"} <= set(full)
    bad = subprocess.run(["bash", str(script), "--nonsense"], capture_output=True, text=True)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1


def test_package_script_without_apt_names_the_packages(tmp_path):
    script = ROOT / "scripts" / "install-system-packages.sh"
    r = subprocess.run(
        ["/bin/bash", str(script), "--gui"],
        capture_output=True,
        text=True,
        env={"PATH": str(tmp_path)},
    )  # no apt-get (nor anything) on the PATH
    assert r.returncode == 1
    assert r.stderr.count("\n") == 1 and "libegl1" in r.stderr and "by hand" in r.stderr
