"""The mypy allow-list against today's code: per-module error counts with the allow-list off.

    python scripts/mypy_allowlist.py          # a table, and what to change in pyproject.toml
    python scripts/mypy_allowlist.py --toml   # the allow-list's module lines with today's counts

Runs mypy with the settings of pyproject.toml minus the ``ignore_errors`` override (the
allow-list), counts the errors of each module and compares with the list: a listed module
with no error leaves the list; an unlisted module with errors must be fixed (new code is
never added to the list). Exit 1 when the list and the code disagree.
"""

from __future__ import annotations

import argparse
import datetime
import re
import subprocess
import sys
import tempfile
import tomllib
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ERROR = re.compile(r"^(sv3dvision/[\w/]+)\.py:\d+: error:")


def _module(path: str) -> str:
    name = path.replace("/", ".")
    return name.removesuffix(".__init__")


def counts_without_allowlist() -> tuple[Counter[str], set[str]]:
    """(errors per module with the allow-list off, the modules on the allow-list)."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    mypy = dict(config["tool"]["mypy"])
    listed: set[str] = set()
    kept = []
    for override in mypy.pop("overrides", []):
        if override.get("ignore_errors"):
            mods = override["module"]
            listed.update([mods] if isinstance(mods, str) else mods)
        else:
            kept.append(override)
    lines = ["[mypy]"] + [f"{k} = {_ini(v)}" for k, v in mypy.items()]
    for override in kept:
        mods = override.pop("module")
        mods = [mods] if isinstance(mods, str) else mods
        lines.append(f"[mypy-{','.join(mods)}]")
        lines += [f"{k} = {_ini(v)}" for k, v in override.items()]
    with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as f:
        f.write("\n".join(lines) + "\n")
    run = subprocess.run(
        [sys.executable, "-m", "mypy", "--config-file", f.name, "--no-incremental"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    Path(f.name).unlink()
    found: Counter[str] = Counter()
    for line in run.stdout.splitlines():
        m = ERROR.match(line)
        if m:
            found[_module(m.group(1))] += 1
    return found, listed


def _ini(value: object) -> str:
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, list):
        return ", ".join(str(v) for v in value)
    return str(value)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--toml", action="store_true", help="print the list's module lines")
    args = parser.parse_args(argv)
    found, listed = counts_without_allowlist()
    if args.toml:
        today = datetime.date.today().isoformat()
        for mod in sorted(found):
            print(f'    "{mod}",  # {found[mod]} errors on {today}')
        return 0
    for mod in sorted(set(found) | listed):
        mark = ""
        if mod in listed and mod not in found:
            mark = "  <- clean: remove from the list"
        elif mod in found and mod not in listed:
            mark = "  <- NOT LISTED: fix it"
        print(f"{found.get(mod, 0):5d}  {mod}{mark}")
    per_package = Counter({m.split(".")[1]: 0 for m in listed | set(found)})
    for mod, n in found.items():
        per_package[mod.split(".")[1]] += n
    print("per package: " + ", ".join(f"{p} {n}" for p, n in sorted(per_package.items())))
    return 0 if set(found) == listed else 1


if __name__ == "__main__":
    sys.exit(main())
