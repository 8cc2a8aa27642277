"""Reading the recorded studies under docs/results (the tables the project commits) for a figure that
draws from them rather than from its own runs: each file read is remembered with its SHA-256, for
the sidecar ("recorded", checked by tests/paper_figures_test.py)."""
import os

from .tables import Table, sha256_file

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Recorded:
    def __init__(self):
        self.read = {}  # path relative to the source tree -> SHA-256

    def table(self, relpath):
        """The CSV at ROOT/relpath as a Table, or None when it is not recorded."""
        path = os.path.join(ROOT, relpath)
        if not os.path.exists(path):
            return None
        self.read[relpath] = sha256_file(path)
        return Table(path)


def verify(files):
    """The problems of a sidecar's recorded files against the source tree (empty: they match)."""
    return [f"{p}: not the file the figure read" for p, digest in files.items()
            if not os.path.exists(os.path.join(ROOT, p)) or sha256_file(os.path.join(ROOT, p)) != digest]
