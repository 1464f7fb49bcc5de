"""The project state: one photograph and everything the user said about it.

Mirrors the project file (``resources/docs/project-file.md``) field by field, in memory.
Pixel positions are *distorted* pixels of the image as displayed (origin at the centre of
the top-left pixel, y down); lengths are metres. Reading and writing files is done by
:mod:`sv3dvision.io.project`; this module only holds the state and turns it into the solver's
:class:`~sv3dvision.core.scene.SceneInputs`.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any, TypeVar, cast

import numpy as np

from ..core import AXES
from ..core.scene import (
    CameraPrior,
    CameraProfileRef,  # noqa: F401 - the project's type of it
    MeasurementSpec,
    PointSpec,
    ReferenceSpec,
    SceneInputs,
)

LINE_WEIGHTINGS = ("uniform", "length")
DEFAULT_POINT_SIGMA_PX = 1.0
DEFAULT_LINE_SIGMA_PX = 1.0

Segment = tuple[float, float, float, float]
_T = TypeVar("_T")


def as_segment(values: Iterable[Any]) -> Segment:
    """A line ``(u1, v1, u2, v2)`` as the tuple of four floats the project stores."""
    return cast(Segment, tuple(float(x) for x in values))


@dataclass
class ImageRef:
    """The photograph. ``path`` is absolute in memory (the file stores it relative to the
    project file). ``sha256`` is the hex digest of the file bytes; ``width``/``height`` are
    pixels as displayed. None means not known yet."""

    path: str
    sha256: str | None = None
    width: int | None = None
    height: int | None = None


# What the user knows of the camera (None: "estimate it") is the solver's own type: one
# definition of the fields, in core (the name is kept for the project's readers).
CameraKnowns = CameraPrior


@dataclass
class Point:
    """A named image point (distorted pixels) and its constraint (see core.scene.CONSTRAINTS).

    ``through`` is a point name, or a pair of names for ``on == "vertical"``.
    ``xyz``/``sigma_xyz`` (metres) only for ``on == "known"``.
    ``xy`` is the point in photo 0 (the top-level image); None only in a project with
    :attr:`Project.photos` for a point photo 0 does not show (another photo marks it).
    """

    xy: tuple[float, float] | None
    on: str = "floor"
    through: str | tuple[str, str] | None = None
    xyz: tuple[float, float, float] | None = None
    sigma_xyz: tuple[float, float, float] | None = None

    def through_ids(self) -> tuple[str, ...]:
        """The names this point's constraint depends on (0, 1 or 2)."""
        if self.through is None:
            return ()
        if isinstance(self.through, str):
            return (self.through,)
        return tuple(self.through)


@dataclass
class Reference:
    """A known distance ``length`` ± ``sigma`` metres between two named points.

    source : where the length comes from, in the user's words ("tape measure on site",
        "manufacturer's specification"), shown in the report; "" when not stated.
    """

    points: tuple[str, str]
    length: float
    sigma: float = 0.0
    source: str = ""


@dataclass
class Take:
    """One repeated taking of a measurement (e.g. by another operator): the image positions
    (distorted pixels) this take gave to the measurement's points. A point of the
    measurement absent from ``xy`` keeps its current position."""

    xy: dict[str, tuple[float, float]] = field(default_factory=dict)
    operator: str | None = None


@dataclass
class Measurement:
    """A measurement asked for: ``kind`` in core.scene.MEASUREMENT_KINDS over named points.

    label : free text shown instead of the id (None: show the id).
    reference_value : the true value when known (tape, plan), in the measurement's unit;
        the discrepancy of repeated takes is reported against it.
    takes : repeated takings (see :class:`Take`); two or more give the validation statistics
        of :func:`sv3dvision.core.statistics.repeat_statistics`.
    """

    id: str
    kind: str
    points: tuple[str, ...]
    label: str | None = None
    reference_value: float | None = None
    takes: list[Take] = field(default_factory=list)


@dataclass
class FaceSpec:
    """A planar face of the scene the user confirmed: a polygon of named points, in order,
    or one of the faces the program proposes (the floor, a wall), kept by its id.

    points : three or more point ids, all on one plane (the solved positions are the
        vertices); empty for a proposal. proposal : the face is the proposal of this id
        (``core.faces.propose_faces``: "floor", "wall_X=+3.000", ...), rebuilt from the
        current solution at every export, since its extent follows the solved points.
    texture : texture it from the photo by rectification; else it is drawn
        in ``color``. color : (r, g, b) in [0, 1], or None for the default (the photo's
        mean colour on the face). transparency : 0 (opaque) .. 1, or None for opaque.
    """

    id: str
    points: tuple[str, ...]
    texture: bool = True
    color: tuple[float, float, float] | None = None
    transparency: float | None = None
    proposal: bool = False


