"""The use cases both shells (cli, ui) call: no Qt, no pyvista."""
