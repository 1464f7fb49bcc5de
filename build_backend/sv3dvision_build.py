"""The build backend: setuptools', plus the translations compiled for a wheel.

A wheel (``pip install .``, ``pip wheel .``, the installers) carries the ``.qm`` files,
compiled from ``resources/i18n/*.ts`` by PySide6's ``pyside6-lrelease`` (``setup.py``'s
``build_py``), so PySide6-Essentials is a build requirement of a wheel. An editable install
(``pip install -e .``, README command 1) does not need it: the program compiles the ``.ts`` on
first use (:mod:`sv3dvision.ui.i18n`), so command 1 stays free of Qt.
"""

from __future__ import annotations

from setuptools import build_meta as _orig
from setuptools.build_meta import *  # noqa: F403 - the PEP 517 hooks, re-exported

LRELEASE = "PySide6-Essentials>=6.6"  # pyside6-lrelease


def get_requires_for_build_wheel(config_settings=None):
    return [*_orig.get_requires_for_build_wheel(config_settings), LRELEASE]
