"""Project files: the golden v1 file, round trips, atomic saves, image checks, messages."""

from __future__ import annotations

import copy
import hashlib
import json
import os
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sv3dvision.io import migrations
from sv3dvision.io.migrations import MigrationError, migrate
from sv3dvision.io.project import (
    ProjectError,
    document_from_project,
    load_project,
    new_project,
    parse_project_text,
    project_from_document,
    save_project,
)
from sv3dvision.io.schema import schema_errors
from sv3dvision.model.project import Point

DATA = Path(__file__).parent / "data"
GOLDEN = DATA / "project_v1.json"
GOLDEN_IMAGE = DATA / "project_v1.png"


def golden_doc() -> dict:
    return json.loads(GOLDEN.read_text(encoding="utf-8"))


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    """A copy of the golden project and its image in a scratch folder."""
    shutil.copy(GOLDEN, tmp_path / "project.json")
    shutil.copy(GOLDEN_IMAGE, tmp_path / "project_v1.png")
    return tmp_path


# --- the golden file ---------------------------------------------------------------------


def test_golden_v1_loads_with_every_field():
    loaded = load_project(GOLDEN)
    p = loaded.project
    assert loaded.warnings == []
    assert loaded.migrated_from == [1, 2]  # upgraded in memory to version 3
    assert Path(p.image.path) == GOLDEN_IMAGE.resolve()
    assert (p.image.width, p.image.height) == (640, 480)
    assert p.image.sha256 == hashlib.sha256(GOLDEN_IMAGE.read_bytes()).hexdigest()
    assert p.camera.focal_px is None and p.camera.principal_point is None
    assert p.camera.k1 == -0.05 and p.camera.mode == "3vp"
    assert p.point_sigma_px == 1.0 and p.line_weighting == "uniform" and p.line_sigma_px == 1.0
    assert {a: len(s) for a, s in p.vanishing_lines.items()} == {"X": 4, "Y": 4, "Z": 4}
    assert list(p.points) == ["A", "B", "C", "D", "H", "W", "T", "Q"]
    assert p.points["H"].on == "vertical_line" and p.points["H"].through == "A"
    assert p.points["W"].on == "vertical" and p.points["W"].through == ("A", "B")
    assert p.points["T"].through == "H" and p.points["Q"].on == "X"
    assert p.references[0].points == ("A", "B") and p.references[0].length == 2.0
    assert p.references[0].sigma == 0.002
    kinds = {m.id: (m.kind, len(m.points)) for m in p.measurements}
    assert kinds["corner"] == ("angle", 3) and kinds["wall_slope"] == ("angle", 4)
    assert kinds["floor_area"] == ("area", 4)


def test_golden_file_is_valid_against_the_schema():
    assert schema_errors(golden_doc(), 1) == []


# --- round trip, relative paths, atomic save ----------------------------------------------


def test_save_then_load_gives_the_same_project(workdir: Path):
    loaded = load_project(workdir / "project.json")
    out = workdir / "again.json"
    save_project(loaded.project, out)
    again = load_project(out)
    assert again.project == loaded.project
    assert again.warnings == []
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["image"]["path"] == "project_v1.png"
    assert doc["schema"] == "sv3dvision.project" and doc["schema_version"] == 3


def test_save_never_writes_the_image(workdir: Path):
    image = workdir / "project_v1.png"
    before = (image.read_bytes(), image.stat().st_mtime_ns)
    loaded = load_project(workdir / "project.json")
    save_project(loaded.project, workdir / "project.json")
    assert (image.read_bytes(), image.stat().st_mtime_ns) == before


def test_image_path_outside_the_new_folder_is_absolute_on_save_as(workdir: Path):
    # issue 14: relative only below the project's folder, never "../../" (normalised)
    loaded = load_project(workdir / "project.json")
    sub = workdir / "cases" / "2024"
    sub.mkdir(parents=True)
    save_project(loaded.project, sub / "case.json")
    doc = json.loads((sub / "case.json").read_text(encoding="utf-8"))
    assert doc["image"]["path"] == (workdir / "project_v1.png").resolve().as_posix()
    assert load_project(sub / "case.json").warnings == []


def test_image_path_below_the_project_folder_is_relative(workdir: Path):
    loaded = load_project(workdir / "project.json")
    sub = workdir / "photos"
    sub.mkdir()
    shutil.copy(workdir / "project_v1.png", sub / "project_v1.png")
    loaded.project.image.path = str(sub / ".." / "photos" / "project_v1.png")
    save_project(loaded.project, workdir / "case.json")
    doc = json.loads((workdir / "case.json").read_text(encoding="utf-8"))
    assert doc["image"]["path"] == "photos/project_v1.png"