@dataclass
class Photo:
    """A further photograph of the scene (issue 19): what a one-photo project holds for its
    photo, and its marks. Same meanings as the :class:`Project` fields of the same name,
    except that an axis absent from ``vanishing_lines`` means no lines (no extraction).

    marks : point name -> (u, v), this photo's observation of the point, distorted pixels
        of this photo; every name is a point of :attr:`Project.points`.
    """

    image: ImageRef
    camera: CameraPrior = field(default_factory=CameraPrior)
    point_sigma_px: float = DEFAULT_POINT_SIGMA_PX
    line_weighting: str = "uniform"
    line_sigma_px: float = DEFAULT_LINE_SIGMA_PX
    vanishing_lines: dict[str, list[Segment]] = field(default_factory=dict)
    outlier_lines: list[Segment] = field(default_factory=list)
    extracted_axes: list[str] = field(default_factory=list)
    marks: dict[str, tuple[float, float]] = field(default_factory=dict)


@dataclass
class Project:
    """Everything the user said about one photograph.

    vanishing_lines : {axis: [segment, ...]} with segment ``(u1, v1, u2, v2)`` in distorted
        pixels. An axis absent from the dict means "extract automatically"; an empty list
        means "no lines for this axis".
    points : name -> Point, in insertion order (the order the user created them).
    extracted_axes : axes whose lines the automatic extraction filled: the solve caps their
        VP covariance (extracted segments share errors, see ``core.auto_uncertainty``).
    outlier_lines : segments ``(u1, v1, u2, v2)`` the user (or the automatic extraction)
        marked as outliers: kept so they stay visible and can be taken back, never solved.
    faces : the planar faces the user confirmed (exported instead of the proposals when
        not empty).
    photos : further photographs of the same scene (:class:`Photo`), adjusted together
        with this one (photo 0: ``image``, ``camera``, ``vanishing_lines`` and the points'
        ``xy``); empty: a one-photo project, every field meaning what it always meant.
    shared_camera : with photos, one camera took them all (one f, principal point, k1, k2:
        those of ``camera``); False: each photo's own camera.
    """

    image: ImageRef
    camera: CameraPrior = field(default_factory=CameraPrior)
    point_sigma_px: float = DEFAULT_POINT_SIGMA_PX
    line_weighting: str = "uniform"
    line_sigma_px: float = DEFAULT_LINE_SIGMA_PX
    vanishing_lines: dict[str, list[Segment]] = field(default_factory=dict)
    points: dict[str, Point] = field(default_factory=dict)
    references: list[Reference] = field(default_factory=list)
    measurements: list[Measurement] = field(default_factory=list)
    outlier_lines: list[Segment] = field(default_factory=list)
    faces: list[FaceSpec] = field(default_factory=list)
    extracted_axes: list[str] = field(default_factory=list)
    photos: list[Photo] = field(default_factory=list)
    shared_camera: bool = False

    def copy(self) -> Project:
        """A deep copy (undo snapshots, solving on a worker thread); see :func:`_copy`.

        Segments are tuples of floats (immutable), so the line lists are copied shallowly:
        thousands of extracted lines must not slow down every drag."""
        lines, outliers = self.vanishing_lines, self.outlier_lines
        self.vanishing_lines, self.outlier_lines = {}, []
        try:
            new: Project = _copy(self)
        finally:
            self.vanishing_lines, self.outlier_lines = lines, outliers
        new.vanishing_lines = {
            a: [s if type(s) is tuple else cast(Segment, tuple(s)) for s in segs]
            for a, segs in lines.items()
        }
        new.outlier_lines = [s if type(s) is tuple else cast(Segment, tuple(s)) for s in outliers]
        return new

    def dependents(self, name: str) -> list[str]:
        """Fields that refer to point ``name`` (e.g. ``points.H.through``, ``references[0]``)."""
        found = [
            f"points.{other}.through" for other, p in self.points.items() if name in p.through_ids()
        ]
        found += [f"references[{i}]" for i, r in enumerate(self.references) if name in r.points]
        found += [f"measurements[{i}]" for i, m in enumerate(self.measurements) if name in m.points]
        found += [f"faces[{i}]" for i, f in enumerate(self.faces) if name in f.points]
        return found


