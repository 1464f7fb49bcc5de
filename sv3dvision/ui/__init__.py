"""The desktop application (PySide6). The only package where Qt widgets live.

Layer rule: ``ui -> io -> model -> core``. Every edit goes through
:class:`sv3dvision.model.controller.Controller` as an undoable command; solves run on a
worker thread (:mod:`.background`) so the window never freezes.
"""
