"""Camera profiles: a calibrated camera as a versioned JSON file (``sv3dvision.camera``).

Written by ``sv3dvision calibrate``, named by a project (``camera.profile``). The format is
``resources/schema/camera-1.schema.json`` and ``resources/docs/camera-profile.md``: the
intrinsics of the program's model (square pixels, zero skew, k1, k2), their 5 x 5 covariance
in the order :data:`PARAMETERS`, the RMS of the calibration, the board and the photos used
with their SHA-256. Load = strict JSON -> schema -> consistency (K agrees with f and the
principal point, the covariance is symmetric and positive semi-definite); every failure is a
:class:`CameraProfileError` with one line naming the field. Save is atomic.
"""

from __future__ import annotations

import datetime as _dt
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.scene import CameraProfileRef
from ..version import program_version
from .atomic import atomic_write_text
from .jsonio import JSONInputError, dumps_finite, loads_strict
from .schema import named_schema_errors

if TYPE_CHECKING:
    from ..core.chessboard import CalibrationEstimate
    from ..model.project import Project

SCHEMA_NAME = "sv3dvision.camera"
CURRENT_VERSION = 1
PARAMETERS = ("focal_px", "cx", "cy", "k1", "k2")
MODEL = (
    "pinhole, square pixels, zero skew, radial distortion k1, k2 (OpenCV's model on "
    "normalised undistorted coordinates, p1 = p2 = k3 = 0); pixel origin at the centre of "
    "the top-left pixel, y down"
)
MAX_PROFILE_BYTES = 16 * 1024 * 1024


class CameraProfileError(ValueError):
    """A camera profile that cannot be used (message: one line naming the field)."""


@dataclass
class ProfilePhoto:
    """One photo given to the calibration: ``used`` or not (``reason``), its RMS (px)."""

    path: str
    sha256: str
    used: bool
    rms_px: float | None = None
    reason: str | None = None


@dataclass
class CameraProfile:
    """A calibrated camera for photos of ``width`` x ``height`` pixels.

    cov : (5, 5) covariance of :data:`PARAMETERS` (px², px, 1). board : ``{"kind",
    "inner_corners": [columns, rows], "square_m"}``.
    """

    width: int
    height: int
    focal_px: float
    principal_point: tuple[float, float]
    k1: float
    k2: float
    cov: np.ndarray
    rms_px: float
    board: dict[str, Any]
    photos: list[ProfilePhoto] = field(default_factory=list)
    n_corners: int = 0
    generator: str | None = None
    created: str | None = None

    @property
    def K(self) -> np.ndarray:
        cx, cy = self.principal_point
        return np.array([[self.focal_px, 0.0, cx], [0.0, self.focal_px, cy], [0.0, 0.0, 1.0]])

    @property
    def sigmas(self) -> np.ndarray:
        """σ of :data:`PARAMETERS`."""
        return np.asarray(np.sqrt(np.clip(np.diag(self.cov), 0.0, None)))

    def size_problem(self, width: int, height: int) -> str | None:
        """Why the profile does not apply to a photo of this size, or None."""
        if (width, height) == (self.width, self.height):
            return None
        return (
            f"the camera profile is for {self.width}x{self.height} photos, this photo is "
            f"{width}x{height} (a resized, cropped or turned photo needs its own calibration)"
        )


def turned_profile(profile: CameraProfile, quarter_turns: int) -> CameraProfile:
    """The profile of the same camera for its photos turned by ``quarter_turns`` x 90°
    counter-clockwise (``np.rot90``): a pixel (u, v) of a W x H photo goes to
    (v, W - 1 - u); the principal point and its covariance follow, f, k1, k2 do not change."""
    p = profile
    W, H = p.width, p.height
    (cx, cy), cov = p.principal_point, np.asarray(p.cov, float)
    for _ in range(quarter_turns % 4):
        T = np.eye(5)
        T[1:3, 1:3] = [[0.0, 1.0], [-1.0, 0.0]]
        cx, cy = cy, W - 1 - cx
        cov = T @ cov @ T.T
        W, H = H, W
    return CameraProfile(
        W,
        H,
        p.focal_px,
        (float(cx), float(cy)),
        p.k1,
        p.k2,
        cov,
        p.rms_px,
        dict(p.board),
        list(p.photos),
        p.n_corners,
        p.generator,
        p.created,
    )


def profile_ref(
    profile: CameraProfile, path: str | os.PathLike[str], sha256: str
) -> CameraProfileRef:
    """The project's record (:class:`~sv3dvision.model.project.CameraProfileRef`) of
    ``profile`` read from ``path`` whose bytes have ``sha256``."""
    return CameraProfileRef(
        path=os.path.abspath(path),
        sha256=sha256,
        image_size=(profile.width, profile.height),
        focal_px=profile.focal_px,
        principal_point=(profile.principal_point[0], profile.principal_point[1]),
        k1=profile.k1,
        k2=profile.k2,
        covariance=tuple(tuple(float(x) for x in row) for row in np.asarray(profile.cov)),
        rms_px=profile.rms_px,
    )


def use_camera_profile(project: Project, path: str | os.PathLike[str]) -> None:
    """Make ``project`` use the camera profile at ``path`` (GUI "Use calibration…", the
    command line): the typed camera values are replaced by the profile's (the mode is
    kept). Raises CameraProfileError when the profile is unusable or is for photos of
    another size than the project's image."""
    from ..model.project import CameraKnowns
    from .image import sha256_file

    profile = load_camera_profile(path)
    img = project.image
    if img.width and img.height:
        problem = profile.size_problem(img.width, img.height)
        if problem:
            raise CameraProfileError(f"{path}: {problem}")
    ref = profile_ref(profile, path, sha256_file(os.fspath(path)))
    project.camera = CameraKnowns(mode=project.camera.mode, profile=ref)