_ATOMS = (str, int, float, bool, type(None))


def _copy(obj: Any) -> Any:
    """Deep copy specialised for project state, ~10x faster than copy.deepcopy (an undo
    snapshot is taken on every mouse move of a drag). Tuples of plain values are immutable
    and shared; lists, dicts and dataclasses are copied; anything else falls back to
    copy.deepcopy."""
    if isinstance(obj, _ATOMS):
        return obj
    if isinstance(obj, tuple):
        if all(isinstance(x, _ATOMS) for x in obj):
            return obj
        return tuple(_copy(x) for x in obj)
    if isinstance(obj, list):
        return [_copy(x) for x in obj]
    if isinstance(obj, dict):
        return {k: _copy(v) for k, v in obj.items()}
    if is_dataclass(obj) and not isinstance(obj, type):
        new = object.__new__(type(obj))
        for f in fields(obj):
            object.__setattr__(new, f.name, _copy(getattr(obj, f.name)))
        return new
    return copy.deepcopy(obj)


def as_pair(values: Sequence[_T]) -> tuple[_T, _T]:
    """``tuple(values)`` typed as a pair (the file's arrays were checked by the schema)."""
    return cast("tuple[_T, _T]", tuple(values))


def as_triple(values: Sequence[_T]) -> tuple[_T, _T, _T]:
    """``tuple(values)`` typed as a triple (the file's arrays were checked by the schema)."""
    return cast("tuple[_T, _T, _T]", tuple(values))


def camera_prior(project: Project) -> CameraPrior:
    """What the project knows of the camera, as the solver's CameraPrior (a new object)."""
    cam = project.camera
    if cam.profile is not None:  # the calibrated camera with its covariance
        prof = cam.profile
        cov = np.array(prof.covariance, float)
        sk = np.sqrt(np.clip(np.diag(cov)[3:5], 0.0, None))
        return CameraPrior(
            focal_px=prof.focal_px,
            principal_point=as_pair(prof.principal_point),
            k1=prof.k1,
            k2=prof.k2,
            k_sigma=(float(sk[0]), float(sk[1])),
            mode=cam.mode,
            intrinsics_cov=prof.covariance,
            profile=prof,
        )
    return CameraPrior(
        focal_px=cam.focal_px,
        principal_point=None if cam.principal_point is None else as_pair(cam.principal_point),
        k1=cam.k1,
        k2=cam.k2,
        k_sigma=None if cam.k_sigma is None else as_pair(cam.k_sigma),
        mode=cam.mode,
        focal_source=cam.focal_source,
        focal_sigma_px=cam.focal_sigma_px if cam.focal_px is not None else None,
    )


def scene_inputs(project: Project) -> SceneInputs:
    """The solver's inputs for ``project``.

    Requires the image size (``project.image.width``/``height``): the solver conditions the
    geometry by it and takes the image centre as principal point in 2-VP mode. Raises
    ValueError when it is unknown (the caller reads the image first).
    """
    img = project.image
    if not img.width or not img.height:
        raise ValueError("image.width/height: the image size is unknown (the image was not read)")
    prior = camera_prior(project)
    lines = {
        axis: np.asarray(project.vanishing_lines[axis], dtype=float).reshape(-1, 4)
        for axis in AXES
        if axis in project.vanishing_lines
    }
    points = {}
    for name, p in project.points.items():
        if p.xy is None:  # not seen in photo 0 (a multi-photo project): not in its solve
            continue
        through = (
            p.through if (p.through is None or isinstance(p.through, str)) else list(p.through)
        )
        points[name] = PointSpec(
            id=name,
            xy=as_pair(p.xy),
            on=p.on,
            through=through,
            xyz=None if p.xyz is None else as_triple(p.xyz),
            sigma_xyz=None if p.sigma_xyz is None else as_triple(p.sigma_xyz),
        )
    references = [
        ReferenceSpec(points=as_pair(r.points), length=r.length, sigma=r.sigma)
        for r in project.references
    ]
    measurements = [
        MeasurementSpec(id=m.id, kind=m.kind, points=list(m.points)) for m in project.measurements
    ]
    return SceneInputs(
        width=int(img.width),
        height=int(img.height),
        lines=lines,
        line_weighting=project.line_weighting,
        line_sigma_px=project.line_sigma_px,
        extracted_axes=tuple(a for a in project.extracted_axes if a in lines),
        camera=prior,
        point_sigma_px=project.point_sigma_px,
        points=points,
        references=references,
        measurements=measurements,
    )
