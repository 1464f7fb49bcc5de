"""`sv3dvision calibrate`: rendered chessboard photos -> a camera profile; one-line errors."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from sv3dvision.cli import main
from sv3dvision.io.camera_profile import load_camera_profile
from sv3dvision.io.image import sha256_file

from .core import chessboard_synthetic as cs


@pytest.fixture(scope="module")
def photos(tmp_path_factory):
    folder = tmp_path_factory.mktemp("board")
    paths = []
    for k, (r, t) in enumerate(cs.poses(6, seed=5)):
        path = folder / f"board{k}.png"
        cv2.imwrite(str(path), cs.render_board(r, t))
        paths.append(path)
    blank = folder / "blank.png"
    cv2.imwrite(str(blank), np.full((480, 640), 128, np.uint8))
    return paths, blank


def calibrate(photos, out, board="9x6", square="25mm", *extra) -> int:
    """``sv3dvision calibrate PHOTOS --board B --square S [EXTRA] --out OUT``: the exit code."""
    return main(
        ["calibrate", *map(str, photos), "--board", board, "--square", square, *extra]
        + ["--out", str(out)]
    )


@pytest.fixture
def charuco_photos(tmp_path):
    """Five rendered photos of a 7x5 ChArUco board (30 mm squares, 22 mm markers)."""
    tex, texel, x0 = cs.charuco_texture()
    rng = np.random.default_rng(4)
    paths = []
    for k in range(5):
        R, _ = cv2.Rodrigues(rng.uniform(-0.5, 0.5, 3) * [1, 1, 0.3])
        t = np.array([rng.uniform(-0.04, 0.04), rng.uniform(-0.03, 0.03), 0.33]) - R @ np.array(
            [0.105, 0.075, 0.0]
        )
        paths.append(tmp_path / f"ch{k}.png")
        cv2.imwrite(str(paths[-1]), cs.render_plane(tex, texel, x0, cv2.Rodrigues(R)[0], t))
    return paths


def test_calibrate_writes_a_profile(photos, tmp_path, capsys):
    paths, blank = photos
    out = tmp_path / "cam.json"
    assert calibrate([*paths, blank], out) == 0
    profile = load_camera_profile(out)
    assert abs(profile.focal_px / cs.K_TRUE[0, 0] - 1) < 0.02
    assert abs(profile.k1 - cs.K1_TRUE) < 0.05
    assert (profile.width, profile.height) == cs.SIZE and profile.board["square_m"] == 0.025
    used = [p for p in profile.photos if p.used]
    assert len(used) == 6 and used[0].sha256 == sha256_file(paths[0])
    assert [p.reason for p in profile.photos if not p.used] == ["the 9x6 board was not found whole"]
    captured = capsys.readouterr()
    assert "f  = " in captured.out and "blank.png" in captured.err


@pytest.mark.parametrize(
    "args, message",
    [
        (["--board", "9", "--square", "25mm"], "--board 9: expected"),
        (["--board", "9x6", "--square", "25"], "--square 25: expected a length with its unit"),
        (["--board", "9x6", "--square", "0mm"], "must be positive"),
    ],
)
def test_bad_options_are_one_line_errors(photos, tmp_path, capsys, args, message):
    paths, _ = photos
    assert main(["calibrate", str(paths[0]), *args, "--out", str(tmp_path / "c.json")]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_too_few_boards_and_overwriting_a_photo_are_refused(photos, tmp_path, capsys):
    paths, blank = photos
    assert calibrate([paths[0], blank], tmp_path / "c.json") == 2
    assert "found on 1 photo(s)" in capsys.readouterr().err
    assert not (tmp_path / "c.json").exists()
    assert calibrate(paths, paths[0]) == 2
    assert "refusing to overwrite" in capsys.readouterr().err


def test_calibrate_from_charuco_photos(charuco_photos, tmp_path, capsys):
    paths = charuco_photos
    out = tmp_path / "cam.json"
    assert calibrate(paths, out, "charuco:7x5", "30mm", "--marker", "22mm") == 0
    profile = load_camera_profile(out)
    assert profile.board == {
        "kind": "charuco",
        "squares": [7, 5],
        "square_m": 0.03,
        "marker_m": 0.022,
        "dictionary": "DICT_4X4_50",
    }
    assert abs(profile.focal_px / cs.K_TRUE[0, 0] - 1) < 0.02
    assert calibrate(paths[:1], out, "charuco:7x5", "30mm") == 2
    assert "needs --marker" in capsys.readouterr().err
    extra = ("--marker", "22mm", "--dictionary", "DICT_NOPE")
    assert calibrate(paths[:1], out, "charuco:7x5", "30mm", *extra) == 2
    assert "not an OpenCV ArUco dictionary" in capsys.readouterr().err


def test_an_existing_profile_is_replaced_only_with_force(photos, tmp_path, capsys):
    paths, _ = photos
    out = tmp_path / "cam.json"
    out.write_text("old")
    assert calibrate(paths, out) == 2 and out.read_text() == "old"
    assert "--force" in capsys.readouterr().err
    assert calibrate(paths, out, "9x6", "25mm", "--force") == 0
    assert load_camera_profile(out).focal_px > 0
