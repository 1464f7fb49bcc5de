"""Every number box reads . and , as the decimal mark whatever the locale (issue 14 item 4:
a QDoubleSpinBox follows the system locale, so in es_ES "1.5" became 15 and in English
"1,5" became 15): the point σ box, the camera panel's boxes, the auto-extract parameters."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QLocale
from PySide6.QtTest import QTest

from sv3dvision.ui.quantity_entry import DecimalSpinBox

from .conftest import settle


@pytest.fixture
def locale():
    before = QLocale()
    yield lambda name: QLocale.setDefault(QLocale(name))
    QLocale.setDefault(before)


def typed(spin, text: str) -> None:
    spin.lineEdit().selectAll()
    QTest.keyClicks(spin, text)
    spin.interpretText()


@pytest.mark.parametrize("name", ["es_ES", "en_US", "de_DE", "C"])
def test_both_decimal_marks_in_every_locale(qtbot, locale, name):
    locale(name)
    spin = DecimalSpinBox()
    qtbot.addWidget(spin)
    spin.setRange(0.0, 100000.0)
    spin.setDecimals(2)
    spin.setSuffix(" px")
    for text in ("1.5", "1,5"):
        typed(spin, text)
        assert spin.value() == 1.5, (name, text)
        assert spin.text() == "1.50 px"  # what it understood, with the program's point
    typed(spin, "1321.33")
    assert spin.value() == pytest.approx(1321.33)
    typed(spin, "1,234.5")  # a thousands separator: the second mark is refused, it shows
    assert spin.value() == pytest.approx(1.23) and spin.text() == "1.23 px"


@pytest.mark.parametrize("name", ["es_ES", "en_US"])
def test_the_windows_number_boxes_in_that_locale(make_window, sample, locale, name):
    locale(name)  # before the window: its boxes take the default locale when made
    w = make_window()
    assert w.open_path(sample)
    settle(w)
    box = w.measure_tools.sigma_box
    for text in ("1.5", "1,5"):
        typed(box, text)
        box.editingFinished.emit()
        assert w.controller.project.point_sigma_px == 1.5, (name, text)
    panel = w.camera_panel
    spins = [s for s in panel.findChildren(DecimalSpinBox)]
    assert panel.known_focal in spins and len(spins) >= 4
    panel.lock_focal.setChecked(True)
    typed(panel.known_focal, "1321.33" if name == "es_ES" else "1321,33")
    assert panel.known_focal.value() == pytest.approx(1321.33)


def test_the_box_shows_the_languages_decimal_mark(qtbot):
    """In Spanish every number on screen has a decimal comma, the boxes too (they showed
    1321.33 beside 1321,3 ± 6,6 px); both marks are still read."""
    from sv3dvision.app.translate import set_number_format

    set_number_format(",")
    try:
        spin = DecimalSpinBox()
        qtbot.addWidget(spin)
        spin.setRange(0.0, 100000.0)
        spin.setDecimals(2)
        spin.setSuffix(" px")
        for text in ("1.5", "1,5"):
            typed(spin, text)
            assert spin.value() == 1.5 and spin.text() == "1,50 px", text
        typed(spin, "1321.33")
        assert spin.value() == pytest.approx(1321.33) and spin.text() == "1321,33 px"
    finally:
        set_number_format(".")