def profile_from_estimate(
    estimate: CalibrationEstimate,
    width: int,
    height: int,
    board: dict[str, Any],
    photos: list[ProfilePhoto],
) -> CameraProfile:
    """A profile from a :class:`sv3dvision.core.chessboard.CalibrationEstimate`."""
    return CameraProfile(
        width=int(width),
        height=int(height),
        focal_px=float(estimate.f),
        principal_point=(float(estimate.K[0, 2]), float(estimate.K[1, 2])),
        k1=float(estimate.k1),
        k2=float(estimate.k2),
        cov=np.asarray(estimate.cov, float),
        rms_px=float(estimate.rms_px),
        board=dict(board),
        photos=list(photos),
        n_corners=int(estimate.n_corners),
        generator=f"sv3dvision {program_version()} calibrate",
        created=_dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
    )


def document_from_profile(profile: CameraProfile) -> dict[str, Any]:
    """The JSON document of ``profile`` (schema version 1)."""
    return {
        "schema": SCHEMA_NAME,
        "schema_version": CURRENT_VERSION,
        "generator": profile.generator or f"sv3dvision {program_version()}",
        "created": profile.created,
        "model": MODEL,
        "image_size": [profile.width, profile.height],
        "focal_px": profile.focal_px,
        "principal_point": list(profile.principal_point),
        "k1": profile.k1,
        "k2": profile.k2,
        "K": profile.K.tolist(),
        "parameters": list(PARAMETERS),
        "covariance": np.asarray(profile.cov).tolist(),
        "rms_px": profile.rms_px,
        "n_corners": profile.n_corners,
        "board": profile.board,
        "photos": [
            {
                "path": p.path,
                "sha256": p.sha256,
                "used": p.used,
                "rms_px": p.rms_px,
                "reason": p.reason,
            }
            for p in profile.photos
        ],
    }


def _consistency_errors(doc: dict[str, Any]) -> list[str]:
    errors = []
    cov = np.asarray(doc["covariance"], float)
    if not np.all(np.isfinite(cov)):
        errors.append("covariance: every entry must be finite")
        return errors
    if not np.allclose(cov, cov.T, rtol=1e-9, atol=1e-12 * max(1.0, np.abs(cov).max())):
        errors.append("covariance: must be symmetric")
    elif np.linalg.eigvalsh(cov).min() < -1e-9 * max(np.abs(cov).max(), 1e-300):
        errors.append("covariance: must be positive semi-definite (a variance cannot be negative)")
    if "K" in doc:
        K = np.asarray(doc["K"], float)
        f, (cx, cy) = doc["focal_px"], doc["principal_point"]
        want = np.array([[f, 0, cx], [0, f, cy], [0, 0, 1]], float)
        if not np.allclose(K, want, rtol=1e-9, atol=1e-9):
            errors.append("K: does not agree with focal_px and principal_point")
    if not any(p.get("used") for p in doc["photos"]):
        errors.append("photos: no photo is marked as used")
    return errors


def profile_from_document(document: Any) -> CameraProfile:
    """A CameraProfile from a parsed document; raises CameraProfileError."""
    if not isinstance(document, dict):
        raise CameraProfileError("camera profile: expected a JSON object at the top level")
    if document.get("schema") != SCHEMA_NAME:
        raise CameraProfileError(
            f'schema: expected "{SCHEMA_NAME}", got '
            f"{document.get('schema')!r} (this is not a camera profile)"
        )
    version = document.get("schema_version")
    if isinstance(version, int) and not isinstance(version, bool) and version > CURRENT_VERSION:
        raise CameraProfileError(
            f"schema_version: this profile is version {version}, newer than "
            f"this program understands ({CURRENT_VERSION})"
        )
    errors = named_schema_errors(document, f"camera-{CURRENT_VERSION}.schema.json")
    errors = errors or _consistency_errors(document)
    if errors:
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise CameraProfileError(errors[0] + more)
    d = document
    return CameraProfile(
        width=d["image_size"][0],
        height=d["image_size"][1],
        focal_px=float(d["focal_px"]),
        principal_point=(float(d["principal_point"][0]), float(d["principal_point"][1])),
        k1=float(d["k1"]),
        k2=float(d["k2"]),
        cov=np.asarray(d["covariance"], float),
        rms_px=float(d["rms_px"]),
        board=dict(d["board"]),
        photos=[
            ProfilePhoto(p["path"], p["sha256"], bool(p["used"]), p.get("rms_px"), p.get("reason"))
            for p in d["photos"]
        ],
        n_corners=int(d.get("n_corners", 0)),
        generator=d.get("generator"),
        created=d.get("created"),
    )


def load_camera_profile(path: str | os.PathLike[str]) -> CameraProfile:
    """Read and check a profile file; raises CameraProfileError (one line, names the file)."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_PROFILE_BYTES:
            raise CameraProfileError(
                f"{path}: larger than {MAX_PROFILE_BYTES >> 20} MB, not a camera profile"
            )
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CameraProfileError(f"{path}: no such camera profile") from None
    except (OSError, UnicodeDecodeError) as err:
        raise CameraProfileError(f"{path}: cannot be read ({err.__class__.__name__})") from None
    try:
        document = loads_strict(text)
    except JSONInputError as err:
        raise CameraProfileError(f"{path}: {err}") from None
    try:
        return profile_from_document(document)
    except CameraProfileError as err:
        raise CameraProfileError(f"{path}: {err}") from None


def save_camera_profile(profile: CameraProfile, path: str | os.PathLike[str]) -> None:
    """Write ``profile`` to ``path`` atomically (finite numbers only)."""
    atomic_write_text(Path(path), dumps_finite(document_from_profile(profile)))
