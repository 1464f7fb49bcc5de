"""The README's commands on a machine that has nothing (issue 21).

Run by hand, as root, with network access to Debian and PyPI (about 15 minutes)::

    .venv/bin/python -m pytest -m fresh -s tests/test_fresh_machine.py

It builds a minimal Debian 12 (``debootstrap --variant=minbase``) in a temporary folder with
only ``python3``, ``python3-venv``, ``git`` and ``ca-certificates``, copies a clean clone of
this repository's HEAD into it, and runs in a chroot, exactly as README.md prints them
(parsed by ``scripts/readme_commands.py``): command 1 (install, measure the sample), then
command 2 (system packages, test extras, the whole suite), then the desktop command with
``--screenshot``. It prints each one's exit code and time and the sizes the README quotes.
Not run by default (``tests/conftest.py`` deselects it unless ``-m fresh`` is given).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from scripts.readme_commands import quick_start_commands

ROOT = Path(__file__).resolve().parent.parent
MIRROR = "http://deb.debian.org/debian"
BASE = "python3,python3-venv,git,ca-certificates"
# A clean environment: nothing of this machine's pip configuration or PATH leaks in.
CHROOT_ENV = {
    "PATH": "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin",
    "HOME": "/root",
    "LANG": "C.UTF-8",
    "TERM": "dumb",
}

pytestmark = pytest.mark.fresh


def _need(condition: bool, reason: str) -> None:
    if not condition:
        pytest.skip(reason)


def _du(path: Path) -> str:
    out = subprocess.run(["du", "-sh", str(path)], capture_output=True, text=True)
    return out.stdout.split()[0] if out.returncode == 0 else "?"


@pytest.fixture()
def minimal_debian(tmp_path_factory):
    _need(os.geteuid() == 0, "needs root (debootstrap, chroot, mounts)")
    _need(
        shutil.which("debootstrap") is not None, "needs debootstrap (apt-get install debootstrap)"
    )
    target = tmp_path_factory.mktemp("debian") / "root"
    t0 = time.monotonic()
    subprocess.run(
        ["debootstrap", "--variant=minbase", f"--include={BASE}", "bookworm", str(target), MIRROR],
        check=True,
        capture_output=True,
    )
    print(f"\nfresh: debootstrap minbase + {BASE}: {time.monotonic() - t0:.0f} s, {_du(target)}")
    shutil.copy("/etc/resolv.conf", target / "etc" / "resolv.conf")
    _trust_this_network(target)
    mounts = [
        ("proc", target / "proc", ["-t", "proc", "proc"]),
        ("sys", target / "sys", ["-t", "sysfs", "sysfs"]),
        ("dev", target / "dev", ["--rbind", "/dev"]),
    ]
    done = []
    try:
        for _name, where, how in mounts:
            subprocess.run(["mount", *how, str(where)], check=True)
            done.append(where)
        yield target
    finally:
        for where in reversed(done):
            subprocess.run(["umount", "-R", "-l", str(where)], check=False)
        if not any(str(target) in line for line in Path("/proc/mounts").read_text().splitlines()):
            shutil.rmtree(target.parent, ignore_errors=True)


def _trust_this_network(target: Path) -> None:
    """Where this network intercepts TLS (the host's pip is told of an extra CA bundle), give
    the new system the same trust, as any machine on the network needs: the host's CA bundle
    and a pip.conf naming it. Nothing of the project is installed by this."""
    cert = os.environ.get("PIP_CERT")
    if not cert or not Path(cert).is_file():
        return
    inside = target / "etc" / "ssl" / "certs" / "host-network-ca.crt"
    inside.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy(cert, inside)
    (target / "etc" / "pip.conf").write_text(f"[global]\ncert = /{inside.relative_to(target)}\n")


def _chroot(target: Path, command: str, timeout: float) -> tuple[int, float, str]:
    t0 = time.monotonic()
    r = subprocess.run(
        ["chroot", str(target), "/bin/bash", "-c", f"cd /root/sv3dvision && {command}"],
        env=CHROOT_ENV,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    return r.returncode, time.monotonic() - t0, r.stdout + r.stderr


def test_readme_commands_on_a_minimal_debian(minimal_debian):
    target = minimal_debian
    subprocess.run(
        ["git", "clone", "-q", "--no-local", str(ROOT), str(target / "root" / "sv3dvision")],
        check=True,
    )
    commands = quick_start_commands((ROOT / "README.md").read_text(encoding="utf-8"))
    one, two, desktop = commands[0], commands[1], commands[2]

    rc1, t1, out1 = _chroot(target, one, 1800)
    venv = target / "root" / "sv3dvision" / ".venv"
    print(f"fresh: command 1 exit {rc1} in {t1:.0f} s; venv {_du(venv)}")
    assert rc1 == 0, out1[-3000:]
    assert "1.8643" in out1  # the person's height in the sample, as the README says

    rc2, t2, out2 = _chroot(target, two, 3600)
    tail = [line for line in out2.splitlines() if " passed" in line or " failed" in line]
    print(
        f"fresh: command 2 exit {rc2} in {t2:.0f} s ({tail[-1] if tail else 'no summary'}); "
        f"venv {_du(venv)}"
    )
    assert rc2 == 0, out2[-5000:]

    shot = "/tmp/fresh-gui.png"
    gui = f"{desktop} --screenshot {shot}".replace(
        ".venv/bin/sv3dvision gui", "xvfb-run -a .venv/bin/sv3dvision gui"
    )
    rc3, t3, out3 = _chroot(target, gui, 900)
    print(f"fresh: desktop command (under xvfb-run, --screenshot) exit {rc3} in {t3:.0f} s")
    assert rc3 == 0, out3[-3000:]
    assert (target / shot.lstrip("/")).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
