"""The desktop application (PySide6). The only package where Qt widgets live.

Layer rule: ``ui -> io -> model -> core``. Every edit goes through
:class:`sv3dvision.model.controller.Controller` as an undoable command; solves run on a
worker thread, started only by the window's solve scheduler (:mod:`.window.jobs`), so the
window never freezes. Questions to the user go through :mod:`.prompts`.
"""
