"""The undo stack: do/undo/redo, labels, clean state, merged drags, refused edits."""

from __future__ import annotations

import pytest

from sv3dvision.model import commands as cmd
from sv3dvision.model.commands import CommandStack, ModelError
from sv3dvision.model.project import ImageRef, Measurement, Point, Project, Reference


def make_project() -> Project:
    p = Project(image=ImageRef(path="/photos/room.jpg", sha256="0" * 64, width=640, height=480))
    p.points["A"] = Point(xy=(100.0, 400.0), on="floor")
    p.points["B"] = Point(xy=(300.0, 420.0), on="floor")
    p.points["H"] = Point(xy=(105.0, 150.0), on="vertical_line", through="A")
    p.references.append(Reference(points=("A", "B"), length=2.0, sigma=0.01))
    p.measurements.append(Measurement(id="pole", kind="height", points=("A", "H")))
    return p


def test_do_undo_redo_with_labels():
    p, stack = make_project(), CommandStack()
    original = p.copy()
    stack.push(cmd.add_point("C", Point(xy=(400.0, 300.0), on="floor")), p)
    stack.push(cmd.move_point("A", (110.0, 405.0)), p)
    assert "C" in p.points and p.points["A"].xy == (110.0, 405.0)
    assert stack.undo_label() == "Move point A" and not stack.can_redo()
    assert stack.undo(p) == "Move point A"
    assert p.points["A"].xy == (100.0, 400.0)
    assert stack.redo_label() == "Move point A"
    assert stack.undo(p) == "Add point C"
    assert p == original
    assert stack.undo(p) is None  # nothing left
    assert stack.redo(p) == "Add point C" and stack.redo(p) == "Move point A"
    assert stack.redo(p) is None
    assert p.points["A"].xy == (110.0, 405.0) and "C" in p.points


def test_push_after_undo_discards_the_redo_history():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.move_point("A", (1.0, 1.0)), p)
    stack.seal()
    stack.push(cmd.move_point("B", (2.0, 2.0)), p)
    stack.undo(p)
    stack.push(cmd.set_settings(point_sigma_px=2.0), p)
    assert len(stack) == 2 and not stack.can_redo()
    assert p.points["B"].xy == (300.0, 420.0)


def test_consecutive_drags_merge_into_one_step():
    p, stack = make_project(), CommandStack()
    for x in range(100, 150, 5):
        stack.push(cmd.move_point("A", (float(x), 400.0)), p)
    assert len(stack) == 1 and p.points["A"].xy == (145.0, 400.0)
    stack.undo(p)
    assert p.points["A"].xy == (100.0, 400.0)
    stack.redo(p)
    assert p.points["A"].xy == (145.0, 400.0)


def test_drags_of_different_things_or_separate_gestures_do_not_merge():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.move_point("A", (1.0, 1.0)), p)
    stack.push(cmd.move_point("B", (2.0, 2.0)), p)  # another point
    stack.push(cmd.move_point("B", (3.0, 3.0)), p)  # merges with the previous B move
    stack.seal()  # mouse released
    stack.push(cmd.move_point("B", (4.0, 4.0)), p)  # a new drag
    assert len(stack) == 3
    stack.undo(p)
    assert p.points["B"].xy == (3.0, 3.0)
    stack.push(cmd.move_point("B", (5.0, 5.0), gesture=1), p)
    stack.push(cmd.move_point("B", (6.0, 6.0), gesture=2), p)
    assert len(stack) == 4


def test_clean_state_follows_save_undo_and_redo():
    p, stack = make_project(), CommandStack()
    assert stack.is_clean()
    stack.push(cmd.move_point("A", (1.0, 1.0)), p)
    assert not stack.is_clean()
    stack.set_clean()
    assert stack.is_clean()
    stack.undo(p)
    assert not stack.is_clean()
    stack.redo(p)
    assert stack.is_clean()


def test_drag_after_save_is_not_merged_into_the_saved_state():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.move_point("A", (1.0, 1.0)), p)
    stack.set_clean()
    stack.push(cmd.move_point("A", (2.0, 2.0)), p)
    assert not stack.is_clean() and len(stack) == 2
    stack.undo(p)
    assert stack.is_clean() and p.points["A"].xy == (1.0, 1.0)


def test_saved_state_in_discarded_history_is_never_clean_again():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.move_point("A", (1.0, 1.0)), p)
    stack.set_clean()
    stack.undo(p)
    stack.push(cmd.move_point("B", (2.0, 2.0)), p)
    assert not stack.is_clean()
    stack.undo(p)
    assert not stack.is_clean()  # the original state was never saved


