"""The Faces panel beside the 3-D view: entries that can be read in its narrow dock."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

from sv3dvision.core.faces import Face
from sv3dvision.ui.exports import FacesPanel


def test_each_entry_shows_the_whole_name_on_its_own_line_and_all_in_its_tooltip(qtbot):
    panel = FacesPanel()
    qtbot.addWidget(panel)
    floor = Face("floor", "floor", vertices=np.zeros((6, 3)))
    cabinet = Face("cabinet_front_area", "wall_X", points=("c_TL", "c_TR", "c_BR", "c_BL"))
    panel.set_faces([floor, cabinet], recorded=[cabinet])
    items = [panel.list.item(i) for i in range(panel.list.count())]
    assert [it.data(Qt.UserRole) for it in items] == ["cabinet_front_area", "floor"]
    assert [it.text().splitlines() for it in items] == [
        ["cabinet_front_area", "wall_X, 4 corners, recorded"],
        ["floor", "floor, 6 corners, proposed"],
    ]
    assert items[0].toolTip().startswith("cabinet_front_area: wall_X, 4 corners, recorded")
    assert "c_TL, c_TR, c_BR, c_BL" in items[0].toolTip()
    assert "bounded by the photo" in items[1].toolTip()
    assert panel.list.textElideMode() == Qt.ElideMiddle
