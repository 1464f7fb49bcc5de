"""The GUI fixtures of tests/ui (offscreen Qt, a window with scripted prompts, the sample)."""

import os

os.environ["QT_QPA_PLATFORM"] = "offscreen"

from tests.ui.conftest import make_window, sample, settings  # noqa: E402, F401
