"""Entry point of the bundled program: the same as the ``sv3dvision`` console script.

PyInstaller starts from a script, not from a console-script entry point. Running the bundle
with no arguments opens the desktop application (double-click from a file manager); with
arguments it is the full command line (``sv3dvision measure ...``, ``sv3dvision gui ...``).
"""

import multiprocessing
import sys

from sv3dvision.cli import main

if __name__ == "__main__":
    multiprocessing.freeze_support()  # a frozen program must not re-run itself in workers
    argv = sys.argv[1:]
    if not argv:
        argv = ["gui"]
    elif (
        len(argv) == 1
        and not argv[0].startswith("-")
        and argv[0] not in ("measure", "analyze", "export", "report", "gui")
    ):
        argv = ["gui", argv[0]]  # a file dropped on the program or "Open with"
    sys.exit(main(argv))
