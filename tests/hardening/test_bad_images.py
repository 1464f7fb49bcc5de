"""Bad and unusual photos: each is refused with a one-line message naming the file, or works
with the pixels a standard viewer shows. The command line and the GUI both open images with
sv3dvision.io.image.read_image (via io.project), so a test of read_image covers both; the
end-to-end command-line runs are in test_bad_images_cli.py.

Decision on very large photos: up to MAX_PIXELS = 120 megapixels is accepted (100 MP medium
format cameras exist); the size is checked from the header first, so anything larger, and
any decompression bomb, is refused before a pixel is allocated.
"""

from __future__ import annotations

import io
from pathlib import Path

import cv2
import numpy as np
import pytest
from PIL import Image, ImageOps

from sv3dvision.io.image import MAX_PIXELS, ImageError, read_image

from .images import encode, jpeg, jpeg_declaring, png16, png_bomb, scene


def _write(tmp_path: Path, name: str, data: bytes) -> Path:
    path = tmp_path / name
    path.write_bytes(data)
    return path


def _refused(path: Path, *words: str) -> str:
    with pytest.raises(ImageError) as info:
        read_image(path)
    message = str(info.value)
    assert str(path) in message and "\n" not in message
    for w in words:
        assert w in message, message
    return message


def _viewer_bgr(data: bytes) -> np.ndarray:
    """What a standard viewer shows: Pillow with the EXIF orientation applied, as BGR."""
    with Image.open(io.BytesIO(data)) as im:
        shown = ImageOps.exif_transpose(im).convert("RGB")
    return np.asarray(shown)[:, :, ::-1]


# --- refused ------------------------------------------------------------------------------


def test_zero_bytes(tmp_path):
    _refused(_write(tmp_path, "empty.jpg", b""), "empty")


@pytest.mark.parametrize("keep", [0.1, 0.5, 0.9, 0.999])
def test_truncated_jpeg_is_refused_when_opened(tmp_path, keep):
    data = jpeg(cv2.GaussianBlur(scene(400, 600), (0, 0), 2))
    path = _write(tmp_path, "cut.jpg", data[: int(len(data) * keep)])
    _refused(path, "truncated or corrupt")


