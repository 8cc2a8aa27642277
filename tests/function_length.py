#!/usr/bin/env python3
"""Counts the lines of every C++ function defined in the given folders' .cc/.h files and fails when
one is longer than --max lines (the project's rule, docs/ARCHITECTURE.md "Conventions").

The functions and their extents come from Universal Ctags (Debian `universal-ctags`), which parses
the code rather than its layout: a definition whose signature is wrapped over several lines, a
member function defined inside its class and a function in an unnamed namespace are all found. A
function's length runs from the line of its name to the line of its closing brace; a lambda counts
inside the function that holds it.

  function_length.py --max 80 app experiments       # from the source root
  function_length.py --top 10 core config theory_checks experiments claims app

Exit 0 when no function is too long, 1 when one is, 2 when ctags is missing or fails.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys


def source_files(folders):
    for folder in folders:
        if os.path.isfile(folder):
            yield folder
            continue
        for root, _, files in os.walk(folder):
            yield from (os.path.join(root, f) for f in sorted(files) if f.endswith((".cc", ".h")))


def functions(paths):
    """(lines, path, first line, qualified name) of every function definition in paths."""
    ctags = shutil.which("ctags")
    version = subprocess.run([ctags, "--version"], capture_output=True, text=True).stdout if ctags else ""
    if "Universal Ctags" not in version:
        print("function_length: Universal Ctags not found (Debian package universal-ctags)", file=sys.stderr)
        sys.exit(2)
    cmd = [ctags, "--output-format=json", "--fields=+neKZ", "--kinds-c++=f", "--language-force=c++", "-o", "-"]
    done = subprocess.run(cmd + list(paths), capture_output=True, text=True)
    if done.returncode != 0:
        print(f"function_length: ctags failed: {done.stderr.strip()}", file=sys.stderr)
        sys.exit(2)
    for line in done.stdout.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or "end" not in tag or tag.get("scopeKind") == "function":
            continue
        scope = tag.get("scope", "")
        name = re.sub(r"__anon[0-9a-f]+", "(anonymous)", (scope + "::" if scope else "") + tag["name"])
        yield tag["end"] - tag["line"] + 1, tag["path"], tag["line"], name


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+", help="folders (searched for .cc and .h files) or files")
    ap.add_argument("--max", type=int, default=0, help="fail when a function has more lines (0: no limit)")
    ap.add_argument("--top", type=int, default=0, help="print the N longest functions")
    a = ap.parse_args()
    missing = [f for f in a.folders if not os.path.exists(f)]
    if missing:
        print(f"function_length: no such folder or file: {missing[0]}", file=sys.stderr)
        sys.exit(2)
    found = sorted(functions(list(source_files(a.folders))), key=lambda x: (-x[0], x[1], x[2]))
    for n, p, line, name in found[:a.top]:
        print(f"{n:5d}  {p}:{line}  {name}")
    too_long = [x for x in found if a.max and x[0] > a.max]
    for n, p, line, name in too_long:
        print(f"function_length: {p}:{line}: {n} lines (more than {a.max}): {name}")
    if too_long:
        sys.exit(1)
    print(f"function_length: {len(found)} functions" + (f", none longer than {a.max} lines" if a.max else ""))


if __name__ == "__main__":
    main()
