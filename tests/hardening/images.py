"""Bad and unusual image files, generated in the test (no fixtures on disk)."""

from __future__ import annotations

import io
import struct
import zlib

import cv2
import numpy as np
from PIL import Image


def scene(height: int = 120, width: int = 160) -> np.ndarray:
    """(H, W, 3) uint8 RGB with an asymmetric pattern (a bright block at the top left, a
    colour ramp) so that any flip, rotation or channel swap shows."""
    y, x = np.mgrid[0:height, 0:width]
    rgb = np.stack(
        [(x * 255 // max(1, width - 1)), (y * 255 // max(1, height - 1)), np.full_like(x, 60)],
        axis=-1,
    ).astype(np.uint8)
    rgb[: height // 5, : width // 4] = (250, 250, 250)
    return rgb


def encode(rgb_or_gray: np.ndarray, fmt: str, mode: str | None = None, **kw) -> bytes:
    im = Image.fromarray(rgb_or_gray)
    if mode:
        im = im.convert(mode)
    buf = io.BytesIO()
    im.save(buf, fmt, **kw)
    return buf.getvalue()


def jpeg(rgb: np.ndarray | None = None, *, orientation: int | None = None, **kw) -> bytes:
    rgb = scene() if rgb is None else rgb
    if orientation is not None:
        exif = Image.Exif()
        exif[0x0112] = orientation
        kw["exif"] = exif.tobytes()
    return encode(rgb, "JPEG", quality=95, **kw)


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return (
        struct.pack(">I", len(data))
        + kind
        + data
        + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    )


def png_bomb(width: int, height: int, *, real_data: bool) -> bytes:
    """An 8-bit grey PNG declaring width x height. With ``real_data`` the pixel stream is
    complete and valid (all zero, so it compresses about 1000:1: the decompression bomb
    proper); without, the header only."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    if real_data:
        comp = zlib.compressobj(9)
        row = b"\0" * (width + 1)  # filter byte + pixels
        idat = b"".join(comp.compress(row) for _ in range(height)) + comp.flush()
    else:
        idat = zlib.compress(b"\0")
    return (
        b"\x89PNG\r\n\x1a\n"
        + png_chunk(b"IHDR", ihdr)
        + png_chunk(b"IDAT", idat)
        + png_chunk(b"IEND", b"")
    )


def jpeg_declaring(width: int, height: int) -> bytes:
    """A small real JPEG whose frame header (SOF0) is patched to declare width x height."""
    data = bytearray(jpeg())
    i = data.index(b"\xff\xc0")
    struct.pack_into(">HH", data, i + 5, height, width)
    return bytes(data)


def png16(height: int = 60, width: int = 80) -> tuple[bytes, np.ndarray]:
    """A 16-bit grey PNG and its (H, W) uint16 pixels (the full 16-bit range used)."""
    y, x = np.mgrid[0:height, 0:width]
    v = ((x * 65535) // (width - 1)).astype(np.uint16)
    v[: height // 4] = 65535 - v[: height // 4]
    ok, buf = cv2.imencode(".png", v)
    assert ok
    return buf.tobytes(), v


def corrupt_jpeg(rgb: np.ndarray | None = None) -> bytes:
    """A JPEG that decodes, but with damaged entropy-coded data: libjpeg writes "Corrupt JPEG
    data: premature end of data segment" to descriptor 2 while decoding it."""
    rgb = scene(240, 320) if rgb is None else rgb
    data = bytearray(jpeg(rgb))
    for k in range(len(data) // 2, len(data) // 2 + 40, 3):
        data[k] = 0xFF if data[k] != 0xFF else 0
    return bytes(data)
