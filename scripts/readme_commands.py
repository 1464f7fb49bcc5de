"""Print command N of README.md's Quick start (the N-th ```sh block of that section).

    python3 scripts/readme_commands.py 2

.ci/run runs command 2 through this script and tests/test_fresh_machine.py runs 1 and 2, so
what the README prints is what is run: the commands cannot drift from the README.
Standard library only: it runs before any venv exists.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

README = Path(__file__).resolve().parent.parent / "README.md"


def quick_start_commands(text: str) -> list[str]:
    """The shell commands of the ``## Quick start`` section, in order, one per ``sh`` block
    (a block's lines joined by newlines; its indentation removed)."""
    section = re.search(r"^## Quick start\n(.*?)(?=^## )", text, re.S | re.M)
    if section is None:
        raise ValueError("README.md has no '## Quick start' section")
    blocks = re.findall(r"^([ \t]*)```sh\n(.*?)^[ \t]*```", section.group(1), re.S | re.M)
    return [
        "\n".join(
            line[len(indent) :] if line.startswith(indent) else line
            for line in body.rstrip("\n").split("\n")
        )
        for indent, body in blocks
    ]


def main(argv: list[str]) -> int:
    if len(argv) != 1 or not argv[0].isdigit():
        print("usage: readme_commands.py N", file=sys.stderr)
        return 2
    commands = quick_start_commands(README.read_text(encoding="utf-8"))
    n = int(argv[0])
    if not 1 <= n <= len(commands):
        print(
            f"readme_commands: README's Quick start has {len(commands)} commands, not {n}",
            file=sys.stderr,
        )
        return 2
    print(commands[n - 1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
