"""A figure's sidecar <stem>.json: the run folders it read with their manifests' config hashes and
apibrm versions, the SHA-256 of every file it read (and of the recorded tables under docs/results it read), and the SHA-256 of every plotted series (the
series as float64 values, little-endian), so that a figure can be traced to the exact runs and
numbers behind it, and checked against them (tests/paper_figures_test.py)."""
import hashlib
import json
import os
import struct

from . import recorded
from .tables import sha256_file


def series_checksum(values):
    flat = [float(v) for v in values]
    return hashlib.sha256(struct.pack(f"<{len(flat)}d", *flat)).hexdigest()


def write_sidecar(path, figure, runs, series, out_dir):
    record = {
        "figure": figure.number,
        "stem": figure.stem,
        "caption": figure.caption,
        "thesis_line": figure.thesis_line,
        "shows": figure.shows,
        "runs": [],
        "recorded": dict(sorted(figure.recorded().items())) if figure.recorded else {},
        "series": {label: {"points": len(list(v)), "sha256": series_checksum(v)} for label, v in series.items()},
    }
    for name, folder in sorted(runs.items()):
        m = folder.manifest()
        record["runs"].append({
            "name": name,
            "folder": os.path.relpath(folder.path, out_dir),
            "command": m.get("command", "run"),
            "config_hash": m.get("config_hash"),
            "apibrm_version": m.get("apibrm_version"),
            "files": dict(sorted(folder.read.items())),
        })
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(record, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def verify_sidecar(path, out_dir):
    """The problems of a sidecar against the files on disk (an empty list: it matches)."""
    with open(path) as f:
        record = json.load(f)
    problems = []
    for run in record["runs"]:
        folder = os.path.join(out_dir, run["folder"])
        with open(os.path.join(folder, "manifest.json")) as f:
            m = json.load(f)
        if m.get("config_hash") != run["config_hash"]:
            problems.append(f"{run['folder']}: config hash {m.get('config_hash')}, the sidecar says {run['config_hash']}")
        for name, digest in run["files"].items():
            p = os.path.join(folder, name)
            if not os.path.exists(p) or sha256_file(p) != digest:
                problems.append(f"{p}: not the file the figure read")
    problems += recorded.verify(record.get("recorded", {}))
    if not record["series"]:
        problems.append("no plotted series")
    return problems
