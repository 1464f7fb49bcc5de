"""Reading images: hash, size, orientation, EXIF, clear errors."""

from __future__ import annotations

import hashlib
import io
import math
import struct
import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest
from PIL import Image

from sv3dvision.io.image import MAX_PIXELS, ImageError, read_image, sha256_file

_EXIF_IFD = 0x8769


def _png(width: int, height: int) -> bytes:
    img = np.zeros((height, width), np.uint8)
    img[: height // 2, : width // 3] = 200
    ok, buf = cv2.imencode(".png", img)
    assert ok
    return buf.tobytes()


def _png_header_only(width: int, height: int) -> bytes:
    """A PNG whose header claims width x height, with (almost) no pixel data: reading its
    size must not need to decode it."""

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data))
            + kind
            + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
        )

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(b"\0"))
        + chunk(b"IEND", b"")
    )


def _jpeg_with_exif(width: int, height: int, **tags) -> bytes:
    arr = np.zeros((height, width, 3), np.uint8)
    arr[:10, :20] = 255  # top-left marker, to see the orientation applied
    exif = Image.Exif()
    sub = exif.get_ifd(_EXIF_IFD)
    for key, value in tags.items():
        code = {"orientation": 0x0112, "make": 0x010F, "model": 0x0110}.get(key)
        if code:
            exif[code] = value
        else:
            sub[
                {
                    "focal_length": 0x920A,
                    "focal_35mm": 0xA405,
                    "fp_xres": 0xA20E,
                    "fp_yres": 0xA20F,
                    "fp_unit": 0xA210,
                }[key]
            ] = value
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, "JPEG", exif=exif.tobytes(), quality=95)
    return buf.getvalue()


def test_png_hash_size_and_pixels(tmp_path: Path):
    data = _png(64, 48)
    path = tmp_path / "a.png"
    path.write_bytes(data)
    mtime = path.stat().st_mtime_ns
    img = read_image(path)
    assert img.sha256 == hashlib.sha256(data).hexdigest() == sha256_file(path)
    assert (img.width, img.height) == (64, 48)
    gray = img.gray()
    assert gray.shape == (48, 64) and gray.dtype == np.uint8
    assert gray[0, 0] == 200 and gray[47, 63] == 0
    assert img.bgr().shape == (48, 64, 3)
    assert img.exif.focal_px_estimate(64, 48) is None
    assert path.read_bytes() == data and path.stat().st_mtime_ns == mtime


def test_exif_orientation_gives_the_displayed_size(tmp_path: Path):
    path = tmp_path / "portrait.jpg"
    path.write_bytes(_jpeg_with_exif(120, 80, orientation=6))  # stored landscape, shown portrait
    img = read_image(path)
    assert img.exif.orientation == 6
    assert (img.width, img.height) == (80, 120)
    gray = img.gray()
    assert gray.shape == (120, 80)
    # Orientation 6 turns the image clockwise: the stored top-left marker is now top-right.
    assert gray[2, 77] > 200 and gray[2, 2] < 50
    assert img.bgr().shape == (120, 80, 3)


def test_exif_focal_length_and_camera_model(tmp_path: Path):
    path = tmp_path / "exif.jpg"
    path.write_bytes(
        _jpeg_with_exif(300, 200, make="ACME", model="Shooter 9", focal_length=4.2, focal_35mm=28)
    )
    img = read_image(path)
    assert img.exif.camera_model == "ACME Shooter 9"
    assert img.exif.focal_length_mm == pytest.approx(4.2)
    assert img.exif.focal_length_35mm == 28
    f, source = img.exif.focal_px_estimate(img.width, img.height)
    assert f == pytest.approx(28 / math.hypot(36, 24) * math.hypot(300, 200))
    assert "35 mm" in source


def test_exif_focal_plane_resolution(tmp_path: Path):
    path = tmp_path / "fp.jpg"
    # 4 mm lens, 250 px/mm on the sensor (unit 4 = millimetre) -> 1000 px.
    path.write_bytes(
        _jpeg_with_exif(300, 200, focal_length=4.0, fp_xres=250.0, fp_yres=250.0, fp_unit=4)
    )
    f, source = read_image(path).exif.focal_px_estimate(300, 200)
    assert f == pytest.approx(1000.0)
    assert "unresized" in source


@pytest.mark.parametrize(
    "content, message",
    [
        (b"", "the file is empty"),
        (b"hello, I am text\n", "not an image file"),
        (b"\x89PNG\r\n\x1a\n" + b"\0" * 50, "not an image file"),
    ],
)
def test_unusable_files(tmp_path: Path, content, message):
    path = tmp_path / "x.png"
    path.write_bytes(content)
    with pytest.raises(ImageError, match=message) as info:
        read_image(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


def test_missing_file_and_folder(tmp_path: Path):
    with pytest.raises(ImageError, match="image file not found"):
        read_image(tmp_path / "none.jpg")
    with pytest.raises(ImageError, match="is a folder"):
        read_image(tmp_path)


@pytest.mark.parametrize("width, height", [(11000, 11000), (20000, 20000)])
def test_too_large_is_refused_from_the_header(tmp_path: Path, width, height):
    assert width * height > MAX_PIXELS
    path = tmp_path / "huge.png"
    path.write_bytes(_png_header_only(width, height))
    with pytest.raises(ImageError, match="megapixels"):
        read_image(path)


def test_size_limit_is_a_parameter(tmp_path: Path):
    path = tmp_path / "a.png"
    path.write_bytes(_png(100, 100))
    with pytest.raises(ImageError, match="limit of 0.005 megapixels"):
        read_image(path, max_pixels=5000)
    assert read_image(path, max_pixels=10000).width == 100


def test_corrupt_pixel_data_is_reported_when_the_file_is_opened(tmp_path: Path):
    path = tmp_path / "broken.png"
    path.write_bytes(_png_header_only(64, 48))  # valid header, no real pixel data
    with pytest.raises(ImageError, match="cannot be decoded"):
        read_image(path)


def test_exif_focal_is_a_prior_with_the_budgeted_sigma(tmp_path: Path):
    """The EXIF focal length comes with σ (core.focal_prior), never as an exact value."""
    from sv3dvision.core.focal_prior import focal_relative_sigma

    path = tmp_path / "exif.jpg"
    path.write_bytes(_jpeg_with_exif(300, 200, focal_length=4.2, focal_35mm=28))
    img = read_image(path)
    prior = img.exif.focal_prior(img.width, img.height)
    assert prior.focal_px == pytest.approx(img.exif.focal_px_estimate(300, 200)[0])
    assert prior.relative_sigma == pytest.approx(focal_relative_sigma(focal_35mm=28))
    assert 0.03 < prior.relative_sigma < 0.04
    fp = tmp_path / "fp.jpg"
    fp.write_bytes(
        _jpeg_with_exif(300, 200, focal_length=4.0, fp_xres=250.0, fp_yres=250.0, fp_unit=4)
    )
    prior = read_image(fp).exif.focal_prior(300, 200)
    assert prior.focal_px == pytest.approx(1000.0) and "unresized" in prior.source
    assert prior.relative_sigma == pytest.approx(focal_relative_sigma(focal_mm=4.0))


def test_an_image_error_is_one_line_whatever_the_file_name(tmp_path):
    """The fuzzer's long tier: a photo path holding a line break gave a two-line problem."""
    import pytest

    from sv3dvision.io.image import ImageError, read_image

    with pytest.raises(ImageError) as err:
        read_image(tmp_path / "line\nbreak.jpg")
    assert "\n" not in str(err.value) and "line\\nbreak.jpg" in str(err.value)
