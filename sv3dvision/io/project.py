"""Loading and saving project files (``resources/docs/project-file.md`` describes the format).

Load: read the text (UTF-8) -> strict JSON (no NaN, no duplicate keys) -> upgrade to the
current ``schema_version`` (:mod:`.migrations`) -> JSON Schema -> build the
:class:`~sv3dvision.model.project.Project` -> consistency checks
(:func:`sv3dvision.model.validate.check_project`) -> check the image (exists, readable,
SHA-256 as recorded). Anything wrong with the file raises :class:`ProjectError` whose
message is one line naming the field. Anything wrong with the image is a *warning* returned
with the project: the caller must show it (the command line prints it and puts it in its
JSON; the GUI shows a banner).

Save: atomic (:mod:`.atomic`), image path relative to the project file's folder, finite
numbers only. The image itself is never written.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..core.problems import Problem
from ..core.scene import CameraProfileRef
from ..model.project import (
    DEFAULT_LINE_SIGMA_PX,
    DEFAULT_POINT_SIGMA_PX,
    CameraKnowns,
    FaceSpec,
    ImageRef,
    Measurement,
    Point,
    Project,
    Reference,
    Take,
    as_segment,
)
from ..model.validate import check_project
from ..version import program_version
from .atomic import atomic_write_text
from .image import ImageError, ImageFile, read_image, sha256_file
from .jsonio import JSONInputError, dumps_finite, loads_strict
from .migrations import CURRENT_VERSION, SCHEMA_NAME, MigrationError, migrate
from .project_photos import (
    check_photo_images,
    photo_camera_errors,
    photos_document,
    photos_from_document,
)
from .reading import ReadRefused, one_line, read_regular_file
from .schema import schema_errors

MAX_PROJECT_BYTES = 64 * 1024 * 1024


class ProjectError(Exception):
    """A project file that cannot be used. ``errors`` lists every problem found (one line
    each, naming the field); ``str(err)`` is the first, with a count of the others."""

    def __init__(self, errors: list[str] | str, source: str | None = None):
        errors = [errors] if isinstance(errors, str) else list(errors)
        self.errors = [one_line(e) for e in errors]
        self.source = source
        first = self.errors[0]
        more = len(self.errors) - 1
        text = first + (f" (and {more} more problem{'s' if more > 1 else ''})" if more else "")
        super().__init__(f"{source}: {text}" if source else text)


@dataclass
class LoadedProject:
    """A project read from ``path``.

    warnings : problems the user must see (image missing, changed, unreadable); they do not
        stop the project from loading.
    image : the image read from disk, or None when it could not be read (see warnings).
    migrated_from : schema versions the file was upgraded from (empty: current version).
    """

    project: Project
    path: Path
    warnings: list[Problem] = field(default_factory=list)
    image: ImageFile | None = None
    migrated_from: list[int] = field(default_factory=list)


# --- document -> Project ---------------------------------------------------------------


def _tuple(value: Any) -> Any:
    # Any: a pair or a triple of floats, the arity the schema checked for the key.
    return None if value is None else tuple(float(x) for x in value)


def _through(value: Any) -> str | tuple[str, str] | None:
    if value is None or isinstance(value, str):
        return value
    return tuple(value)


def _measurement(m: dict[str, Any]) -> Measurement:
    value = m.get("reference_value")
    return Measurement(
        id=m["id"],
        kind=m["kind"],
        points=tuple(m["points"]),
        label=m.get("label"),
        reference_value=None if value is None else float(value),
        takes=[
            Take(xy={name: _tuple(xy) for name, xy in t["xy"].items()}, operator=t.get("operator"))
            for t in m.get("takes", [])
        ],
    )


def _face(f: dict[str, Any]) -> FaceSpec:
    return FaceSpec(
        id=f["id"],
        points=tuple(f.get("points", ())),
        texture=bool(f.get("texture", True)),
        color=_tuple(f.get("color")),
        transparency=None if f.get("transparency") is None else float(f["transparency"]),
        proposal=bool(f.get("proposal", False)),
    )


def _face_document(f: FaceSpec) -> dict[str, Any]:
    """Optional keys only when set (texture only when false: true is the default); a
    proposal is written as ``{"id": ..., "proposal": true}`` without points."""
    out: dict[str, Any] = (
        {"id": f.id, "proposal": True} if f.proposal else {"id": f.id, "points": list(f.points)}
    )
    if not f.texture:
        out["texture"] = False
    if f.color is not None:
        out["color"] = list(f.color)
    if f.transparency is not None:
        out["transparency"] = f.transparency
    return out


def resolve_image_path(stored: str, base_dir: Path) -> Path:
    """Absolute path of the image named ``stored`` in a project file in ``base_dir``."""
    p = Path(stored)
    return p if p.is_absolute() else (base_dir / p)


# A known distance shorter than a micrometre is a typing or unit error, and one near the
# smallest float makes the scale underflow: the solve then fails with misleading reasons.
MIN_REFERENCE_LENGTH_M = 1e-6


def _range_errors(doc: dict[str, Any]) -> list[str]:
    """Checks the JSON Schema cannot state (the schema only says "> 0")."""
    return [
        f"references[{i}].length: {r['length']:g} m is shorter than a micrometre "
        f"({MIN_REFERENCE_LENGTH_M:g} m); is the unit right?"
        for i, r in enumerate(doc.get("references", []))
        if r["length"] < MIN_REFERENCE_LENGTH_M
    ]


def _camera_errors(doc: dict[str, Any]) -> list[str]:
    """A profile replaces the typed camera values: both at once would be ambiguous."""
    cam = doc.get("camera") or {}
    errors = []
    if cam.get("profile") is not None:
        for key in ("focal_px", "principal_point", "k_sigma", "focal_sigma_px"):
            if cam.get(key) is not None:
                errors.append(
                    f"camera.{key}: must be null when camera.profile is given "
                    "(the profile's value is used)"
                )
        for key in ("k1", "k2"):
            if cam.get(key, 0.0) != 0.0:
                errors.append(
                    f"camera.{key}: must be 0 when camera.profile is given "
                    "(the profile's value is used)"
                )
        cov = cam["profile"]["covariance"]
        if any(
            abs(cov[i][j] - cov[j][i]) > 1e-9 * max(abs(cov[i][j]), abs(cov[j][i]), 1e-300)
            for i in range(5)
            for j in range(i)
        ) or any(cov[i][i] < 0 for i in range(5)):
            errors.append(
                "camera.profile.covariance: must be symmetric with a non-negative diagonal"
            )
        size = tuple(cam["profile"]["image_size"])
        img = doc["image"]
        if img.get("width") and img.get("height") and size != (img["width"], img["height"]):
            errors.append(
                f"camera.profile: the profile is for {size[0]}x{size[1]} photos, the "
                f"image is {img['width']}x{img['height']}"
            )
    if cam.get("focal_sigma_px") is not None and cam.get("focal_px") is None:
        errors.append("camera.focal_sigma_px: needs camera.focal_px (the σ of which value?)")
    return errors


def _profile_ref(p: dict[str, Any] | None, base_dir: Path) -> CameraProfileRef | None:
    if p is None:
        return None
    return CameraProfileRef(
        path=str(resolve_image_path(p["path"], base_dir)),
        sha256=p["sha256"],
        image_size=(int(p["image_size"][0]), int(p["image_size"][1])),
        focal_px=float(p["focal_px"]),
        principal_point=(float(p["principal_point"][0]), float(p["principal_point"][1])),
        k1=float(p["k1"]),
        k2=float(p["k2"]),
        covariance=tuple(tuple(float(x) for x in row) for row in p["covariance"]),
        rms_px=None if p.get("rms_px") is None else float(p["rms_px"]),
    )


def profile_ref_document(ref: CameraProfileRef, project_path: Path) -> dict[str, Any]:
    """The ``camera.profile`` block of a project saved at ``project_path``."""
    return {
        "path": _stored_image_path(ref.path, project_path),
        "sha256": ref.sha256,
        "image_size": list(ref.image_size),
        "focal_px": ref.focal_px,
        "principal_point": list(ref.principal_point),
        "k1": ref.k1,
        "k2": ref.k2,
        "covariance": [list(row) for row in ref.covariance],
        "rms_px": ref.rms_px,
    }


# A project nests 6 levels at most (measurements[i].takes[k].xy.NAME[j]); anything far deeper
# is hostile and would exhaust the recursion of every later step (deepcopy, the schema).
MAX_NESTING = 32

# Where a value sits in the document: its keys and indices from the top.
FieldPath = tuple[str | int, ...]


def _field_name(path: FieldPath) -> str:
    out = ""
    for key in path:
        out += f"[{key}]" if isinstance(key, int) else (f".{key}" if out else str(key))
    return one_line(out.encode("utf-8", "backslashreplace").decode("utf-8")) or "project"


def _has_lone_surrogate(text: str) -> bool:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return True
    return False


def _is_file_name_bytes(text: str) -> bool:
    """Whether every lone surrogate of ``text`` is a byte of a file name that is not UTF-8
    (U+DC80..U+DCFF, Python's surrogateescape), so the name is the file's own bytes."""
    try:
        os.fsencode(text)
    except UnicodeEncodeError:
        return False
    return True


# Longest lists the schema allows (its maxItems): a segment list, and every other list or
# object. Longer ones are refused before the schema, which would spend minutes listing
# every item of a 10^6-item list.
MAX_SEGMENTS = 100_000
MAX_ITEMS = 10_000
_NUMBER = (int, float)


def _segment_lists(document: Any) -> list[tuple[FieldPath, list[Any]]]:
    """The (path, list) of the document's segment lists: vanishing_lines.X/Y/Z, outlier_lines."""
    out: list[tuple[FieldPath, list[Any]]] = []
    if isinstance(document, dict):
        lines = document.get("vanishing_lines")
        if isinstance(lines, dict):
            out += [(("vanishing_lines", k), v) for k, v in lines.items() if isinstance(v, list)]
        if isinstance(document.get("outlier_lines"), list):
            out.append((("outlier_lines",), document["outlier_lines"]))
    return out


def _plain_segments(segs: list[Any]) -> bool:
    """Whether every item is 4 plain numbers within the schema's range: such a list (100,000
    extracted lines) needs no item-by-item walk nor schema check."""
    return len(segs) <= MAX_SEGMENTS and all(
        type(s) is list and len(s) == 4 and all(type(x) in _NUMBER and -1e6 <= x <= 1e6 for x in s)
        for s in segs
    )


def _schema_view(document: Any, plain: list[FieldPath]) -> Any:
    """``document`` with each plain segment list cut to its first item, for the schema."""
    if not plain:
        return document
    view = dict(document)
    for path in plain:
        if path[0] == "vanishing_lines":
            view["vanishing_lines"] = dict(view["vanishing_lines"])
            view["vanishing_lines"][path[1]] = document["vanishing_lines"][path[1]][:1]
        else:
            view[path[0]] = document[path[0]][:1]
    return view


def structure_errors(document: Any, plain: list[FieldPath] | None = None) -> list[str]:
    """What no later step can survive, found by one iterative walk: nesting deeper than
    :data:`MAX_NESTING` and text with a lone surrogate (``"\\ud800"`` is valid JSON but no
    character: it can be neither printed nor saved as UTF-8). One message, naming the field."""
    from ..model.validate import MAX_POINTS

    skip = set(plain or ())
    segment_paths = {p for p, _ in _segment_lists(document)}
    stack: list[tuple[FieldPath, Any]] = [((), document)]
    while stack:
        path, value = stack.pop()
        if path in skip:
            continue
        if isinstance(value, (list, dict)):
            limit = (
                MAX_SEGMENTS
                if path in segment_paths
                else MAX_POINTS
                if path == ("points",)
                else MAX_ITEMS
            )
            if len(value) > limit:
                what = "points" if path == ("points",) else "items"
                return [
                    f"{_field_name(path)}: {len(value)} {what}, more than the {limit} a "
                    "project may hold"
                ]
        if len(path) > MAX_NESTING:
            return [
                f"{_field_name(path[:1])}: nested more than {MAX_NESTING} levels deep "
                "(a project file nests 6 at most)"
            ]
        if isinstance(value, str):
            if _has_lone_surrogate(value) and not (
                path[-2:] == ("image", "path") and _is_file_name_bytes(value)
            ):
                return [
                    f"{_field_name(path)}: the text holds a lone surrogate (an escape such as "
                    "\\ud800 that is not a character)"
                ]
        elif isinstance(value, dict):
            for key in value:
                if _has_lone_surrogate(key):
                    return [
                        f"{_field_name(path + (key,))}: the name holds a lone surrogate (an "
                        "escape such as \\ud800 that is not a character)"
                    ]
            stack.extend((path + (key,), item) for key, item in reversed(value.items()))
        elif isinstance(value, list):
            stack.extend((path + (i,), item) for i, item in reversed(list(enumerate(value))))
    return []


def camera_from_document(cam: dict[str, Any], base_dir: Path) -> CameraKnowns:
    """The ``camera`` block (of the project or of one of its photos) in memory."""
    return CameraKnowns(
        focal_px=cam.get("focal_px"),
        principal_point=_tuple(cam.get("principal_point")),
        k1=float(cam.get("k1", 0.0)),
        k2=float(cam.get("k2", 0.0)),
        k_sigma=_tuple(cam.get("k_sigma")),
        mode=cam.get("mode", "auto"),
        focal_sigma_px=cam.get("focal_sigma_px"),
        focal_source=cam.get("focal_source"),
        profile=_profile_ref(cam.get("profile"), base_dir),
    )


def image_from_document(img: dict[str, Any], base_dir: Path) -> ImageRef:
    """The ``image`` block (of the project or of one of its photos), path made absolute."""
    return ImageRef(
        path=str(resolve_image_path(img["path"], base_dir)),
        sha256=img.get("sha256"),
        width=img.get("width"),
        height=img.get("height"),
    )


def project_from_document(document: Any, base_dir: Path) -> tuple[Project, list[int]]:
    """A Project from a parsed document of any supported version; raises ProjectError."""
    plain = [path for path, segs in _segment_lists(document) if _plain_segments(segs)]
    errors = structure_errors(document, plain)
    if errors:
        raise ProjectError(errors)
    try:
        doc, migrated = migrate(document)
    except MigrationError as err:
        raise ProjectError(str(err)) from None
    if migrated:  # an upgrade may have moved things: the new document's lists are judged anew
        plain = [path for path, segs in _segment_lists(doc) if _plain_segments(segs)]
    errors = (
        schema_errors(_schema_view(doc, plain), CURRENT_VERSION)
        or _range_errors(doc)
        or _camera_errors(doc)
        or photo_camera_errors(doc, _camera_errors)
    )
    if errors:
        raise ProjectError(errors)
    img = doc["image"]
    cam = doc.get("camera", {})
    project = Project(
        image=image_from_document(img, base_dir),
        camera=camera_from_document(cam, base_dir),
        point_sigma_px=float(doc.get("point_sigma_px", DEFAULT_POINT_SIGMA_PX)),
        line_weighting=doc.get("line_weighting", "uniform"),
        extracted_axes=list(doc.get("extracted_axes", [])),
        line_sigma_px=float(doc.get("line_sigma_px", DEFAULT_LINE_SIGMA_PX)),
        vanishing_lines={
            axis: [as_segment(seg) for seg in segs]
            for axis, segs in doc.get("vanishing_lines", {}).items()
        },
        points={
            name: Point(
                xy=_tuple(p.get("xy")),
                on=p["on"],
                through=_through(p.get("through")),
                xyz=_tuple(p.get("xyz")),
                sigma_xyz=_tuple(p.get("sigma_xyz")),
            )
            for name, p in doc.get("points", {}).items()
        },
        references=[
            Reference(
                points=tuple(r["points"]),
                length=float(r["length"]),
                sigma=float(r.get("sigma", 0.0)),
                source=str(r.get("source", "")),
            )
            for r in doc.get("references", [])
        ],
        measurements=[_measurement(m) for m in doc.get("measurements", [])],
        outlier_lines=[as_segment(seg) for seg in doc.get("outlier_lines", [])],
        faces=[_face(f) for f in doc.get("faces", [])],
        photos=photos_from_document(doc, base_dir),
        shared_camera=bool(doc.get("shared_camera", False)),
    )
    findings = check_project(project)
    if findings:
        raise ProjectError([str(f) for f in findings])
    return project, migrated


def parse_project_text(text: str, base_dir: Path) -> tuple[Project, list[int]]:
    """A Project from the text of a project file in ``base_dir``; raises ProjectError."""
    try:
        document = loads_strict(text)
    except JSONInputError as err:
        raise ProjectError(str(err)) from None
    return project_from_document(document, base_dir)


# --- Project -> document ---------------------------------------------------------------


def _stored_image_path(image_path: str, project_path: Path) -> str:
    """The image path as written in a project file at ``project_path``: relative to its
    folder with forward slashes when the image lies below that folder (the two move
    together), else absolute; normalised either way (no ``..``: a path climbing out of the
    project's folder named a place the project cannot move with)."""
    image = Path(os.path.abspath(image_path))
    folder = Path(os.path.abspath(project_path)).parent
    if image.is_relative_to(folder):
        return image.relative_to(folder).as_posix()
    return image.as_posix()


def image_document(image: ImageRef, project_path: Path) -> dict[str, Any]:
    """The ``image`` block of a project (or of one of its photos) saved at ``project_path``."""
    return {
        "path": _stored_image_path(image.path, project_path),
        "sha256": image.sha256,
        "width": image.width,
        "height": image.height,
    }


def _reference_document(r: Reference) -> dict[str, Any]:
    """A reference's JSON; version 3's ``source`` only when stated, so an unsourced
    reference keeps its old keys."""
    doc: dict[str, Any] = {"points": list(r.points), "length": r.length, "sigma": r.sigma}
    if r.source:
        doc["source"] = r.source
    return doc


def _point_document(p: Point) -> dict[str, Any]:
    out: dict[str, Any] = {"xy": None if p.xy is None else list(p.xy), "on": p.on}
    if p.through is not None:
        out["through"] = p.through if isinstance(p.through, str) else list(p.through)
    if p.xyz is not None:
        out["xyz"] = list(p.xyz)
    if p.sigma_xyz is not None:
        out["sigma_xyz"] = list(p.sigma_xyz)
    return out


def _measurement_document(m: Measurement) -> dict[str, Any]:
    """Optional keys only when set, so a project without them stays a plain version 1 file."""
    out: dict[str, Any] = {"id": m.id, "kind": m.kind, "points": list(m.points)}
    if m.label is not None:
        out["label"] = m.label
    if m.reference_value is not None:
        out["reference_value"] = m.reference_value
    if m.takes:
        out["takes"] = [
            {
                **({"operator": t.operator} if t.operator is not None else {}),
                "xy": {name: list(xy) for name, xy in t.xy.items()},
            }
            for t in m.takes
        ]
    return out


def document_from_project(project: Project, project_path: Path) -> dict[str, Any]:
    """The JSON document of ``project`` saved at ``project_path`` (current version)."""
    cam = project.camera
    doc = {
        "schema": SCHEMA_NAME,
        "schema_version": CURRENT_VERSION,
        "generator": f"sv3dvision {program_version()}",
        "image": image_document(project.image, project_path),
        "camera": camera_document(cam, project_path),
        "point_sigma_px": project.point_sigma_px,
        "line_weighting": project.line_weighting,
        "line_sigma_px": project.line_sigma_px,
        "vanishing_lines": {
            axis: [list(seg) for seg in segs] for axis, segs in project.vanishing_lines.items()
        },
        "points": {name: _point_document(p) for name, p in project.points.items()},
        "references": [_reference_document(r) for r in project.references],
        "measurements": [_measurement_document(m) for m in project.measurements],
    }
    if project.extracted_axes:  # optional key, like outlier_lines
        doc["extracted_axes"] = list(project.extracted_axes)
    if project.outlier_lines:  # optional key: files without outliers stay as they were
        doc["outlier_lines"] = [list(seg) for seg in project.outlier_lines]
    if project.faces:  # optional key, likewise: files without faces stay as they were
        doc["faces"] = [_face_document(f) for f in project.faces]
    if project.photos:  # optional key: a one-photo project stays as it was
        doc["photos"] = photos_document(project, project_path)
        if project.shared_camera:
            doc["shared_camera"] = True
    return doc


def camera_document(cam: CameraKnowns, project_path: Path) -> dict[str, Any]:
    """The ``camera`` block; version 2's keys only when set, so a project without them
    keeps its old keys."""
    camera: dict[str, Any] = {
        "focal_px": cam.focal_px,
        "principal_point": None if cam.principal_point is None else list(cam.principal_point),
        "k1": cam.k1,
        "k2": cam.k2,
        "k_sigma": None if cam.k_sigma is None else list(cam.k_sigma),
        "mode": cam.mode,
    }
    if cam.focal_sigma_px is not None:
        camera["focal_sigma_px"] = cam.focal_sigma_px
    if cam.focal_source is not None:
        camera["focal_source"] = cam.focal_source
    if cam.profile is not None:
        camera["profile"] = profile_ref_document(cam.profile, project_path)
    return camera


def save_project(project: Project, path: str | os.PathLike[str]) -> None:
    """Write ``project`` to ``path`` atomically. Refuses (ProjectError) a project that would
    not load again, so a file on disk is always valid. Never touches the image."""
    path = Path(path)
    findings = check_project(project)
    if findings:
        raise ProjectError([str(f) for f in findings], source=str(path))
    document = document_from_project(project, path)
    try:
        text = dumps_finite(document)
    except (TypeError, ValueError) as err:
        raise ProjectError(
            f"project: cannot be written as JSON ({err})", source=str(path)
        ) from None
    errors = schema_errors(loads_strict(text), CURRENT_VERSION)
    if errors:
        raise ProjectError(errors, source=str(path))
    images = [project.image.path] + [ph.image.path for ph in project.photos]
    if any(Path(os.path.abspath(path)) == Path(os.path.abspath(i)) for i in images):
        raise ProjectError("refusing to write the project over its own image", source=str(path))
    try:
        atomic_write_text(path, text)
    except OSError as err:
        raise ProjectError(
            f"cannot write the file ({err.strerror or err})", source=str(path)
        ) from None


# --- the image ---------------------------------------------------------------------------


def check_image(project: Project) -> tuple[ImageFile | None, list[Problem]]:
    """Read the project's image and compare it with what the project recorded.

    Fills in ``project.image.width``/``height`` from the image when they were not recorded
    (never the SHA-256: a file that was never verified stays unverified). Returns the image
    (None if unreadable) and the warnings the user must see.
    """
    warnings: list[Problem] = []
    ref = project.image
    try:
        image = read_image(ref.path)
    except ImageError as err:
        code = "image_missing" if "not found" in str(err) else "image_unreadable"
        warnings.append(
            Problem(
                code,
                f"{err}; the measurements cannot be checked against the photo",
                "image.path",
                "warning",
            )
        )
        return None, warnings
    if ref.sha256 is None:
        warnings.append(
            Problem(
                "image_sha256_missing",
                f"no SHA-256 is recorded for the image, so it cannot be verified "
                f"(the file's SHA-256 is {image.sha256})",
                "image.sha256",
                "warning",
            )
        )
    elif image.sha256 != ref.sha256:
        warnings.append(
            Problem(
                "image_sha256_mismatch",
                f"the image file is not the one the project was made with: SHA-256 "
                f"{image.sha256} found, {ref.sha256} recorded",
                "image.sha256",
                "warning",
            )
        )
    if (ref.width, ref.height) != (None, None) and (ref.width, ref.height) != (
        image.width,
        image.height,
    ):
        warnings.append(
            Problem(
                "image_size_mismatch",
                f"the image is {image.width}x{image.height} pixels but the project "
                f"recorded {ref.width}x{ref.height}; the recorded size is used",
                "image.width",
                "warning",
            )
        )
    if ref.width is None or ref.height is None:
        ref.width, ref.height = image.width, image.height
    return image, warnings


def check_profile(project: Project) -> list[Problem]:
    """Warnings about the camera profile the project names: its file is gone or is not the
    one recorded. The values recorded in the project are used either way."""
    ref = project.camera.profile
    if ref is None:
        return []
    try:
        found = sha256_file(ref.path)
    except OSError:
        return [
            Problem(
                "camera_profile_missing",
                f"the camera profile {ref.path} is not found; the values recorded in the "
                "project are used",
                "camera.profile.path",
                "warning",
            )
        ]
    if found != ref.sha256:
        return [
            Problem(
                "camera_profile_changed",
                f"the camera profile {ref.path} is not the one the project was made with "
                f"(SHA-256 {found} found, {ref.sha256} recorded); the values recorded in "
                "the project are used",
                "camera.profile.sha256",
                "warning",
            )
        ]
    return []


def load_project(path: str | os.PathLike[str], *, with_image: bool = True) -> LoadedProject:
    """Load the project file at ``path``; raises ProjectError (message names the file and
    the field). With ``with_image``, the image is read and checked (see check_image)."""
    path = Path(path)
    source = str(path)
    try:
        raw = read_regular_file(path, MAX_PROJECT_BYTES)
    except ReadRefused as err:
        raise ProjectError(f"{err}; a project must be a regular file", source) from None
    except FileNotFoundError:
        raise ProjectError("file not found", source) from None
    except IsADirectoryError:
        raise ProjectError("is a folder, not a project file", source) from None
    except OSError as err:
        raise ProjectError(f"cannot read the file ({err.strerror or err})", source) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise ProjectError(
            f"not UTF-8 text (byte {err.start}); is this a project file?", source
        ) from None
    try:
        project, migrated = parse_project_text(text, Path(os.path.abspath(path)).parent)
    except ProjectError as err:
        raise ProjectError(err.errors, source) from None
    loaded = LoadedProject(project=project, path=path, migrated_from=migrated)
    if with_image:
        loaded.image, loaded.warnings = check_image(project)
        loaded.warnings += check_photo_images(project)
    loaded.warnings += check_profile(project)
    return loaded


def is_project_file(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is a regular file holding a project document (any schema version),
    so that no summary or export is ever written over it."""
    try:
        raw = read_regular_file(path, MAX_PROJECT_BYTES)
        doc = loads_strict(raw.decode("utf-8-sig"))
    except (OSError, ValueError, JSONInputError, RecursionError):
        return False
    return isinstance(doc, dict) and (doc.get("schema") == SCHEMA_NAME or "schema_version" in doc)


def image_ref_for(image_path: str | os.PathLike[str]) -> tuple[ImageRef, ImageFile]:
    """Read the image at ``image_path`` and describe it as a project's image (absolute path,
    SHA-256, size). Raises ImageError when the image cannot be used.

    Also how a moved or re-exported image is re-linked: the caller applies the new ImageRef
    as an undoable edit, an explicit user decision that is never made implicitly."""
    image = read_image(image_path)
    ref = ImageRef(
        path=os.path.abspath(image_path),
        sha256=image.sha256,
        width=image.width,
        height=image.height,
    )
    return ref, image


def new_project(image_path: str | os.PathLike[str]) -> tuple[Project, ImageFile]:
    """A fresh project for the image at ``image_path``. Raises ImageError."""
    ref, image = image_ref_for(image_path)
    return Project(image=ref), image
