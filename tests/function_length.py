#!/usr/bin/env python3
"""Counts the lines of every function defined at namespace level in the given folders' .cc/.h files
and fails when one is longer than --max lines (the project's rule for app/ and experiments/).

A definition starts at a line in column 0 that ends with '{' (not a namespace, class, struct, enum
or an initialiser) and ends at the next line that is exactly '}'. The project's style puts every
namespace-level definition in column 0, so this finds all of them.

  function_length.py --max 80 app experiments       # from the source root
  function_length.py --top 10 core config theory_checks app experiments
"""
import argparse
import os
import re
import sys

NOT_FUNCTION = re.compile(r"^(namespace|class|struct|enum|union|extern|template\s*<[^>]*>\s*(class|struct))\b")


def functions(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if line and not line[0].isspace() and line.rstrip().endswith("{") and not NOT_FUNCTION.match(line) \
                and "=" not in line.split("(")[0] and not line.startswith("#"):
            start = i
            # the signature may start on earlier lines (continuations are indented)
            while start > 0 and lines[start - 1].startswith(" ") and not lines[start - 1].strip().endswith((";", "}", "{")):
                start -= 1
            j = i + 1
            while j < len(lines) and lines[j] != "}" and not lines[j].startswith("};"):
                j += 1
            name = re.sub(r"\s+", " ", " ".join(l.strip() for l in lines[start:i + 1]))[:100]
            yield name, i + 1, j - start + 1
            i = j
        i += 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+")
    ap.add_argument("--max", type=int, default=0, help="fail when a function has more lines (0: no limit)")
    ap.add_argument("--top", type=int, default=0, help="print the N longest functions")
    a = ap.parse_args()
    found = []
    for folder in a.folders:
        for root, _, files in os.walk(folder):
            for f in sorted(files):
                if f.endswith((".cc", ".h")):
                    p = os.path.join(root, f)
                    found += [(n, p, line, name) for name, line, n in functions(p)]
    found.sort(reverse=True)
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
