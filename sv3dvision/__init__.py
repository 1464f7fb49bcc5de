"""sv3dvision: metric analysis of a scene from a single photograph.

Layers (imports point downward only): ``ui -> io -> model -> core``; see README.md.
"""
