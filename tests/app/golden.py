"""The golden project v1 (tests/io/data): its folder and its document."""

from __future__ import annotations

import json
from pathlib import Path

DATA = Path(__file__).resolve().parents[1] / "io" / "data"
GOLDEN = json.loads((DATA / "project_v1.json").read_text())
