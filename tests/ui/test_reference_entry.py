"""The reference dialog and its length entry: the same number whatever the locale (issue 14
item 4: in an English locale "0,914" gave 914 m, in es_ES "0.914" gave 914 m), units, the
value understood shown live, nothing pre-filled, OK refused until valid, a range warning."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from PySide6.QtCore import QLocale, Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QDialog, QDialogButtonBox

from sv3dvision.ui.measure_tools import ReferenceDialog
from sv3dvision.ui.quantity_entry import QuantityEntry

REPO = Path(__file__).resolve().parents[2]


def typed(entry: QuantityEntry, text: str) -> None:
    entry.edit.selectAll()
    QTest.keyClicks(entry.edit, text)


@pytest.fixture
def locale():
    """QLocale.setDefault for one test, put back after it."""
    before = QLocale()
    yield lambda name: QLocale.setDefault(QLocale(name))
    QLocale.setDefault(before)


@pytest.mark.parametrize("name", ["es_ES", "en_US", "C", "de_DE"])
@pytest.mark.parametrize("text", ["0.914", "0,914"])
def test_the_length_typed_is_the_same_in_every_locale(qtbot, locale, name, text):
    locale(name)
    dialog = ReferenceDialog(["A", "B"], "A", "B")
    qtbot.addWidget(dialog)
    typed(dialog.length, text)
    typed(dialog.sigma, "2 mm")
    ref = dialog.reference()
    assert ref is not None and ref.length == pytest.approx(0.914, rel=1e-12)
    assert ref.sigma == pytest.approx(0.002)
    assert dialog.length.understood.text() == "= 0.914 m"


SCRIPT = """
import os
os.environ["QT_QPA_PLATFORM"] = "offscreen"
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication
app = QApplication([])
from sv3dvision.ui.prompts import QtPrompts
from sv3dvision.ui.reference_dialog import ReferenceDialog
for text in ("0.914", "0,914"):
    d = ReferenceDialog(["A", "B"], "A", "B")
    QTest.keyClicks(d.length.edit, text)
    QTest.keyClicks(d.sigma.edit, "0,002")
    print(d.reference().length, d.reference().sigma)
"""


@pytest.mark.parametrize("lang", ["es_ES.UTF-8", "C.UTF-8"])
def test_the_dialog_in_a_process_started_with_that_lang(lang):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LC_")}
    env.update(LANG=lang, PYTHONPATH=str(REPO), QT_QPA_PLATFORM="offscreen")
    out = subprocess.run(
        [sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["0.914", "0.002"] * 2


def test_nothing_is_prefilled_and_enter_does_not_accept(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "B")
    qtbot.addWidget(dialog)
    dialog.show()
    assert dialog.length.edit.text() == "" and dialog.sigma.edit.text() == ""
    ok = dialog.buttons.button(QDialogButtonBox.Ok)
    assert not ok.isEnabled() and dialog.reference() is None
    QTest.keyClick(dialog.length.edit, Qt.Key_Return)
    assert dialog.result() != QDialog.Accepted and dialog.isVisible()
    typed(dialog.length, "0.914")
    assert not ok.isEnabled()  # σ still missing
    typed(dialog.sigma, "0")  # an exact length is allowed, deliberately
    assert ok.isEnabled()
    QTest.keyClick(dialog.sigma.edit, Qt.Key_Return)
    assert dialog.result() == QDialog.Accepted


def test_units_typed_or_chosen_and_the_value_understood(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "B")
    qtbot.addWidget(dialog)
    entry = dialog.length
    typed(entry, "3 ft")
    assert entry.metres() == pytest.approx(0.9144)
    assert entry.understood.text() == "= 3 ft = 0.9144 m"
    entry.unit.setCurrentText("cm")
    typed(entry, "91,4")
    assert entry.metres() == pytest.approx(0.914)
    assert entry.understood.text() == "= 91.4 cm = 0.914 m"
    typed(entry, "5 ft 3 in")
    assert entry.understood.text() == "= 63 in = 1.6002 m"


def test_ambiguous_text_is_refused_with_its_reason_and_ok_stays_disabled(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "B")
    qtbot.addWidget(dialog)
    typed(dialog.sigma, "2 mm")
    typed(dialog.length, "1,234.5")
    assert dialog.length.metres() is None
    assert "more than one decimal mark" in dialog.length.understood.text()
    assert not dialog.buttons.button(QDialogButtonBox.Ok).isEnabled()
    dialog._accept()
    assert "more than one decimal mark" in dialog.error.text()


def test_a_length_outside_1_mm_to_1_km_is_a_warning_not_a_refusal(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "B")
    qtbot.addWidget(dialog)
    typed(dialog.sigma, "2 mm")
    typed(dialog.length, "1500")
    assert "outside 1 mm – 1 km" in dialog.warning.text()
    assert dialog.buttons.button(QDialogButtonBox.Ok).isEnabled()
    typed(dialog.length, "1.5")
    assert dialog.warning.text() == ""


def test_the_same_points_are_refused_and_the_source_is_kept(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "A")
    qtbot.addWidget(dialog)
    typed(dialog.length, "0.9")
    typed(dialog.sigma, "1 mm")
    assert dialog.reference() is None and "two different points" in dialog.problem()
    dialog.b.setCurrentText("B")
    dialog.source.setCurrentText("  manufacturer's specification ")
    ref = dialog.reference()
    assert ref.points == ("A", "B") and ref.source == "manufacturer's specification"


def test_editing_shows_the_current_values_in_the_chosen_unit(qtbot):
    dialog = ReferenceDialog(["A", "B"], "A", "B", 0.9144, 0.002, source="tape")
    qtbot.addWidget(dialog)
    assert dialog.length.edit.text() == "0.9144" and dialog.source.currentText() == "tape"
    ref = dialog.reference()
    assert (ref.length, ref.sigma, ref.source) == (0.9144, 0.002, "tape")


def test_the_qt_prompt_opens_this_dialog_empty_or_with_the_reference_edited(qtbot, monkeypatch):
    from sv3dvision.model.project import Reference
    from sv3dvision.ui import reference_dialog
    from sv3dvision.ui.prompts import QtPrompts

    seen = []

    def exec_(self):
        seen.append((self.length.edit.text(), self.sigma.edit.text(), self.source.currentText()))
        typed(self.length, "36 in")
        typed(self.sigma, "0,5 cm")
        return 1

    monkeypatch.setattr(reference_dialog.ReferenceDialog, "exec", exec_)
    new = QtPrompts().reference(["A", "B"], "A", "B")
    assert seen[-1] == ("", "", "")  # nothing pre-filled for a new reference
    assert (new.length, new.sigma) == (pytest.approx(0.9144), pytest.approx(0.005))
    QtPrompts().reference(["A", "B"], "A", "B", Reference(("A", "B"), 0.8647, 0.002, "tape"))
    assert seen[-1] == ("0.8647", "0.002", "tape")
