"""Child processes the crash tests kill with SIGKILL (run as a script, not collected).

crash_child.py autosave PROJECT FOLDER     load, edit through the Controller, autosave,
                                           print "autosaved", then wait to be killed
crash_child.py save PROJECT STAGE          save the project with a changed point, pausing
                                           at STAGE ("write" = after the temp file is
                                           written, before fsync; "replace" = before the
                                           rename) after printing "paused"
"""

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from sv3dvision.io import atomic  # noqa: E402
from sv3dvision.io.autosave import Autosaver  # noqa: E402
from sv3dvision.io.project import load_project, save_project  # noqa: E402
from sv3dvision.model.commands import move_point  # noqa: E402
from sv3dvision.model.controller import Controller  # noqa: E402

NEW_XY = (300.25, 370.5)


def pause_forever():
    print("paused", flush=True)
    while True:
        time.sleep(60)


def main():
    mode, project_path = sys.argv[1], Path(sys.argv[2])
    loaded = load_project(project_path)
    controller = Controller(loaded.project)
    controller.apply(move_point("A", NEW_XY))
    if mode == "autosave":
        saver = Autosaver(sys.argv[3])
        assert saver.snapshot(controller.project, project_path, controller.revision)
        print("autosaved", flush=True)
        while True:
            time.sleep(60)
    stage = sys.argv[3]
    if stage == "write":

        def fsync(fd):  # the temp file is written and not yet flushed to disk
            pause_forever()

        atomic.os.fsync = fsync
    else:

        def replace(src, dst):
            pause_forever()

        atomic.os.replace = replace
    save_project(controller.project, project_path)


if __name__ == "__main__":
    main()