def test_refused_edit_changes_nothing():
    p, stack = make_project(), CommandStack()
    before = p.copy()
    with pytest.raises(ModelError, match='points.H.through: no point named "Z"'):
        stack.push(cmd.set_point("H", Point(xy=(1.0, 1.0), on="vertical_line", through="Z")), p)
    with pytest.raises(ModelError, match="constraint cycle"):
        stack.push(cmd.set_point("A", Point(xy=(1.0, 1.0), on="horizontal", through="H")), p)
    with pytest.raises(ModelError, match=r'measurements\[1\].points: "angle" takes 3 points'):
        stack.push(cmd.add_measurement(Measurement(id="x", kind="angle", points=("A", "B"))), p)
    with pytest.raises(ModelError, match="finite"):
        stack.push(cmd.move_point("A", (float("nan"), 1.0)), p)
    with pytest.raises(ModelError, match='a point named "A" already exists'):
        stack.push(cmd.add_point("A", Point(xy=(1.0, 1.0))), p)
    assert p == before and len(stack) == 0 and stack.is_clean()


def test_remove_point_in_use_is_refused_and_names_the_users():
    p, stack = make_project(), CommandStack()
    with pytest.raises(ModelError) as info:
        stack.push(cmd.remove_point("A"), p)
    assert (
        str(info.value)
        == "points.A: still used by points.H.through, references[0], measurements[0]"
    )
    stack.push(cmd.remove_measurement("pole"), p)
    stack.push(cmd.remove_point("H"), p)
    assert "H" not in p.points
    stack.undo(p)
    stack.undo(p)
    assert p == make_project()


def test_rename_updates_every_reference_and_undoes_exactly():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.rename_point("A", "Foot"), p)
    assert list(p.points) == ["Foot", "B", "H"]
    assert p.points["H"].through == "Foot"
    assert p.references[0].points == ("Foot", "B")
    assert p.measurements[0].points == ("Foot", "H")
    stack.undo(p)
    assert p == make_project()


def test_lines_add_move_merge_remove():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.add_line("X", (0, 0, 10, 1)), p)
    stack.push(cmd.add_line("X", (0, 5, 10, 6)), p)
    stack.push(cmd.move_line("X", 1, (0, 5, 11, 6)), p)
    stack.push(cmd.move_line("X", 1, (0, 5, 12, 6)), p)
    assert len(stack) == 3 and p.vanishing_lines["X"][1] == (0.0, 5.0, 12.0, 6.0)
    with pytest.raises(ModelError, match=r"vanishing_lines.X\[7\]: no such line"):
        stack.push(cmd.remove_line("X", 7), p)
    with pytest.raises(ModelError, match='unknown axis "W"'):
        stack.push(cmd.add_line("W", (0, 0, 1, 1)), p)
    stack.push(cmd.set_lines("Y", None), p)
    assert "Y" not in p.vanishing_lines
    stack.push(cmd.set_lines("Z", [(1, 1, 1, 9)], label="Extract Z lines"), p)
    assert stack.undo_label() == "Extract Z lines"
    for _ in range(5):
        stack.undo(p)
    assert p == make_project()


def test_camera_and_settings_edits_are_validated():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.set_camera(focal_px=1200.0, mode="2vp"), p)
    assert p.camera.focal_px == 1200.0 and p.camera.mode == "2vp"
    with pytest.raises(ModelError, match="camera.focal_px: must be > 0"):
        stack.push(cmd.set_camera(focal_px=-3.0), p)
    with pytest.raises(ModelError, match="camera.mode"):
        stack.push(cmd.set_camera(mode="4vp"), p)
    with pytest.raises(ModelError, match="camera"):
        stack.push(cmd.set_camera(focus=1.0), p)
    with pytest.raises(ModelError, match="point_sigma_px: must be > 0"):
        stack.push(cmd.set_settings(point_sigma_px=0.0), p)
    assert len(stack) == 1


def test_reference_and_measurement_edits():
    p, stack = make_project(), CommandStack()
    stack.push(cmd.set_reference(0, Reference(points=("A", "B"), length=2.5, sigma=0.0)), p)
    stack.push(cmd.add_reference(Reference(points=("A", "H"), length=1.8)), p)
    stack.push(
        cmd.set_measurement("pole", Measurement(id="pole", kind="distance", points=("A", "H"))), p
    )
    with pytest.raises(ModelError, match='no measurement "nope"'):
        stack.push(cmd.remove_measurement("nope"), p)
    with pytest.raises(ModelError, match=r"references\[5\]: no such reference"):
        stack.push(cmd.remove_reference(5), p)
    stack.push(cmd.remove_reference(1), p)
    assert [r.length for r in p.references] == [2.5]
    for _ in range(4):
        stack.undo(p)
    assert p == make_project()


def test_max_depth_drops_the_oldest_and_keeps_clean_consistent():
    p, stack = make_project(), CommandStack(max_depth=3)
    for i in range(5):
        stack.push(cmd.move_point("A", (float(i), 0.0), gesture=i), p)
    assert len(stack) == 3 and stack.index == 3
    assert not stack.is_clean()
    while stack.undo(p):
        pass
    assert p.points["A"].xy == (1.0, 0.0)  # the two oldest steps are gone
    assert not stack.is_clean()  # the loaded state can no longer be reached
