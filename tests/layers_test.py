#!/usr/bin/env python3
"""The module map of docs/ARCHITECTURE.md, kept: each code folder includes only the folders above it
(core < config < theory_checks < experiments < claims < app, python), so that, for one, no file under
experiments/ includes the claims ledger, whose judgements are made on the experiments' results.

Usage: layers_test.py [--src SOURCE_DIR]
"""
import argparse
import os
import re
import sys

ROOMS = ["core", "config", "theory_checks", "experiments", "claims", "app"]
TOP = {"python": len(ROOMS)}  # the Python module sits beside app/, above everything else
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.M)


def level(room):
    return ROOMS.index(room) if room in ROOMS else TOP.get(room)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    a = ap.parse_args()
    bad, files = [], 0
    for room in ROOMS + list(TOP):
        for root, _, names in os.walk(os.path.join(a.src, room)):
            for n in names:
                if not n.endswith((".h", ".cc")):
                    continue
                files += 1
                path = os.path.join(root, n)
                for target in INCLUDE.findall(open(path, encoding="utf-8").read()):
                    if level(target) is not None and level(target) > level(room):
                        bad.append(f"{os.path.relpath(path, a.src)} includes {target}/ (above {room}/)")
    for b in bad:
        print("layers_test: " + b)
    print(f"layers_test: {files} files, {len(bad)} includes upwards")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
