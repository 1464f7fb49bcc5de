#!/usr/bin/env python3
"""Regenerate the bundled sample and the small unit-test fixture from scenegen.

Dev tool, not part of the program. It renders two rooms of our own with the synthetic
renderer of the workplace (``../shared/tools/scenegen/scenegen.py`` from the repository
root; ``--scenegen`` points elsewhere) and writes:

``resources/samples/``
    ``room.jpg``            1920x1080 oblique view, 3 finite vanishing points, a door, a
                            window, a cabinet, a table, a rug and a person proxy, barrel
                            distortion k1 = -0.03, JPEG quality 90.
    ``room.truth.json``     the renderer's exact ground truth (camera, vanishing points,
                            horizon, named 3-D points, reference, measurements,
                            ground-truth segments), trimmed if it would exceed 1 MB.
    ``room.project.json``   a project file (schema ``sv3dvision.project`` v1) as a user
                            would make it: 6 long ground-truth segments per axis, the
                            reference (door opening width, sigma 2 mm), 7 measurements
                            (person and door heights, rug length, rug-diagonal angle, door,
                            table-top and cabinet-front areas) and their points, each with
                            its constraint; focal length and principal point unknown
                            (self-calibration), k1/k2 as rendered.
``tests/fixtures/box_640/``
    ``image.jpg`` and ``truth.json`` (trimmed) of a 640x480 room for unit tests.

The renders are deterministic for a given scenegen, numpy and OpenCV version.

Usage (from anywhere; needs numpy, scipy, opencv-python-headless)::

    python resources/samples/make_sample.py              # both
    python resources/samples/make_sample.py --only sample
    python resources/samples/make_sample.py --only fixture
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "benchmarks"))
import truth_to_project as t2p  # noqa: E402  (dev tool beside the benchmark)

SAMPLES = REPO / "resources" / "samples"
FIXTURE = REPO / "tests" / "fixtures" / "box_640"
DEFAULT_SCENEGEN = REPO.parent / "shared" / "tools" / "scenegen" / "scenegen.py"

# The sample room. Seed 7 gives a layout where the person, door, table, rug and cabinet are
# all fully visible and clear (checked below through the truth's measurement list).
ROOM_CONFIG = {
    "name": "sv3dvision_sample_room",
    "seed": 7,
    "image": {
        "width": 1920,
        "height": 1080,
        "jpeg_quality": 90,
        "noise_sigma": 1.5,
        "blur_sigma": 0.7,
    },
    "camera": {
        "C": [0.7, 0.65, 1.6],
        "yaw_deg": 40.0,
        "pitch_deg": 15.0,
        "hfov_deg": 72.0,
        "k1": -0.03,
        "k2": 0.0,
    },
    "room": {
        "W": 5.2,
        "D": 4.4,
        "H": 2.6,
        "floor_kind": "tiles",
        "tile": 0.5,
        "wall_kind": "paint",
    },
    "layout": {
        "door": True,
        "window": True,
        "pictures": 1,
        "cabinet": True,
        "rug": True,
        "table": True,
        "person": True,
        "body": False,
    },
}
# Truth measurements put into the sample project, by description (ids depend on the layout).
SAMPLE_MEASUREMENTS = {
    "person height": "person_height",
    "door opening height (left)": "door_height",
    "door opening area": "door_area",
    "rug length": "rug_length",
    "angle between rug diagonals": "rug_diagonals_angle",
    "table top area": "table_top_area",
    "cabinet front face area": "cabinet_front_area",
}

# The unit-test fixture: a small plain room (a "box") with a door, a table and a rug.
BOX_CONFIG = {
    "name": "sv3dvision_box_640",
    "seed": 11,
    "image": {"width": 640, "height": 480, "jpeg_quality": 90, "noise_sigma": 1.5},
    "camera": {
        "C": [0.6, 0.55, 1.55],
        "yaw_deg": 42.0,
        "pitch_deg": 17.0,
        "hfov_deg": 70.0,
        "k1": -0.04,
        "k2": 0.0,
    },
    "room": {"W": 4.4, "D": 3.8, "H": 2.5, "floor_kind": "tiles", "tile": 0.5},
    "layout": {
        "door": True,
        "window": False,
        "pictures": 0,
        "cabinet": True,
        "rug": True,
        "table": True,
        "person": True,
        "body": False,
    },
}

KEEP = (
    "format",
    "generator",
    "conventions",
    "image",
    "camera",
    "room",
    "vanishing_points",
    "horizon_line",
    "points",
    "reference",
    "measurements",
    "segments_gt",
)


def render(scenegen: Path, config: dict, out: Path) -> dict:
    """Run scenegen on a config into ``out``; return its truth."""
    out.mkdir(parents=True, exist_ok=True)
    cfg = out / "scene.json"
    cfg.write_text(json.dumps(config, indent=1))
    subprocess.run(
        [sys.executable, str(scenegen), "--config", str(cfg), "--out", str(out)],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return t2p.load_truth(out / "truth.json")


def trim(truth: dict, limit_bytes: int, drop_polylines: bool = False) -> dict:
    """The truth itself when it fits in ``limit_bytes``; else only the parts in KEEP, and
    (if still too big, or asked) without the sampled polylines of the curved segments."""
    if len(json.dumps(truth)) <= limit_bytes and not drop_polylines:
        return truth
    out = {k: truth[k] for k in KEEP if k in truth}
    out["trimmed"] = "only " + ", ".join(KEEP) + " kept from the renderer's truth.json"
    if drop_polylines or len(json.dumps(out)) > limit_bytes:
        for segs in out["segments_gt"].values():
            for s in segs:
                s.pop("polyline_distorted_px", None)
        out["trimmed"] += "; segment polylines dropped"
    return out


def write_json(path: Path, obj: dict, indent: int | None = 1) -> None:
    path.write_text(json.dumps(obj, indent=indent, ensure_ascii=False) + "\n", encoding="utf-8")


def make_sample(scenegen: Path, tmp: Path) -> None:
    truth = render(scenegen, ROOM_CONFIG, tmp / "room")
    by_desc = {m["description"]: m for m in truth["measurements"]}
    missing = [d for d in SAMPLE_MEASUREMENTS if d not in by_desc]
    if missing:
        sys.exit(f"the rendered room lacks measurements {missing}; change ROOM_CONFIG seed")

    SAMPLES.mkdir(parents=True, exist_ok=True)
    jpg = SAMPLES / "room.jpg"
    shutil.copyfile(tmp / "room" / "image.jpg", jpg)
    write_json(SAMPLES / "room.truth.json", trim(truth, 1_000_000), indent=None)

    ids = [by_desc[d]["id"] for d in SAMPLE_MEASUREMENTS]
    conv = t2p.truth_to_project(
        truth,
        "room.jpg",
        t2p.sha256_file(jpg),
        lines=t2p.long_distinct_lines(truth, per_axis=6),
        measurement_ids=ids,
        point_sigma_px=1.0,
        reference_sigma=0.002,
    )
    if conv.skipped:
        sys.exit(f"sample measurements could not be chained to the floor: {conv.skipped}")
    project = conv.project
    project["generator"] = "resources/samples/make_sample.py"
    # The door's top right corner on the wall through the two floor corners of the door:
    # shows the 'vertical' constraint (the converter would pick the plane X = const).
    # And a cabinet corner on the plane X = const of the cabinet's front through its foot
    # corner: shows a plane constraint (the converter would take the vertical line through
    # cabinet_front_BR). Both hold exactly in the truth; checked here.
    overrides = {
        "door_open_TR": ("vertical", ["door_open_BL", "door_open_BR"], "X"),
        "cabinet_front_TR": ("X", "cabinet_front_BL", "X"),
    }
    for name, (on, through, axis) in overrides.items():
        i = t2p.AXIS_INDEX[axis]
        for q in [through] if isinstance(through, str) else through:
            assert abs(truth["points"][name]["world"][i] - truth["points"][q]["world"][i]) < 1e-9
        project["points"][name].update(on=on, through=through)
    # Readable measurement ids instead of the truth's m01...
    rename = {by_desc[d]["id"]: new for d, new in SAMPLE_MEASUREMENTS.items()}
    for m in project["measurements"]:
        m["id"] = rename[m["id"]]
    write_json(SAMPLES / "room.project.json", project)

    kinds = sorted({p["on"] for p in project["points"].values()})
    print(
        f"sample: {jpg.stat().st_size / 1e6:.2f} MB jpg, {len(project['points'])} points "
        f"({', '.join(kinds)}), lines "
        + " ".join(f"{a}:{len(v)}" for a, v in project["vanishing_lines"].items())
    )
    for m in project["measurements"]:
        old = next(k for k, v in rename.items() if v == m["id"])
        print(f"  {m['id']:20s} {conv.truth_values[old]:.4f} {conv.units[old]}")


def make_fixture(scenegen: Path, tmp: Path) -> None:
    truth = render(scenegen, BOX_CONFIG, tmp / "box")
    FIXTURE.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(tmp / "box" / "image.jpg", FIXTURE / "image.jpg")
    small = trim(truth, 0, drop_polylines=True)
    small["image"]["png"] = None  # the PNG is not shipped
    write_json(FIXTURE / "truth.json", small, indent=None)
    size = sum(p.stat().st_size for p in FIXTURE.iterdir())
    print(f"fixture: {size / 1e3:.0f} kB in {FIXTURE.relative_to(REPO)}")


def main() -> int:
    ap = argparse.ArgumentParser(
        description="Regenerate resources/samples and tests/fixtures/box_640."
    )
    ap.add_argument("--scenegen", type=Path, default=DEFAULT_SCENEGEN)
    ap.add_argument("--only", choices=("sample", "fixture"))
    a = ap.parse_args()
    if not a.scenegen.is_file():
        sys.exit(f"scenegen not found at {a.scenegen}; pass --scenegen PATH")
    with tempfile.TemporaryDirectory() as d:
        if a.only in (None, "sample"):
            make_sample(a.scenegen, Path(d))
        if a.only in (None, "fixture"):
            make_fixture(a.scenegen, Path(d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
