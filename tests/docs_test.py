#!/usr/bin/env python3
"""The repository stands on its own: README is the front door (at most 250 lines), the architecture
is described in docs/ARCHITECTURE.md, and no file cites a design note or a planning issue that is
not in the repository (DESIGN.md, "issue N", "the issue").

  docs_test.py [--src .]
"""
import argparse
import os
import re
import subprocess
import sys

FORBIDDEN = re.compile(r"DESIGN\.md|\bissue \d|\bissue \"|the issue\b|\bissue:", re.I)
SELF = os.path.join("tests", "docs_test.py")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--src", default=".")
    a = ap.parse_args()
    failures = []
    readme = open(os.path.join(a.src, "README.md"), encoding="utf-8").read().split("\n")
    if len(readme) > 251:
        failures.append(f"README.md has {len(readme) - 1} lines (at most 250)")
    if not os.path.exists(os.path.join(a.src, "docs", "ARCHITECTURE.md")):
        failures.append("docs/ARCHITECTURE.md is missing")
    files = subprocess.run(["git", "-C", a.src, "ls-files"], capture_output=True, text=True).stdout.split()
    if not files:  # not a git checkout (an exported tree): every file below src
        files = [os.path.relpath(os.path.join(r, f), a.src) for r, _, fs in os.walk(a.src) for f in fs
                 if "/build" not in r and "/.git" not in r]
    for f in files:
        if f == SELF or not f.endswith((".cc", ".h", ".md", ".py", ".sh", ".txt", ".toml", ".json", ".in")):
            continue
        try:
            text = open(os.path.join(a.src, f), encoding="utf-8").read()
        except (OSError, UnicodeDecodeError):
            continue
        for n, line in enumerate(text.split("\n"), 1):
            if FORBIDDEN.search(line):
                failures.append(f"{f}:{n}: cites a note outside the repository: {line.strip()[:100]}")
    if failures:
        sys.exit("\n".join("docs_test: " + f for f in failures))
    print(f"docs_test: README {len(readme) - 1} lines, docs/ARCHITECTURE.md present, {len(files)} files cite nothing outside")


if __name__ == "__main__":
    main()
