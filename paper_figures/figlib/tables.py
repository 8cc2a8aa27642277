"""Reading the files a run wrote: CSV tables as columns of floats (or strings), manifests as JSON.
A RunFolder remembers every file it was asked for and its SHA-256, for the figure's sidecar."""
import csv
import hashlib
import json
import math
import os


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _cell(text):
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        return text


class Table:
    """A CSV file by column: table["score"] is a list; table.rows is the number of rows."""

    def __init__(self, path):
        with open(path, newline="") as f:
            reader = csv.reader(f)
            self.header = next(reader)
            rows = [r for r in reader if r]
        self.columns = {h: [_cell(r[i]) for r in rows] for i, h in enumerate(self.header)}
        self.rows = len(rows)

    def __getitem__(self, name):
        if name not in self.columns:
            raise KeyError(f"no column {name!r} (columns: {', '.join(self.header)})")
        return self.columns[name]

    def where(self, **equal):
        """The row indices whose columns equal the given values."""
        return [i for i in range(self.rows) if all(self.columns[k][i] == v for k, v in equal.items())]


class RunFolder:
    """One run's folder. Every file read through it is recorded with its checksum."""

    def __init__(self, key, path):
        self.key = key
        self.path = path
        self.read = {}

    def file(self, name):
        p = os.path.join(self.path, name)
        if not os.path.exists(p):
            raise FileNotFoundError(f"{p}: the run {self.key} wrote no {name}")
        self.read[name] = sha256_file(p)
        return p

    def table(self, name):
        return Table(self.file(name))

    def has(self, name):
        return os.path.exists(os.path.join(self.path, name))

    def names(self, prefix=""):
        return sorted(n for n in os.listdir(self.path) if n.startswith(prefix))

    def sub(self, name):
        """A run inside this one (apibrm compare keeps each run under runs/ALGORITHM-seedS/); its
        reads are recorded here, with the subfolder in the name."""
        parent = self

        class _Sub(RunFolder):
            def file(self, n):
                return parent.file(os.path.join(name, n))

        return _Sub(f"{self.key}/{name}", os.path.join(self.path, name))

    def manifest(self):
        with open(os.path.join(self.path, "manifest.json")) as f:
            return json.load(f)
