"""The window opens bad photos and projects through the same io functions as the command
line: each is one clear message (prompts.error), the window stays usable, and an unusual but
valid photo (rotated, 16-bit, CMYK) is shown as a viewer shows it."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.hardening.images import encode, jpeg, png16, png_bomb, scene

BAD = {
    "empty.jpg": (b"", "the file is empty"),
    "truncated.jpg": (jpeg(scene(300, 400))[:3000], "truncated or corrupt"),
    "text.jpg": (b"a text file renamed\n" * 10, "not an image file"),
    "bomb.png": (png_bomb(40_000, 40_000, real_data=False), "megapixels"),
    "broken.json": (b'{"schema": "sv3dvision.project", "schema_', "not valid JSON"),
    "future.json": (
        json.dumps({"schema": "sv3dvision.project", "schema_version": 99}).encode(),
        "newer than this program",
    ),
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_files_are_one_message_and_the_window_stays_usable(make_window, sample, tmp_path, name):
    data, words = BAD[name]
    path = tmp_path / name
    path.write_bytes(data)
    w = make_window()
    errors = w.prompts.errors
    assert not w.open_path(path)
    assert len(errors) == 1 and words in errors[0] and "\n" not in errors[0]
    assert w.controller is None
    assert w.open_path(sample)  # still works afterwards


@pytest.mark.parametrize("kind", ["rotated", "png16", "cmyk"])
def test_unusual_photos_are_shown_as_a_viewer_shows_them(make_window, tmp_path, kind):
    rgb = scene(120, 160)
    data = {
        "rotated": lambda: jpeg(rgb, orientation=8),
        "png16": lambda: png16(120, 160)[0],
        "cmyk": lambda: encode(rgb, "JPEG", mode="CMYK", quality=95),
    }[kind]()
    path = tmp_path / f"{kind}.img"
    path.write_bytes(data)
    w = make_window()
    errors = w.prompts.errors
    assert w.open_path(path) and errors == []
    img = w.image_file
    # stored 160 x 120; orientation 8 (turn 90 degrees counter-clockwise) displays 120 x 160
    assert (img.width, img.height) == ((120, 160) if kind == "rotated" else (160, 120))
    assert (w.controller.project.image.width, w.controller.project.image.height) == (
        img.width,
        img.height,
    )
    shown = w.canvas.image  # the QImage on the canvas: the displayed raster, pixel for pixel
    assert (shown.width(), shown.height()) == (img.width, img.height)
    px = shown.pixelColor(2, img.height - 3)
    assert abs(px.red() - int(img.bgr()[img.height - 3, 2, 2])) <= 1
    if kind == "rotated":
        # orientation 8: the stored top-left (bright block) is displayed at the bottom-left
        g = img.gray()
        assert g[-5:, :5].mean() > 200 and g[:5, :5].mean() < 200
    assert np.asarray(img.bgr()).shape[:2] == (img.height, img.width)


def test_a_several_photo_project_is_refused_in_one_line_not_a_crash(make_window, sample, tmp_path):
    """The window edits one photo; a project of several photos (schema 3 ``photos``, whose
    points may have no position in photo 0) is refused with what to do instead (it crashed
    the window drawing a point with no position)."""
    import shutil
    from pathlib import Path

    data = Path(__file__).resolve().parents[1] / "io" / "data"
    for f in data.glob("project_v3_photos*"):
        shutil.copy(f, tmp_path / f.name)
    for f in json.loads((data / "project_v3_photos.json").read_text())["photos"]:
        shutil.copy(data / f["image"]["path"], tmp_path / f["image"]["path"])
    doc = json.loads((data / "project_v3_photos.json").read_text())
    shutil.copy(data / doc["image"]["path"], tmp_path / doc["image"]["path"])
    w = make_window()
    assert not w.open_path(tmp_path / "project_v3_photos.json")
    errors = w.prompts.errors
    assert len(errors) == 1 and "photos of one scene" in errors[0] and "\n" not in errors[0]
    assert "sv3dvision measure" in errors[0] and w.controller is None
    assert w.open_path(sample)  # still works afterwards