def test_save_refuses_to_overwrite_the_image(workdir: Path):
    loaded = load_project(workdir / "project.json")
    with pytest.raises(ProjectError, match="over its own image"):
        save_project(loaded.project, workdir / "project_v1.png")
    assert (workdir / "project_v1.png").read_bytes() == GOLDEN_IMAGE.read_bytes()


def test_failed_save_leaves_the_old_file_and_no_temp_file(workdir: Path, monkeypatch):
    target = workdir / "project.json"
    original = target.read_bytes()
    loaded = load_project(target)
    loaded.project.point_sigma_px = 2.0

    def boom(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(ProjectError, match="No space left"):
        save_project(loaded.project, target)
    assert target.read_bytes() == original
    assert sorted(p.name for p in workdir.iterdir()) == ["project.json", "project_v1.png"]


def test_save_refuses_an_inconsistent_project(workdir: Path):
    loaded = load_project(workdir / "project.json")
    loaded.project.points["H"].through = "nobody"
    with pytest.raises(ProjectError, match='points.H.through: no point named "nobody"'):
        save_project(loaded.project, workdir / "bad.json")
    assert not (workdir / "bad.json").exists()


def test_non_finite_values_are_refused_on_save(workdir: Path):
    loaded = load_project(workdir / "project.json")
    loaded.project.points["A"].xy = (float("nan"), 1.0)
    with pytest.raises(ProjectError, match=r"points.A.xy\[0\]: must be a finite number"):
        save_project(loaded.project, workdir / "bad.json")


def test_new_project_records_hash_and_size(workdir: Path):
    project, image = new_project(workdir / "project_v1.png")
    assert project.image.sha256 == hashlib.sha256(GOLDEN_IMAGE.read_bytes()).hexdigest()
    assert (project.image.width, project.image.height) == (640, 480)
    project.points["A"] = Point(xy=(1.0, 2.0), on="floor")
    save_project(project, workdir / "new.json")
    assert load_project(workdir / "new.json").project == project


# --- the image check ---------------------------------------------------------------------


def test_changed_image_is_reported(workdir: Path):
    image = workdir / "project_v1.png"
    image.write_bytes(image.read_bytes() + b"\0")  # same pixels, different file
    loaded = load_project(workdir / "project.json")
    assert [w.code for w in loaded.warnings] == ["image_sha256_mismatch"]
    assert loaded.warnings[0].where == "image.sha256" and loaded.warnings[0].severity == "warning"
    # The recorded hash is kept: saving must not silently accept the changed image.
    save_project(loaded.project, workdir / "project.json")
    assert [w.code for w in load_project(workdir / "project.json").warnings] == [
        "image_sha256_mismatch"
    ]


def test_missing_image_is_reported_and_the_recorded_size_kept(workdir: Path):
    (workdir / "project_v1.png").unlink()
    loaded = load_project(workdir / "project.json")
    assert [w.code for w in loaded.warnings] == ["image_missing"]
    assert loaded.image is None
    assert (loaded.project.image.width, loaded.project.image.height) == (640, 480)


def test_unreadable_image_is_reported(workdir: Path):
    (workdir / "project_v1.png").write_text("not a picture")
    loaded = load_project(workdir / "project.json")
    assert [w.code for w in loaded.warnings] == ["image_unreadable"]


def test_project_without_hash_warns_and_size_is_filled_in(workdir: Path):
    doc = golden_doc()
    doc["image"] = {"path": "project_v1.png"}
    (workdir / "project.json").write_text(json.dumps(doc))
    loaded = load_project(workdir / "project.json")
    assert [w.code for w in loaded.warnings] == ["image_sha256_missing"]
    assert (loaded.project.image.width, loaded.project.image.height) == (640, 480)
    assert loaded.project.image.sha256 is None


# --- messages naming the field -----------------------------------------------------------


def _mutated(change) -> dict:
    doc = golden_doc()
    change(doc)
    return doc


def _set(path, value):
    def change(doc):
        target = doc
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value

    return change


def _delete(path):
    def change(doc):
        target = doc
        for key in path[:-1]:
            target = target[key]
        del target[path[-1]]

    return change


CASES = [
    (_set(["points", "H", "through"], "Z"), 'points.H.through: no point named "Z"'),
    (_set(["foo"], 1), 'project: unknown key "foo"'),
    (_set(["points", "A", "colour"], "red"), 'points.A: unknown key "colour"'),
    (_delete(["image"]), 'project: missing key "image"'),
    (_delete(["points", "A", "on"]), 'points.A: missing key "on"'),
    (_set(["points", "A", "xy"], ["a", 1]), 'points.A.xy[0]: expected a number, got a string "a"'),
    (_set(["points", "A", "xy"], [1, 2, 3]), "points.A.xy: expected 2 values, got 3"),
    (_set(["points", "A", "xy"], [1e7, 2]), "points.A.xy[0]: must be <= 1e+06, got 10000000.0"),
    (_set(["points", "A", "on"], "flor"), 'points.A.on: "flor" is not one of: floor, known'),
    (_set(["point_sigma_px"], 0), "point_sigma_px: must be > 0, got 0"),
    (_set(["point_sigma_px"], True), "point_sigma_px: expected a number, got true"),
    (_set(["camera", "mode"], "4vp"), 'camera.mode: "4vp" is not one of: auto, 3vp, 2vp'),
    (_set(["line_weighting"], "heavy"), 'line_weighting: "heavy" is not one of: uniform, length'),
    (_set(["vanishing_lines", "W"], []), 'vanishing_lines: unknown key "W"'),
    (
        _set(["vanishing_lines", "X", 0], [1, 2, 3]),
        "vanishing_lines.X[0]: expected 4 values, got 3",
    ),
    (
        _set(["vanishing_lines", "X", 0], [5, 5, 5, 5]),
        "vanishing_lines.X[0]: the two endpoints are the same",
    ),
    (
        _set(["image", "sha256"], "abc"),
        'image.sha256: "abc": must be 64 lower-case hexadecimal digits',
    ),
    (
        _set(["schema_version"], 4),
        "schema_version: this file is version 4, newer than this program",
    ),
    (_set(["schema_version"], "1"), "schema_version: expected a whole number"),
    (_set(["schema"], "other.format"), 'schema: expected "sv3dvision.project"'),
    (_set(["points", "A", "through"], "B"), 'points.A.through: not allowed with "on": "floor"'),
    (
        _set(["points", "H", "through"], ["A", "B"]),
        'points.H.through: "on": "vertical_line" needs "through": the name of one point',
    ),
    (
        _set(["points", "W", "through"], "A"),
        'points.W.through: "on": "vertical" needs "through": a list of two point names',
    ),
    (_set(["points", "W", "through"], ["A", "A"]), "points.W.through: the two points must differ"),
    (
        _set(["points", "H", "through"], "H"),
        "points.H.through: a point cannot be constrained through itself",
    ),
    (
        _set(["points", "A", "on"], "known"),
        'points.A.xyz: missing: "on": "known" needs the world position',
    ),
    (
        _set(["points", "A", "xyz"], [0, 0, 0]),
        'points.A.xyz: only allowed with "on": "known", not "floor"',
    ),
    (
        _set(["points", "bad name"], {"xy": [1, 2], "on": "floor"}),
        'points: "bad name": a point name is 1 to 64 characters',
    ),
    (
        _set(["references", 0, "points"], ["A", "Nobody"]),
        'references[0].points: no point named "Nobody"',
    ),
    (
        _set(["references", 0, "points"], ["A", "A"]),
        "references[0].points: the two points must differ",
    ),
    (_set(["references", 0, "length"], -1), "references[0].length: must be > 0, got -1"),
    (
        _set(["measurements", 0, "points"], ["A", "Nobody"]),
        'measurements[0].points: no point named "Nobody"',
    ),
    (
        _set(["measurements", 3, "points"], ["A", "B"]),
        'measurements[3].points: "angle" takes 3 points (P, Q, R: angle at Q) or 4',
    ),
    (
        _set(["measurements", 2, "points"], ["A", "B"]),
        'measurements[2].points: "area" takes 3 or more points',
    ),
    (
        _set(["measurements", 1, "points"], ["A", "B", "C"]),
        'measurements[1].points: "distance" takes 2 points, got 3',
    ),
    (
        _set(["measurements", 1, "id"], "pole"),
        'measurements[1].id: "pole" is already used by measurements[0]',
    ),
    (
        _set(["measurements", 0, "kind"], "volume"),
        'measurements[0].kind: "volume" is not one of: distance, height, area, angle',
    ),
    (_set(["measurements"], {}), "measurements: expected a list, got an object"),
]


@pytest.mark.parametrize("change, message", CASES, ids=[c[1][:40] for c in CASES])
def test_bad_field_gives_a_one_line_message_naming_it(change, message, tmp_path):
    with pytest.raises(ProjectError) as info:
        project_from_document(_mutated(change), tmp_path)
    text = str(info.value)
    assert text.startswith(message), text
    assert "\n" not in text


def test_constraint_cycle_is_named():
    def change(doc):
        doc["points"]["A"] = {"xy": [1, 2], "on": "vertical_line", "through": "T"}

    with pytest.raises(ProjectError, match=r"points.A.through: constraint cycle A -> T -> H -> A"):
        project_from_document(_mutated(change), Path("."))


def test_long_constraint_chain_is_not_a_recursion_problem():
    doc = golden_doc()
    # 1,990 points: longer than the recursion limit (1,000), within MAX_POINTS (2,000)
    for i in range(1990):
        doc["points"][f"P{i}"] = {
            "xy": [1, 2],
            "on": "horizontal",
            "through": f"P{i - 1}" if i else "H",
        }
    project, _ = project_from_document(doc, Path("."))
    assert len(project.points) == 1998
    doc["points"]["H"]["through"] = "P1989"  # closes a 1992-long cycle
    with pytest.raises(ProjectError, match="constraint cycle"):
        project_from_document(doc, Path("."))


def test_all_errors_are_kept_and_the_count_shown():
    def change(doc):
        doc["points"]["H"]["through"] = "Z1"
        doc["references"][0]["points"] = ["A", "Z2"]

    with pytest.raises(ProjectError) as info:
        project_from_document(_mutated(change), Path("."))
    assert info.value.errors == [
        'points.H.through: no point named "Z1"',
        'references[0].points: no point named "Z2"',
    ]
    assert str(info.value).endswith("(and 1 more problem)")


@pytest.mark.parametrize(
    "text, message",
    [
        (
            '{"schema": "sv3dvision.project", "schema_version": 1, "point_sigma_px": NaN}',
            "NaN is not allowed",
        ),
        (
            '{"schema": "sv3dvision.project", "schema_version": 1, "point_sigma_px": Infinity}',
            "Infinity is not allowed",
        ),
        (
            '{"schema": "sv3dvision.project", "schema_version": 1, "point_sigma_px": 1e400}',
            "number 1e400 is too large",
        ),
        ('{"schema_version": 1' + ', "x": ' + "9" * 40 + "}", "too large"),
        ('{"schema": "a", "schema": "b"}', 'duplicate key "schema"'),
        ('{"schema": ', "not valid JSON: Expecting value (line 1, column 12)"),
        ("", "not valid JSON"),
        ("[" * 100000 + "]" * 100000, "nested too deeply"),
        ("[1, 2]", "project: expected a JSON object at the top level"),
    ],
)
def test_bad_json_text(text, message):
    with pytest.raises(ProjectError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_project_text(text, Path("."))


def test_file_level_errors_name_the_file(tmp_path: Path):
    with pytest.raises(ProjectError, match=r"nothing\.json: file not found"):
        load_project(tmp_path / "nothing.json")
    (tmp_path / "latin1.json").write_bytes(b'{"a": "\xe9"}')
    with pytest.raises(ProjectError, match="not UTF-8"):
        load_project(tmp_path / "latin1.json")
    with pytest.raises(ProjectError, match="is a folder"):
        load_project(tmp_path)
    bad = tmp_path / "bad.json"
    doc = golden_doc()
    doc["points"]["H"]["through"] = "Z"
    bad.write_text(json.dumps(doc))
    with pytest.raises(ProjectError) as info:
        load_project(bad)
    assert str(info.value) == f'{bad}: points.H.through: no point named "Z"'


def test_utf8_bom_is_accepted(workdir: Path):
    path = workdir / "project.json"
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    assert load_project(path).warnings == []


# --- migrations --------------------------------------------------------------------------


def test_migration_chain_runs_each_step_in_order_and_leaves_the_input_alone():
    calls = []

    def v1_to_v2(doc):
        calls.append(1)
        return {**doc, "schema_version": 2, "added_in_2": True}

    def v2_to_v3(doc):
        calls.append(2)
        value = doc.pop("added_in_2")
        return {**doc, "schema_version": 3, "renamed": value}

    original = golden_doc()
    frozen = copy.deepcopy(original)
    doc, passed = migrate(original, current=3, registry={1: v1_to_v2, 2: v2_to_v3})
    assert calls == [1, 2] and passed == [1, 2]
    assert doc["schema_version"] == 3 and doc["renamed"] is True and "added_in_2" not in doc
    assert original == frozen


def test_missing_migration_step_is_an_error():
    with pytest.raises(MigrationError, match="no upgrade from version 1 to 2"):
        migrate(golden_doc(), current=2, registry={})


def test_migration_registry_is_consistent():
    # Every version below the current one has an upgrade, none above.
    assert set(migrations.MIGRATIONS) == set(range(1, migrations.CURRENT_VERSION))


def test_version_zero_is_refused():
    doc = golden_doc()
    doc["schema_version"] = 0
    with pytest.raises(ProjectError, match="schema_version: 0 is not a valid version"):
        project_from_document(doc, Path("."))


# --- fuzzing -----------------------------------------------------------------------------

JSON_VALUES = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(10**20), 10**20)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=8),
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=5), children, max_size=4)
    ),
    max_leaves=12,
)


