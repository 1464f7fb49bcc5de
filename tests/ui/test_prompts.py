"""ui.prompts: every question the GUI asks goes through one Prompts; the Qt one and the
scripted one answer the same questions, and nothing else in the window, the measuring
tools or the session guard opens a dialog of its own."""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest

from sv3dvision.ui import prompts
from sv3dvision.ui.prompts import DECLINED, Prompts, QtPrompts, ScriptedPrompts

UI = Path(prompts.__file__).parent


def _questions(cls) -> set[str]:
    return {n for n, f in inspect.getmembers(cls, inspect.isfunction) if not n.startswith("_")}


def test_both_prompts_answer_every_question_of_the_protocol():
    asked = _questions(Prompts)
    assert asked == set(DECLINED) | {"error"}
    for cls in (QtPrompts, ScriptedPrompts):
        assert asked <= _questions(cls), cls
        for name in asked:  # the same arguments
            assert list(inspect.signature(getattr(cls, name)).parameters) == list(
                inspect.signature(getattr(Prompts, name)).parameters
            ), (cls, name)


def test_scripted_prompts_decline_unless_told_and_record_what_was_asked():
    p = ScriptedPrompts(save_path="/tmp/x.glb")
    assert p.unsaved_changes() == "cancel" and p.locate_photo(Path("a.jpg")) is False
    assert p.recovery(None) == "later" and p.reference(["A", "B"], "A", "B") is None
    assert p.save_path("Export", "s.glb", "*.glb") == "/tmp/x.glb"
    p.set(face_name=lambda default, taken: default.upper())
    assert p.face_name("face_1", {"floor"}) == "FACE_1"
    assert [q for q, _ in p.asked] == [
        "unsaved_changes",
        "locate_photo",
        "recovery",
        "reference",
        "save_path",
        "face_name",
    ]
    with pytest.raises(TypeError, match="no such prompt"):
        ScriptedPrompts(ask_locate=False)
    with pytest.raises(TypeError, match="no such prompt"):
        p.set(show_error=print)


@pytest.mark.parametrize(
    "module",
    [
        "window/shell.py",
        "window/actions.py",
        "window/document.py",
        "window/lines.py",
        "window/measuring.py",
        "window/faces.py",
        "window/outputs.py",
        "measure_tools.py",
        "recovery.py",
    ],
)
def test_no_dialog_is_opened_outside_the_prompts(module):
    text = (UI / module).read_text(encoding="utf-8")
    for dialog in ("QFileDialog", "QMessageBox", "QInputDialog", ".exec("):
        assert dialog not in text, (module, dialog)


def test_new_prompts_of_the_window_are_those_of_its_tools_and_guard(make_window):
    from sv3dvision.resources import resource_path

    w = make_window()
    assert w.open_path(resource_path("samples", "room.project.json"))
    other = ScriptedPrompts(face_name="wall")
    w.prompts = other
    assert w.measure_tools.prompts is other and w.guard.prompts is other
