"""The shared parts of paper_figures: run requests (runs.py), reading run files (tables.py),
the figure registry (registry.py), the look of a figure (style.py) and its sidecar (sidecar.py)."""
