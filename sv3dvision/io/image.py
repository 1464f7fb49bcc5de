"""Reading a photograph, read-only: bytes, SHA-256, size, pixels, EXIF camera data.

The file is opened once for reading and never written. Its SHA-256 is taken over the exact
file bytes (what a court exhibit's hash is), and the pixels are decoded from those same
bytes with ``cv2.imdecode``, so the hash and the pixels cannot come from different reads.

Orientation: cameras often store a portrait photo as a landscape raster plus an EXIF
orientation tag. The program works on the image *as displayed* by a standard viewer (the
tag applied, as Pillow's ``ImageOps.exif_transpose`` does): ``width``/``height`` are those
of the displayed image, every pixel position in a project refers to it, and the canvas shows
exactly the raster the coordinates refer to. OpenCV's decoder applies the tag (for TIFF it
cannot be told not to: libtiff's reader orients by itself), and it is the one place the tag
is applied; the displayed size is that of the decoded raster (readers disagree on whether a
header's size is the stored or the displayed one: Pillow's TIFF reader reports the turned
size). tests/hardening/test_bad_images.py pins the decoded pixels to Pillow's
``exif_transpose`` for all 8 tags in JPEG, PNG, TIFF and WebP.

Decoding: the pixels are decoded once when the file is read, so a file that cannot be used
(truncated, corrupt, an unsupported pixel format such as 32-bit float TIFF) is refused when
it is opened, with one line saying why, and not later in the middle of a computation. Any
bit depth and channel layout OpenCV reads (8/16-bit, grey, RGB, RGBA, CMYK JPEG, TIFF) is
converted to 8-bit grey and BGR; alpha is dropped.

Size: the pixel count is checked from the header, before any pixel is decoded, so a
decompression bomb (a tiny file declaring a huge raster) is refused without allocating it.
The limit, :data:`MAX_PIXELS` = 120 megapixels, admits today's largest cameras (100 MP
medium format); such an image costs about 1 byte/pixel of memory for the grey raster kept
here (plus 3 bytes/pixel transiently for the colour raster the canvas asks for).

EXIF is read with Pillow, which only parses the header (no pixels are decoded for it).
"""

from __future__ import annotations

import hashlib
import io
import math
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import cv2
import numpy as np
from PIL import Image, UnidentifiedImageError

from .reading import ReadRefused, one_line, read_regular_file

if TYPE_CHECKING:
    from ..core.focal_prior import FocalPrior

MAX_PIXELS = 120_000_000
# A 120-megapixel 16-bit RGBA TIFF without compression is 0.96 GB: nothing usable is larger.
MAX_IMAGE_BYTES = 2**30
# The diagonal of a 36 x 24 mm frame: "35 mm equivalent" focal lengths refer to it.
FULL_FRAME_DIAGONAL_MM = math.hypot(36.0, 24.0)

_EXIF_IFD = 0x8769
_TAG = {
    "make": 0x010F,
    "model": 0x0110,
    "orientation": 0x0112,
    "focal_length": 0x920A,
    "focal_35mm": 0xA405,
    "focal_plane_xres": 0xA20E,
    "focal_plane_yres": 0xA20F,
    "focal_plane_unit": 0xA210,
    "lens_model": 0xA434,
}
# EXIF FocalPlaneResolutionUnit -> millimetres per unit.
_UNIT_MM = {2: 25.4, 3: 10.0, 4: 1.0, 5: 0.001}


class ImageError(Exception):
    """The image cannot be used; the message is one line and names the file (control
    characters of a file name, such as a line break, are escaped: found by the fuzzer)."""

    def __init__(self, message: object = "") -> None:
        text = str(message)
        super().__init__(one_line(text))


