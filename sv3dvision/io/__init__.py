"""File layer: project files (versioned JSON), images, atomic writes.

Layer rule: ``ui -> io -> model -> core``; io may use model and core, never ui.
"""
