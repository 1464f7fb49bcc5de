"""Every test writes the audit log and autosaves into its own temporary folders, never into
the user's (sv3dvision.io.audit_log, sv3dvision.io.autosave read these variables)."""
import pytest


@pytest.fixture(autouse=True)
def _private_state_folders(tmp_path_factory, monkeypatch):
    base = tmp_path_factory.mktemp("state")
    monkeypatch.setenv("SV3DVISION_LOG_DIR", str(base / "log"))
    monkeypatch.setenv("SV3DVISION_AUTOSAVE_DIR", str(base / "autosave"))