def _paths(doc, prefix=()):
    yield prefix
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, prefix + (i,))


GOLDEN_PATHS = [p for p in _paths(golden_doc()) if p]


def _load_or_project_error(text: str) -> None:
    try:
        parse_project_text(text, Path("."))
    except ProjectError as err:
        assert str(err) and "\n" not in str(err)


@settings(
    max_examples=300, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow]
)
@given(
    changes=st.lists(
        st.tuples(st.sampled_from(GOLDEN_PATHS), JSON_VALUES, st.booleans()), min_size=1, max_size=4
    )
)
def test_fuzz_fields_of_the_golden_file(changes):
    doc = golden_doc()
    for path, value, delete in changes:
        target = doc
        try:
            for key in path[:-1]:
                target = target[key]
            if delete:
                del target[path[-1]]
            else:
                target[path[-1]] = value
        except (KeyError, IndexError, TypeError):
            pass  # an earlier change removed or replaced the container
    _load_or_project_error(json.dumps(doc, allow_nan=True))


def test_fuzz_regressions():
    # Found by the fuzzer: an empty line list; a key with a line break in it.
    for path, value in ((("vanishing_lines", "Z"), []), (("measurements", 4), {"\n": None})):
        doc = golden_doc()
        doc[path[0]][path[1]] = value
        _load_or_project_error(json.dumps(doc))


