"""The use cases the command line and the GUI share (no Qt, no pyvista)."""