@dataclass
class ExifInfo:
    """Camera data from EXIF; None where a tag is absent or unusable.

    focal_length_mm : the lens focal length as recorded.
    focal_length_35mm : the 35 mm-equivalent focal length (mm).
    focal_plane_px_per_mm : sensor resolution (x, y) in pixels per millimetre, as recorded
        for the camera's full-resolution image.
    orientation : EXIF orientation 1..8 (1 = as stored).
    """

    make: str | None = None
    model: str | None = None
    lens_model: str | None = None
    focal_length_mm: float | None = None
    focal_length_35mm: float | None = None
    focal_plane_px_per_mm: tuple[float, float] | None = None
    orientation: int = 1

    @property
    def camera_model(self) -> str | None:
        parts = [p for p in (self.make, self.model) if p]
        return " ".join(parts) or None

    def focal_px_estimate(self, width: int, height: int) -> tuple[float, str] | None:
        """A focal length in pixels for an image of ``width`` x ``height`` (as displayed),
        with a sentence saying where it comes from; None if EXIF cannot give one.

        From the 35 mm equivalent: ``f_px = f35 / 43.27 mm * diagonal_px`` (the equivalent
        is defined on the diagonal, so it holds for any aspect ratio and for resized images).
        Else from focal length x focal-plane resolution, which is only right if the image
        has not been resized or cropped since it left the camera.
        An estimate to start from, not a calibration: the user confirms it.
        """
        diagonal = math.hypot(width, height)
        if self.focal_length_35mm:
            f = self.focal_length_35mm / FULL_FRAME_DIAGONAL_MM * diagonal
            return f, f"EXIF 35 mm-equivalent focal length {self.focal_length_35mm:g} mm"
        if self.focal_length_mm and self.focal_plane_px_per_mm:
            px_per_mm = self.focal_plane_px_per_mm[0]
            f = self.focal_length_mm * px_per_mm
            return f, (
                f"EXIF focal length {self.focal_length_mm:g} mm x focal-plane resolution "
                f"{px_per_mm:g} px/mm (valid only for the camera's unresized image)"
            )
        return None

    def focal_prior(self, width: int, height: int) -> FocalPrior | None:
        """The focal length of :meth:`focal_px_estimate` as a prior with its σ
        (:mod:`sv3dvision.core.focal_prior`), or None."""
        from ..core.focal_prior import focal_prior_35mm, focal_prior_mm

        estimate = self.focal_px_estimate(width, height)
        if estimate is None:
            return None
        if self.focal_length_35mm:
            return focal_prior_35mm(self.focal_length_35mm, width, height)
        assert self.focal_length_mm and self.focal_plane_px_per_mm  # the estimate's other path
        return focal_prior_mm(self.focal_length_mm, self.focal_plane_px_per_mm[0], estimate[1])


@dataclass
class ImageFile:
    """A photograph read from disk. ``data`` is the exact file content."""

    path: Path
    data: bytes = field(repr=False)
    sha256: str
    width: int
    height: int
    exif: ExifInfo

    _gray: np.ndarray | None = field(default=None, repr=False, compare=False)

    def _decode(self, flags: int) -> np.ndarray:
        return decode_displayed(self.data, flags, (self.width, self.height), self.path)

    def gray(self) -> np.ndarray:
        """(H, W) uint8 grayscale as displayed, for line extraction. Read-only: it is the
        raster decoded (and verified) when the file was read, shared by every caller."""
        if self._gray is None:
            # From the colour decode (as read_image does): grey and colour are one raster.
            self._gray = cv2.cvtColor(self.bgr(), cv2.COLOR_BGR2GRAY)
            self._gray.flags.writeable = False
        return self._gray

    def bgr(self) -> np.ndarray:
        """(H, W, 3) uint8 BGR as displayed, for the canvas (decoded anew on each call: a
        100-megapixel colour raster is not kept in memory)."""
        return self._decode(cv2.IMREAD_COLOR)


