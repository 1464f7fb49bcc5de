"""Locating the shipped resources (schema, docs), in a checkout and in an installed prefix."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from sv3dvision import resources
from sv3dvision.resources import ResourceError, resource_path

REPO = Path(__file__).resolve().parent.parent


def test_checkout_resources_are_found():
    assert (
        resource_path("schema", "project-1.schema.json")
        == REPO / "resources" / "schema" / "project-1.schema.json"
    )
    assert resource_path("docs", "project-file.md").is_file()


def test_installed_prefix_is_the_fallback(tmp_path, monkeypatch):
    share = tmp_path / "share" / "sv3dvision" / "schema"
    share.mkdir(parents=True)
    (share / "x.json").write_text("{}")
    monkeypatch.setattr(sys, "prefix", str(tmp_path))
    assert resources.resource_roots()[1] == tmp_path / "share" / "sv3dvision"
    assert resource_path("schema", "x.json") == share / "x.json"


def test_missing_resource_names_every_place_looked(monkeypatch, tmp_path):
    monkeypatch.setattr(sys, "prefix", str(tmp_path))
    with pytest.raises(ResourceError) as info:
        resource_path("schema", "nope.json")
    assert "schema/nope.json not found" in str(info.value)
    assert str(tmp_path / "share" / "sv3dvision" / "schema" / "nope.json") in str(info.value)
