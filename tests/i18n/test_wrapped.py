"""Every user-visible string literal of the GUI and the report goes through translate()
(:mod:`tests.i18n.scan`); the allow-list names the few literals that are not prose."""

from __future__ import annotations

from tests.i18n.scan import all_findings, gui_findings, report_findings

# {file: literals that look like prose to the scan but are not text for people}
ALLOWED: dict[str, set[str]] = {
    "sv3dvision/ui/i18n.py": {"English", "Español"},  # each language named in itself
    # an exception for the program's code, never shown (the report's caller catches it)
    "sv3dvision/app/report_figures.py": {
        "the figure could not be encoded",
        '" has no position in this photo',
    },
    "sv3dvision/app/report.py": {"the report of a loaded project needs the project file's path"},
}


def test_no_unwrapped_user_visible_string():
    found = all_findings(ALLOWED)
    assert not found, "not wrapped for translation:\n" + "\n".join(found)


def test_the_scan_finds_what_it_must(tmp_path):
    # the scan itself can fail: an unwrapped label, tooltip, f-string and report sentence
    gui = tmp_path / "w.py"
    gui.write_text(
        "w.setToolTip('Drag to move')\nQLabel(f'{n} points found')\n"
        "w.setText(translate('C', 'Fine text'))\nw.setObjectName('not text')\n"
        "menu.addAction('&Open…', shortcut='Ctrl+O')\n"
    )
    found = sorted(t for _, t in gui_findings(gui))
    assert found == sorted(["&Open…", " points found", "Drag to move"])
    rep = tmp_path / "r.py"
    rep.write_text(
        '"""Doc string here."""\nA = "<p>The camera is known</p>"\n'
        'B = translate("report", "Fine words")\nC = "<td width=\\"3\\">"\n'
    )
    assert [t for _, t in report_findings(rep)] == ["<p>The camera is known</p>"]
