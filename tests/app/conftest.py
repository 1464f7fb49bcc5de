"""The golden project v1 copied into a temporary folder for each test."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from .golden import DATA


@pytest.fixture
def case(tmp_path: Path) -> Path:
    """A copy of project_v1.json beside a copy of its photo project_v1.png."""
    shutil.copy(DATA / "project_v1.json", tmp_path / "case.json")
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    return tmp_path / "case.json"
