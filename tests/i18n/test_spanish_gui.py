"""(c) The window in Spanish: with the translator installed (what ``gui --lang es`` and a
Spanish system locale do at start-up) the panels speak Spanish and numbers carry a decimal
comma; ``gui --screenshot`` under ``LANG=es_ES.UTF-8`` and ``--lang es`` starts in Spanish."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from PySide6.QtCore import Qt

from tests.ui.conftest import settle


@pytest.fixture
def spanish():
    from PySide6.QtCore import QCoreApplication

    from sv3dvision.ui import i18n
    from sv3dvision.ui.app import create_app

    create_app()
    assert i18n.install("es") == "es"
    yield
    i18n.install("en")
    assert QCoreApplication.translate("report", "Measurements") == "Measurements"


def test_the_panels_in_spanish_with_decimal_commas(spanish, make_window, sample):
    w = make_window()
    w.open_path(str(sample))
    settle(w)
    ins = w.inspector
    header = [ins.model.headerData(i, Qt.Horizontal) for i in range(4)]
    assert header == ["Línea", "Longitud px", "Residuo px", "Estado"]
    group = ins.model.data(ins.model.index(0, 0))
    assert re.fullmatch(r"Dirección X — 6 líneas, RMS \d+,\d\d px, todas usadas", group), group
    length = ins.model.data(ins.model.line_index("X", 0, 1))
    assert re.fullmatch(r"\d+,\d", length), length
    assert ins.draw_button.text() == "Trazar línea"
    steps = w.geometry_panel.steps
    assert steps.itemText(1) == "1. Las líneas de una dirección se cortan en su punto de fuga"
    w.geometry_panel.set_caption(w.controller.solution)
    caption = w.geometry_panel.caption.text()
    assert caption.startswith("El punto principal (") and re.search(r"f = \d+,\d px", caption)
    # the camera panel and the measurement table: Spanish words, decimal commas
    assert re.fullmatch(r"\d+,\d ± \d+,\d px", w.camera_panel.focal.text()), (
        w.camera_panel.focal.text()
    )
    model = w.table.model
    headers = [model.headerData(i, Qt.Horizontal) for i in range(model.columnCount())]
    assert headers[:3] == ["Medición", "Tipo", "Puntos"] and "IC 95 %" in headers
    row = next(
        r for r in range(model.rowCount()) if model.data(model.index(r, 0)) == "person_height"
    )
    kind, value = model.data(model.index(row, 1)), model.data(model.index(row, 3))
    assert kind == "altura" and re.fullmatch(r"1,86\d", value), (kind, value)
    ci = model.data(model.index(row, headers.index("IC 95 %")))
    assert re.fullmatch(r"\[1,8\d\d; 1,9\d\d\]", ci), ci
    menus = [a.text() for a in w.menuBar().actions()]
    assert menus[:3] == ["&Archivo", "&Editar", "&Ver"], menus


def _run(*args, env_extra):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", **env_extra)
    env.pop("LC_ALL", None)
    return subprocess.run(
        [sys.executable, "-c", CODE, *args], capture_output=True, text=True, env=env, timeout=120
    )


# the window made as `gui` makes it, then the language it was made in
CODE = (
    "import sys\nfrom sv3dvision.ui import app\nfrom sv3dvision.app.translate import translate\n"
    "from sv3dvision.cli import main\nrc = main(['gui', *sys.argv[1:]])\n"
    "print(translate('report', 'Measurements'), rc)\n"
)


@pytest.mark.parametrize(
    "env, args, word",
    [
        ({"LANG": "es_ES.UTF-8"}, (), "Mediciones"),
        ({"LANG": "C.UTF-8"}, ("--lang", "es"), "Mediciones"),
        ({"LANG": "es_ES.UTF-8"}, ("--lang", "en"), "Measurements"),
        ({"LANG": "C.UTF-8"}, (), "Measurements"),
    ],
)
def test_gui_starts_in_the_chosen_language(sample, tmp_path, env, args, word):
    out = tmp_path / "shot.png"
    r = _run(str(sample), "--screenshot", str(out), "--size", "1200x800", *args, env_extra=env)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split()[-2:] == [word, "0"], r.stdout


def test_the_language_menu_saves_the_choice_for_the_next_start(qtbot, settings):
    from PySide6.QtWidgets import QMainWindow

    from sv3dvision.ui import i18n
    from sv3dvision.ui.app import create_app

    create_app()
    w = QMainWindow()
    qtbot.addWidget(w)
    sub = i18n.add_language_menu(w.menuBar().addMenu("View"), settings, w)
    names = [a.text() for a in sub.actions()]
    assert names == ["System language", "English", "Español"]
    assert sub.actions()[0].isChecked()  # nothing chosen yet: the system's
    sub.actions()[2].trigger()
    assert settings.value(i18n.SETTINGS_KEY) == "es"
    assert "next time" in w.statusBar().currentMessage()
    assert i18n.choose_language(None, settings) == "es"
    sub.actions()[0].trigger()
    assert settings.value(i18n.SETTINGS_KEY) == ""
