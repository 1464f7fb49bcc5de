"""The use cases both shells call (``ui`` and ``cli`` -> ``app`` -> ``io`` -> ``model`` ->
``core``): no Qt, no pyvista, no printing; errors are data or one exception with a one-line
message."""
