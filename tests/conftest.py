"""Every test writes the audit log and autosaves into its own temporary folders, never into
the user's (sv3dvision.io.audit_log, sv3dvision.io.autosave read these variables)."""

import pytest


@pytest.fixture(autouse=True)
def _private_state_folders(tmp_path_factory, monkeypatch):
    base = tmp_path_factory.mktemp("state")
    monkeypatch.setenv("SV3DVISION_LOG_DIR", str(base / "log"))
    monkeypatch.setenv("SV3DVISION_AUTOSAVE_DIR", str(base / "autosave"))


def pytest_collection_modifyitems(config, items):
    """Tests marked ``fresh`` build a whole Debian system (minutes, root, network): they run
    only when asked by name (``-m fresh``) and are reported as deselected otherwise."""
    if "fresh" in (config.getoption("markexpr") or ""):
        return
    fresh = [item for item in items if item.get_closest_marker("fresh")]
    if fresh:
        config.hook.pytest_deselected(items=fresh)
        items[:] = [item for item in items if not item.get_closest_marker("fresh")]
