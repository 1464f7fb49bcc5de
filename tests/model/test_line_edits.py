"""Edits of several vanishing lines at once (model.line_edits): one undo step each."""

from __future__ import annotations

import pytest

from sv3dvision.model.commands import CommandStack, ModelError
from sv3dvision.model.line_edits import add_lines, reassign_lines, remove_lines
from sv3dvision.model.project import ImageRef, Project


def _project():
    p = Project(image=ImageRef("x.jpg", width=100, height=100))
    p.vanishing_lines = {"X": [(0, 0, 1, 1), (0, 1, 2, 3), (5, 5, 6, 7)], "Y": [(9, 9, 8, 1)]}
    return p


def test_reassign_moves_in_selection_order_and_undoes_exactly():
    p, stack = _project(), CommandStack()
    before = p.copy()
    stack.push(reassign_lines([("X", 2), ("X", 0), ("Y", 0)], "Y"), p)
    assert p.vanishing_lines["X"] == [(0, 1, 2, 3)]
    # Y's own line stays where it was; the moved ones follow in selection order
    assert p.vanishing_lines["Y"] == [(9, 9, 8, 1), (5, 5, 6, 7), (0, 0, 1, 1)]
    stack.undo(p)
    assert p.vanishing_lines == before.vanishing_lines
    stack.redo(p)
    assert len(p.vanishing_lines["Y"]) == 3


def test_remove_and_add_lines():
    p, stack = _project(), CommandStack()
    stack.push(remove_lines([("X", 0), ("X", 1)]), p)
    assert p.vanishing_lines["X"] == [(5, 5, 6, 7)]
    stack.push(add_lines("Z", [(1, 2, 3, 4), (4, 3, 2, 1)]), p)
    assert p.vanishing_lines["Z"] == [(1.0, 2.0, 3.0, 4.0), (4.0, 3.0, 2.0, 1.0)]
    assert len(stack) == 2


def test_refused_edits_change_nothing():
    p, stack = _project(), CommandStack()
    before = p.copy()
    with pytest.raises(ModelError, match=r"vanishing_lines.X\[7\]"):
        stack.push(remove_lines([("X", 0), ("X", 7)]), p)
    with pytest.raises(ModelError, match="unknown axis"):
        stack.push(reassign_lines([("X", 0)], "W"), p)
    with pytest.raises(ModelError, match="same"):
        stack.push(add_lines("X", [(1, 1, 1, 1)]), p)
    assert p.vanishing_lines == before.vanishing_lines and len(stack) == 0
