"""The project file's optional "faces": round trip, validation messages, undoable edits, and
the golden version 1 file untouched by the new field."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from sv3dvision.io.migrations import CURRENT_VERSION
from sv3dvision.io.project import ProjectError, document_from_project, load_project, save_project
from sv3dvision.io.schema import schema_errors
from sv3dvision.model import commands as cmd
from sv3dvision.model.commands import CommandStack, ModelError
from sv3dvision.model.project import FaceSpec
from sv3dvision.model.validate import check_project

DATA = Path(__file__).parent / "data"
GOLDEN = DATA / "project_v1.json"


@pytest.fixture
def workdir(tmp_path: Path) -> Path:
    shutil.copy(GOLDEN, tmp_path / "project.json")
    shutil.copy(DATA / "project_v1.png", tmp_path / "project_v1.png")
    return tmp_path


def _with_faces(workdir: Path, faces: list) -> Path:
    doc = json.loads((workdir / "project.json").read_text(encoding="utf-8"))
    doc["faces"] = faces
    path = workdir / "faces.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def test_golden_file_has_no_faces_and_saves_without_the_key(workdir: Path):
    loaded = load_project(workdir / "project.json")
    assert loaded.project.faces == []
    save_project(loaded.project, workdir / "again.json")
    doc = json.loads((workdir / "again.json").read_text(encoding="utf-8"))
    assert "faces" not in doc
    golden = json.loads(GOLDEN.read_text(encoding="utf-8"))
    doc.pop("generator"), golden.pop("generator", None)
    golden["schema_version"] = CURRENT_VERSION  # version 2 only added optional keys
    assert doc == golden  # the re-saved golden file is the golden file


def test_faces_round_trip_with_defaults_and_options(workdir: Path):
    faces = [
        {"id": "floor", "points": ["A", "B", "C", "D"]},
        {
            "id": "panel",
            "points": ["A", "B", "W"],
            "texture": False,
            "color": [0.2, 0.4, 0.6],
            "transparency": 0.25,
        },
    ]
    loaded = load_project(_with_faces(workdir, faces))
    p = loaded.project
    assert p.faces == [
        FaceSpec("floor", ("A", "B", "C", "D")),
        FaceSpec("panel", ("A", "B", "W"), texture=False, color=(0.2, 0.4, 0.6), transparency=0.25),
    ]
    save_project(p, workdir / "again.json")
    doc = json.loads((workdir / "again.json").read_text(encoding="utf-8"))
    assert doc["faces"] == faces  # defaults are not written out
    assert load_project(workdir / "again.json").project == p
    assert schema_errors(doc, CURRENT_VERSION) == []


@pytest.mark.parametrize(
    "face, message",
    [
        ({"id": "f", "points": ["A", "B", "Nope"]}, 'faces[0].points: no point named "Nope"'),
        ({"id": "f", "points": ["A", "B"]}, "faces[0].points"),
        (
            {"id": "f", "points": ["A", "B", "A"]},
            "faces[0].points: a polygon cannot visit the same point twice",
        ),
        ({"id": "f", "points": ["A", "B", "C"], "color": [0, 2, 0]}, "faces[0].color[1]"),
        ({"id": "f", "points": ["A", "B", "C"], "transparency": -1}, "faces[0].transparency"),
        ({"points": ["A", "B", "C"]}, "faces[0]"),
        ({"id": "floor"}, "faces[0]: a face takes either 3 or more point names, or"),
        (
            {"id": "floor", "proposal": True, "points": ["A", "B", "C"]},
            "faces[0]: a face takes either",
        ),
        ({"id": "floor", "proposal": False}, "faces[0]"),
    ],
)
def test_bad_faces_are_refused_naming_the_field(workdir: Path, face, message):
    with pytest.raises(ProjectError) as err:
        load_project(_with_faces(workdir, [face]))
    assert message in str(err.value)
    assert "\n" not in str(err.value)


def test_a_recorded_proposal_round_trips_without_points(workdir: Path):
    faces = [
        {"id": "floor", "proposal": True},
        {"id": "wall_X=+3.000", "proposal": True, "texture": False},
        {"id": "panel", "points": ["A", "B", "W"]},
    ]
    p = load_project(_with_faces(workdir, faces)).project
    assert p.faces[0] == FaceSpec("floor", (), proposal=True)
    assert p.faces[1] == FaceSpec("wall_X=+3.000", (), texture=False, proposal=True)
    assert check_project(p) == []
    save_project(p, workdir / "again.json")
    doc = json.loads((workdir / "again.json").read_text(encoding="utf-8"))
    assert doc["faces"] == faces and schema_errors(doc, CURRENT_VERSION) == []
    # the model refuses a proposal that also lists points (the file cannot say it)
    p.faces[0] = FaceSpec("floor", ("A", "B", "C"), proposal=True)
    assert [f.field for f in check_project(p)] == ["faces[0].points"]


def test_duplicate_face_ids_are_refused(workdir: Path):
    faces = [{"id": "f", "points": ["A", "B", "C"]}, {"id": "f", "points": ["A", "B", "D"]}]
    with pytest.raises(ProjectError, match=r'faces\[1\]\.id: "f" is already used by faces\[0\]'):
        load_project(_with_faces(workdir, faces))


def test_model_check_names_short_faces():
    p = load_project(GOLDEN).project
    p.faces = [FaceSpec("f", ("A", "B"))]
    assert [str(f) for f in check_project(p)] == [
        "faces[0].points: a face takes 3 or more points (a polygon in order), got 2"
    ]


def test_face_edits_are_undoable_and_guarded():
    p = load_project(GOLDEN).project
    stack = CommandStack()
    stack.push(cmd.add_face(FaceSpec("floor", ("A", "B", "C", "D"))), p)
    assert [f.id for f in p.faces] == ["floor"]
    with pytest.raises(ModelError, match="already used"):
        stack.push(cmd.add_face(FaceSpec("floor", ("A", "B", "C"))), p)
    with pytest.raises(ModelError, match="no point named"):
        stack.push(cmd.add_face(FaceSpec("x", ("A", "B", "Zz"))), p)
    assert len(p.faces) == 1  # refused edits leave the project as it was
    # a point a face uses cannot be removed; a rename follows into the face
    assert "faces[0]" in p.dependents("C")
    stack.push(cmd.rename_point("C", "C2"), p)
    assert p.faces[0].points == ("A", "B", "C2", "D")
    stack.undo(p)
    stack.push(
        cmd.confirm_faces([FaceSpec("a", ("A", "B", "C")), FaceSpec("b", ("B", "C", "D"))]), p
    )
    assert [f.id for f in p.faces] == ["a", "b"]
    stack.push(cmd.remove_face("a"), p)
    assert [f.id for f in p.faces] == ["b"]
    stack.undo(p)
    stack.undo(p)
    assert [f.id for f in p.faces] == ["floor"]
    stack.undo(p)
    assert p.faces == []
    stack.redo(p)
    assert [f.id for f in p.faces] == ["floor"]
    with pytest.raises(ModelError, match='no face "nope"'):
        stack.push(cmd.remove_face("nope"), p)


def test_document_omits_faces_when_empty(workdir: Path):
    p = load_project(workdir / "project.json").project
    assert "faces" not in document_from_project(p, workdir / "x.json")
    p.faces = [FaceSpec("f", ("A", "B", "C"))]
    assert document_from_project(p, workdir / "x.json")["faces"] == [
        {"id": "f", "points": ["A", "B", "C"]}
    ]


def test_extracted_axes_round_trip_and_are_checked(workdir: Path):
    doc = json.loads((workdir / "project.json").read_text(encoding="utf-8"))
    doc["extracted_axes"] = ["X", "Z"]
    path = workdir / "ext.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    p = load_project(path).project
    assert p.extracted_axes == ["X", "Z"]
    save_project(p, workdir / "again.json")
    assert json.loads((workdir / "again.json").read_text(encoding="utf-8"))["extracted_axes"] == [
        "X",
        "Z",
    ]
    doc["extracted_axes"] = ["X", "W"]
    path.write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(ProjectError) as err:
        load_project(path)
    assert "extracted_axes[1]" in str(err.value)