def decode_displayed(
    data: bytes, flags: int, size: tuple[int, int] | None, path: str | os.PathLike[str]
) -> np.ndarray:
    """Decode ``data`` with cv2 ``flags`` (IMREAD_COLOR: 8-bit BGR, the EXIF orientation
    applied by the decoder); when ``size`` = (width, height) is given, check the raster has
    it. Raises ImageError naming ``path``."""
    buf = np.frombuffer(data, dtype=np.uint8)
    try:
        img = cv2.imdecode(buf, flags)
    except cv2.error:
        img = None
    if img is None or img.size == 0:
        raise ImageError(
            f"{path}: the image data cannot be decoded: the file is truncated or "
            "corrupt, or its pixel format is not supported (e.g. floating-point TIFF)"
        )
    if size is not None and img.shape[:2] != (size[1], size[0]):
        raise ImageError(
            f"{path}: decoded size {img.shape[1]}x{img.shape[0]} differs from "
            f"{size[0]}x{size[1]} decoded before"
        )
    return img


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sha256_file(path: str | Path, chunk: int = 1 << 20) -> str:
    """Hex SHA-256 of a file's bytes, read in chunks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            h.update(block)
    return h.hexdigest()


def _text(value: object) -> str | None:
    if value is None:
        return None
    if isinstance(value, bytes):
        value = value.decode("latin-1", "replace")
    value = str(value).strip("\x00 ").strip()
    return value or None


def _positive(value: Any) -> float | None:
    try:
        x = float(value)
    except (TypeError, ValueError, ZeroDivisionError):
        return None
    return x if math.isfinite(x) and x > 0 else None


def exif_info(pil_image: Image.Image) -> ExifInfo:
    """EXIF camera data of an opened (not decoded) Pillow image."""
    try:
        exif = pil_image.getexif()
        sub = exif.get_ifd(_EXIF_IFD)
    except Exception:  # a malformed EXIF block must not stop the image from loading
        return ExifInfo()

    def tag(name: str) -> Any:
        key = _TAG[name]
        return sub.get(key, exif.get(key))

    # Only IFD0's tag turns the photo (in every decoder and viewer: libjpeg, OpenCV,
    # Pillow's exif_transpose); one in the Exif sub-IFD is not applied, so not reported.
    orientation = exif.get(_TAG["orientation"])
    orientation = int(orientation) if isinstance(orientation, int) and 1 <= orientation <= 8 else 1
    f35 = _positive(tag("focal_35mm"))
    xres, yres = _positive(tag("focal_plane_xres")), _positive(tag("focal_plane_yres"))
    unit_mm = _UNIT_MM.get(tag("focal_plane_unit") or 2)
    plane = (xres / unit_mm, (yres or xres) / unit_mm) if xres and unit_mm else None
    return ExifInfo(
        make=_text(tag("make")),
        model=_text(tag("model")),
        lens_model=_text(tag("lens_model")),
        focal_length_mm=_positive(tag("focal_length")),
        focal_length_35mm=f35,
        focal_plane_px_per_mm=plane,
        orientation=orientation,
    )


def read_image(
    path: str | os.PathLike[str], *, max_pixels: int = MAX_PIXELS, max_bytes: int = MAX_IMAGE_BYTES
) -> ImageFile:
    """Read the image at ``path`` (never writing it): bytes, SHA-256, displayed size, EXIF.

    The size is checked from the header before any pixel is decoded, so an oversized file is
    refused without allocating it; then the pixels are decoded once (see the module
    docstring). Only a regular file of at most ``max_bytes`` is read (a device or FIFO is
    refused at once, see :mod:`sv3dvision.io.reading`). Raises ImageError with a one-line
    message.
    """
    path = Path(path)
    try:
        data = read_regular_file(path, max_bytes)
    except ReadRefused as err:
        raise ImageError(f"{path}: {err}; an image must be a regular file") from None
    except FileNotFoundError:
        raise ImageError(f"{path}: image file not found") from None
    except IsADirectoryError:
        raise ImageError(f"{path}: is a folder, not an image file") from None
    except OSError as err:
        raise ImageError(f"{path}: cannot read the image ({err.strerror or err})") from None
    if not data:
        raise ImageError(f"{path}: the file is empty")
    digest = sha256_bytes(data)
    with warnings.catch_warnings():
        # Pillow's decompression-bomb guard: we apply our own limit below.
        warnings.simplefilter("ignore", Image.DecompressionBombWarning)
        try:
            with Image.open(io.BytesIO(data)) as im:
                raw_w, raw_h = im.size
                exif = exif_info(im)
        except Image.DecompressionBombError:
            raise ImageError(
                f"{path}: the image is larger than {max_pixels / 1e6:g} megapixels"
            ) from None
        except (UnidentifiedImageError, OSError, ValueError, SyntaxError):
            raise ImageError(
                f"{path}: not an image file (or a format that cannot be read)"
            ) from None
        except Exception:  # noqa: BLE001 - a malformed header may raise anything in a parser
            raise ImageError(f"{path}: not an image file (its header is malformed)") from None
    if raw_w <= 0 or raw_h <= 0:
        raise ImageError(f"{path}: the image has no pixels")
    if raw_w * raw_h > max_pixels:  # the count does not depend on the orientation
        raise ImageError(
            f"{path}: the image is {raw_w}x{raw_h} = {raw_w * raw_h / 1e6:.1f} "
            f"megapixels, more than the limit of {max_pixels / 1e6:g} megapixels"
        )
    # Decode now, so a truncated or corrupt file is refused when it is opened. The displayed
    # size is the decoded raster's: whether a reader reports the stored or the displayed
    # size for a rotated photo differs between formats (Pillow's TIFF reader turns it).
    bgr = decode_displayed(data, cv2.IMREAD_COLOR, None, path)
    height, width = bgr.shape[:2]
    if sorted((width, height)) != sorted((raw_w, raw_h)):
        raise ImageError(
            f"{path}: decoded size {width}x{height} differs from the header's {raw_w}x{raw_h}"
        )
    image = ImageFile(path=path, data=data, sha256=digest, width=width, height=height, exif=exif)
    image._gray = cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY)
    image._gray.flags.writeable = False
    return image
