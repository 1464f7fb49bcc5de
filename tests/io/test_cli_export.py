"""The export command (run through its module, as the command registry will run it)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from sv3dvision.cli import export
from sv3dvision.cli.common import CommandError

SAMPLE = Path(__file__).resolve().parents[2] / "resources" / "samples" / "room.project.json"


def _run(*argv):
    p = argparse.ArgumentParser()
    export.add_arguments(p)
    return export.run(p.parse_args([str(a) for a in argv]))


@pytest.mark.parametrize("fmt", ["wrl", "glb", "gltf", "obj", "ply", "csv", "json"])
def test_every_format_is_written(tmp_path, fmt, capsys):
    out = tmp_path / f"scene.{fmt}"
    assert _run(SAMPLE, out, "--px-per-m", "60") == 0
    assert out.is_file() and out.stat().st_size > 0
    printed = capsys.readouterr().out.split()
    assert str(out) in printed
    if fmt == "json":
        doc = json.loads(out.read_text())
        assert doc["input"]["image_verified"] is True
    if fmt in ("wrl", "obj"):
        assert list(tmp_path.glob("scene_*.png"))  # textures beside the model


def test_wireframe_wrl_has_no_textures(tmp_path):
    assert _run(SAMPLE, tmp_path / "w.wrl", "--level", "wireframe") == 0
    assert not list(tmp_path.glob("*.png"))


def test_user_errors_are_one_line(tmp_path):
    with pytest.raises(CommandError, match="unknown format"):
        _run(SAMPLE, tmp_path / "x.xyz")
    with pytest.raises(CommandError, match="refusing to overwrite"):
        _run(SAMPLE, SAMPLE.with_name("room.jpg"), "--format", "ply")
    with pytest.raises(CommandError, match="folder does not exist"):
        _run(SAMPLE, tmp_path / "nope" / "x.wrl")
