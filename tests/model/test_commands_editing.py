"""Deleting a point with what uses it, renaming a face, changing a constraint, deleting
several measurements: each one undo step (issue 14, item 2)."""

from __future__ import annotations

import pytest

from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.commands import ModelError, removal_of
from sv3dvision.model.controller import Controller
from sv3dvision.model.project import FaceSpec
from sv3dvision.resources import resource_path

SAMPLE = resource_path("samples", "room.project.json")


@pytest.fixture
def controller():
    project = load_project(SAMPLE, with_image=False).project
    project.image.width, project.image.height = 1920, 1080
    return Controller(project, auto_solve=False)


def test_removal_of_a_floor_point_lists_what_is_built_on_it(controller):
    plan = removal_of(controller.project, "door_open_BL")
    assert plan.points == ("door_open_BL", "door_open_TL", "door_open_TR")
    assert plan.measurements == ("door_height", "door_area")
    assert plan.references == (0,)
    assert plan.faces == ()
    assert plan.others == 5


def test_delete_point_with_dependents_is_one_undo_step(controller):
    before = controller.project.copy()
    controller.project.faces.append(
        FaceSpec("door", ("door_open_BL", "door_open_BR", "door_open_TR", "door_open_TL"))
    )
    before = controller.project.copy()
    controller.apply(commands.remove_point_with_dependents("door_open_BL"))
    p = controller.project
    assert "door_open_BL" not in p.points and "door_open_TR" not in p.points
    assert "door_open_BR" in p.points
    assert [m.id for m in p.measurements if m.id.startswith("door")] == []
    assert p.references == [] and p.faces == []
    controller.undo()
    assert controller.project == before


def test_delete_a_point_nothing_uses(controller):
    controller.apply(commands.remove_point_with_dependents("table_top_3"))
    assert "table_top_3" not in controller.project.points
    assert [m.id for m in controller.project.measurements] == [
        "door_height",
        "door_area",
        "rug_diagonals_angle",
        "rug_length",
        "person_height",
        "cabinet_front_area",
    ]


def test_set_constraint_keeps_the_pixel_and_is_undoable(controller):
    xy = controller.project.points["rug_3"].xy
    controller.apply(commands.set_constraint("rug_3", "horizontal", "table_top_0"))
    p = controller.project.points["rug_3"]
    assert (p.on, p.through, p.xy) == ("horizontal", "table_top_0", xy)
    assert controller.stack.undo_label() == "Change the constraint of point rug_3"
    with pytest.raises(ModelError):  # a cycle
        controller.apply(commands.set_constraint("table_top_0", "horizontal", "table_top_1"))
    controller.undo()
    assert controller.project.points["rug_3"].on == "floor"


def test_remove_measurements_and_rename_face(controller):
    controller.apply(commands.remove_measurements(["door_height", "rug_length"]))
    ids = [m.id for m in controller.project.measurements]
    assert "door_height" not in ids and "rug_length" not in ids
    controller.undo()
    assert len(controller.project.measurements) == 7
    controller.apply(commands.add_face(FaceSpec("f1", ("rug_0", "rug_2", "rug_1", "rug_3"))))
    controller.apply(commands.rename_face("f1", "rug"))
    assert [f.id for f in controller.project.faces] == ["rug"]
    with pytest.raises(ModelError):
        controller.apply(commands.rename_face("rug", " "))
    controller.undo()
    assert [f.id for f in controller.project.faces] == ["f1"]
