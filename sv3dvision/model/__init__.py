"""Model layer: project state, undoable edits and the controller (no Qt, no file I/O).

Layer rule: ``ui -> io -> model -> core``; this package imports only core and the standard
library, so the GUI and the command line drive the same :class:`controller.Controller`.
"""
