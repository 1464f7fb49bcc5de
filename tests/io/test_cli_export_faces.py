"""`sv3dvision export` writes the project's own faces when the file records any, else the
proposals."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np
import trimesh

from sv3dvision.cli import export

SAMPLES = Path(__file__).resolve().parents[2] / "resources" / "samples"
DOOR = ["door_open_BL", "door_open_BR", "door_open_TR", "door_open_TL"]


def _run(*argv):
    p = argparse.ArgumentParser()
    export.add_arguments(p)
    return export.run(p.parse_args([str(a) for a in argv]))


def _sample_with(tmp_path: Path, faces) -> Path:
    doc = json.loads((SAMPLES / "room.project.json").read_text(encoding="utf-8"))
    if faces is not None:
        doc["faces"] = faces
    shutil.copy(SAMPLES / "room.jpg", tmp_path / "room.jpg")
    path = tmp_path / "room.project.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def _obj_objects(path: Path) -> list[str]:
    return [line[2:].strip() for line in path.read_text().splitlines() if line.startswith("o ")]


def test_one_explicit_face_is_the_only_face_exported(tmp_path):
    project = _sample_with(tmp_path, [{"id": "door", "points": DOOR}])
    assert _run(project, tmp_path / "scene.obj", "--px-per-m", "40") == 0
    faces = [o for o in _obj_objects(tmp_path / "scene.obj") if not o.startswith(("point", "line"))]
    assert faces == ["door"]
    assert _run(project, tmp_path / "scene.glb", "--px-per-m", "40") == 0
    scene = trimesh.load(tmp_path / "scene.glb", force="scene")
    meshes = {name: g for name, g in scene.geometry.items() if isinstance(g, trimesh.Trimesh)}
    assert len(meshes) == 1 and "door" in next(iter(meshes))
    (mesh,) = meshes.values()
    assert len(mesh.vertices) == 4 and len(mesh.faces) == 2  # the door quad, two triangles


def test_without_faces_the_proposals_are_exported(tmp_path):
    project = _sample_with(tmp_path, None)
    assert _run(project, tmp_path / "scene.obj", "--px-per-m", "40") == 0
    faces = [o for o in _obj_objects(tmp_path / "scene.obj") if not o.startswith(("point", "line"))]
    assert "floor" in faces and len(faces) > 1


def test_an_untextured_face_keeps_its_colour(tmp_path):
    project = _sample_with(
        tmp_path,
        [
            {
                "id": "door",
                "points": DOOR,
                "texture": False,
                "color": [0.1, 0.2, 0.9],
                "transparency": 0.5,
            }
        ],
    )
    assert _run(project, tmp_path / "scene.obj", "--px-per-m", "40") == 0
    mtl = (tmp_path / "scene.mtl").read_text()
    kd = [np.array(line.split()[1:], float) for line in mtl.splitlines() if line.startswith("Kd")]
    assert len(kd) == 1 and np.allclose(kd[0], [0.1, 0.2, 0.9], atol=1e-4)
    assert not list(tmp_path.glob("scene_*.png"))  # no texture written for it


def test_a_recorded_floor_proposal_is_exported_beside_a_face_of_points(tmp_path):
    # recording a face used to drop the floor and walls (outlines, not polygons of points):
    # a recorded proposal keeps them, rebuilt from the solution
    project = _sample_with(
        tmp_path, [{"id": "door", "points": DOOR}, {"id": "floor", "proposal": True}]
    )
    assert _run(project, tmp_path / "scene.obj", "--px-per-m", "40") == 0
    faces = [o for o in _obj_objects(tmp_path / "scene.obj") if not o.startswith(("point", "line"))]
    assert sorted(faces) == ["door", "floor"]


def test_a_wall_proposal_follows_its_plane_when_the_offset_moved(tmp_path):
    from sv3dvision.core.faces import Face
    from sv3dvision.io.export_scene import matching_proposal

    props = [
        Face("floor", "floor"),
        Face("wall_X=+3.012", "wall_X"),
        Face("wall_X=-1.500", "wall_X"),
        Face("wall_Y=+4.000", "wall_Y"),
    ]
    assert matching_proposal("wall_X=+3.000", props).id == "wall_X=+3.012"
    assert matching_proposal("wall_X=-1.400", props).id == "wall_X=-1.500"
    assert matching_proposal("wall_X=+3.000", props, taken={"wall_X=+3.012"}).id == "wall_X=-1.500"
    assert matching_proposal("floor", props).id == "floor"
    assert (
        matching_proposal("wall_Z=+1.000", props) is None
        and matching_proposal("table", props) is None
    )


def test_a_recorded_proposal_that_is_gone_is_skipped_with_a_warning(tmp_path):
    from sv3dvision.io.export_scene import build_export_scene
    from sv3dvision.io.project import load_project
    from sv3dvision.model.controller import Controller

    project = _sample_with(
        tmp_path, [{"id": "door", "points": DOOR}, {"id": "ceiling", "proposal": True}]
    )
    p = load_project(project).project
    c = Controller(p)
    sol = c.solve()
    scene = build_export_scene(p, sol, None, level="wireframe")
    assert [f.id for f in scene.faces] == ["door"]
    assert [pr.code for pr in scene.problems] == ["face_not_proposed"]
    assert "ceiling" in scene.problems[0].message