@settings(max_examples=200, deadline=None, database=None)
@given(st.text(max_size=200) | st.binary(max_size=200).map(lambda b: b.decode("latin-1")))
def test_fuzz_arbitrary_text(text):
    _load_or_project_error(text)


@settings(max_examples=100, deadline=None, database=None)
@given(st.dictionaries(st.sampled_from(sorted(golden_doc()) + ["x"]), JSON_VALUES, max_size=6))
def test_fuzz_top_level_documents(doc):
    doc = {"schema": "sv3dvision.project", "schema_version": 1, **doc}
    _load_or_project_error(json.dumps(doc, allow_nan=True))


def test_document_round_trip_is_stable():
    project, _ = project_from_document(golden_doc(), DATA)
    doc1 = document_from_project(project, GOLDEN)
    project2, _ = project_from_document(json.loads(json.dumps(doc1)), DATA)
    assert project2 == project
    assert document_from_project(project2, GOLDEN) == doc1


def test_the_documented_example_is_a_valid_project():
    from sv3dvision.resources import resource_path

    text = resource_path("docs", "project-file.md").read_text(encoding="utf-8")
    block = text.split("```json", 1)[1].split("```", 1)[0]
    doc = json.loads(block)
    doc["image"]["sha256"] = None  # the page abbreviates it
    project, _ = project_from_document(doc, Path("."))
    assert set(project.points) == {"A", "B", "H", "W", "T", "Q", "K1"}
    assert project.points["K1"].xyz == (3.2, -0.45, 0.0)


def test_atomic_write_keeps_the_permissions_of_the_replaced_file(tmp_path: Path):
    from sv3dvision.io.atomic import atomic_write_text

    target = tmp_path / "p.json"
    target.write_text("old")
    os.chmod(target, 0o640)
    atomic_write_text(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
    assert [p.name for p in tmp_path.iterdir()] == ["p.json"]


def test_empty_line_list_is_valid_and_kept():
    doc = golden_doc()
    doc["vanishing_lines"]["Z"] = []
    project, _ = project_from_document(doc, DATA)
    assert project.vanishing_lines["Z"] == []