def test_truncated_png_is_refused_when_opened(tmp_path):
    data = encode(scene(), "PNG")
    _refused(_write(tmp_path, "cut.png", data[: len(data) * 2 // 3]), "truncated or corrupt")


def test_text_renamed_jpg(tmp_path):
    _refused(
        _write(tmp_path, "notes.jpg", b"Statement of witness A, page 1\n" * 20), "not an image file"
    )


@pytest.mark.parametrize("width, height", [(50_000, 50_000), (11_000, 11_000)])
def test_png_declaring_a_huge_size_is_refused_from_the_header(tmp_path, width, height):
    path = _write(tmp_path, "bomb.png", png_bomb(width, height, real_data=False))
    assert path.stat().st_size < 200
    _refused(path, "megapixels")


def test_png_decompression_bomb_with_valid_data_is_refused(tmp_path):
    # 16000 x 16000 zero pixels: 256 MB decoded from a file of a few hundred kB.
    path = _write(tmp_path, "bomb.png", png_bomb(16_000, 16_000, real_data=True))
    assert path.stat().st_size < 2_000_000 and 16_000**2 > MAX_PIXELS
    _refused(path, "megapixels")


def test_jpeg_declaring_65535_squared_is_refused(tmp_path):
    _refused(_write(tmp_path, "bomb.jpg", jpeg_declaring(65535, 65535)), "megapixels")


def test_float_tiff_is_refused_with_the_reason(tmp_path):
    ok, buf = cv2.imencode(".tiff", np.random.default_rng(0).random((40, 60)).astype(np.float32))
    assert ok
    _refused(_write(tmp_path, "float.tif", buf.tobytes()), "pixel format is not supported")


# --- works, with the pixels a viewer shows ---------------------------------------------------


def test_100_megapixel_image_is_accepted_and_decoded(tmp_path):
    width, height = 12_500, 8_000  # 100 MP, a medium-format frame
    gray = np.zeros((height, width), np.uint8)
    gray[:100, :200] = 255  # marks the top-left corner
    gray[-50:, -80:] = 128
    ok, buf = cv2.imencode(".png", gray, [cv2.IMWRITE_PNG_COMPRESSION, 1])
    assert ok
    path = _write(tmp_path, "big.png", buf.tobytes())
    del gray, buf
    img = read_image(path)
    assert (img.width, img.height) == (width, height)
    g = img.gray()
    assert g.shape == (height, width) and g.dtype == np.uint8
    assert g[:100, :200].min() == 255 and g[-50:, -80:].max() == 128 and g[5000, 5000] == 0
    assert not g.flags.writeable  # the evidence raster is shared read-only


def test_16_bit_png_is_scaled_to_8_bit(tmp_path):
    data, v16 = png16()
    img = read_image(_write(tmp_path, "deep.png", data))
    g = img.gray()
    assert g.dtype == np.uint8 and g.shape == v16.shape
    # 16 -> 8 bit keeps the high byte: the full range maps to the full range.
    assert np.abs(g.astype(int) - (v16 >> 8).astype(int)).max() <= 1
    assert g.min() == 0 and g.max() == 255
    assert img.bgr().shape == v16.shape + (3,)


def test_grayscale_png(tmp_path):
    gray = cv2.cvtColor(scene(), cv2.COLOR_RGB2GRAY)
    img = read_image(_write(tmp_path, "grey.png", encode(gray, "PNG")))
    assert np.array_equal(img.gray(), gray)
    bgr = img.bgr()
    assert bgr.shape == gray.shape + (3,)
    assert all(np.array_equal(bgr[:, :, c], gray) for c in range(3))


def test_rgba_png_drops_alpha_and_keeps_colours(tmp_path):
    rgb = scene()
    alpha = np.zeros(rgb.shape[:2], np.uint8)
    alpha[:, ::2] = 255  # half transparent: the hidden pixels must still be the photo's
    rgba = np.dstack([rgb, alpha])
    img = read_image(_write(tmp_path, "alpha.png", encode(rgba, "PNG")))
    assert np.array_equal(img.bgr(), rgb[:, :, ::-1])


def test_cmyk_jpeg_shows_the_colours_a_viewer_shows(tmp_path):
    data = encode(scene(), "JPEG", mode="CMYK", quality=95)
    with Image.open(io.BytesIO(data)) as im:
        assert im.mode == "CMYK"
    img = read_image(_write(tmp_path, "cmyk.jpg", data))
    diff = np.abs(img.bgr().astype(int) - _viewer_bgr(data).astype(int))
    assert diff.mean() < 3 and img.bgr().shape == (120, 160, 3)


@pytest.mark.parametrize(
    "mode, extra", [("RGB", {}), ("RGB", {"compression": "tiff_lzw"}), ("L", {}), ("I;16", {})]
)
def test_tiff(tmp_path, mode, extra):
    rgb = scene()
    src = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.uint16) * 257 if mode == "I;16" else rgb
    data = encode(src, "TIFF", mode=None if mode == "I;16" else mode, **extra)
    img = read_image(_write(tmp_path, "photo.tif", data))
    assert (img.width, img.height) == (160, 120)
    expected = cv2.cvtColor(
        _viewer_bgr(data)
        if mode != "I;16"
        else cv2.cvtColor((src >> 8).astype(np.uint8), cv2.COLOR_GRAY2BGR),
        cv2.COLOR_BGR2GRAY,
    )
    assert np.abs(img.gray().astype(int) - expected.astype(int)).max() <= 2


def test_multi_page_tiff_uses_the_first_page(tmp_path):
    first, second = scene(), scene()[::-1].copy()
    buf = io.BytesIO()
    Image.fromarray(first).save(buf, "TIFF", save_all=True, append_images=[Image.fromarray(second)])
    img = read_image(_write(tmp_path, "pages.tif", buf.getvalue()))
    assert np.array_equal(img.bgr(), first[:, :, ::-1])


# --- EXIF orientation: the coordinates are those of the displayed photo --------------------


@pytest.mark.parametrize("fmt", ["JPEG", "PNG", "TIFF", "WEBP"])
@pytest.mark.parametrize("orientation", range(1, 9))
def test_exif_orientation_pixels_are_what_a_viewer_shows(tmp_path, fmt, orientation):
    exif = Image.Exif()
    exif[0x0112] = orientation
    kw = {"quality": 100} if fmt == "JPEG" else {"lossless": True} if fmt == "WEBP" else {}
    data = encode(scene(), fmt, exif=exif.tobytes(), **kw)
    img = read_image(_write(tmp_path, f"o{orientation}.{fmt.lower()}", data))
    shown = _viewer_bgr(data)
    assert img.exif.orientation == orientation
    assert (img.height, img.width) == shown.shape[:2]
    assert np.abs(img.bgr().astype(int) - shown.astype(int)).max() <= 3
    assert (
        np.abs(img.gray().astype(int) - cv2.cvtColor(shown, cv2.COLOR_BGR2GRAY).astype(int)).max()
        <= 3
    )


def test_a_point_marked_on_the_displayed_photo_is_where_the_viewer_shows_it(tmp_path):
    """The convention, end to end: a camera held in portrait stores a landscape raster with
    orientation 6 (turn 90 degrees clockwise to view). A mark stored at raster (x, y) must
    be found at displayed (u, v) = (H_stored - 1 - y, x), and everything the program reports
    (size, pixels) is in displayed coordinates."""
    stored = np.zeros((90, 160, 3), np.uint8)  # landscape raster, H=90, W=160
    x, y = 120, 20
    stored[y - 2 : y + 3, x - 2 : x + 3] = 255
    data = jpeg(stored, orientation=6)
    img = read_image(_write(tmp_path, "portrait.jpg", data))
    assert (img.width, img.height) == (90, 160)  # portrait as displayed
    g = img.gray()
    v, u = np.unravel_index(np.argmax(cv2.GaussianBlur(g, (5, 5), 0)), g.shape)
    assert (u, v) == (90 - 1 - y, x)


def test_an_orientation_tag_in_the_exif_sub_ifd_is_not_reported_as_applied(tmp_path):
    # issue 12 D14: decoders apply IFD0's orientation only; the one in the Exif sub-IFD
    # was reported ("EXIF orientation 6") although the pixels were not turned
    from PIL import Image

    exif = Image.Exif()
    exif.get_ifd(0x8769)[0x0112] = 6
    stored = scene(120, 160)
    data = encode(stored, "JPEG", quality=95, exif=exif.tobytes())
    img = read_image(_write(tmp_path, "sub_ifd.jpg", data))
    assert (img.width, img.height) == (160, 120)  # not turned by the decoder
    assert img.exif.orientation == 1
