#!/usr/bin/env python3
"""The contract in every header: each public header of core/ and theory_checks/ that declares a
function states, in its comments, what the functions require and what they ensure (lines with
`requires:` and `ensures:`; docs/ARCHITECTURE.md, "Errors"). A header of plain data (structs and
constants only) has nothing to state.

Usage: contracts_test.py [--src SOURCE_DIR]
"""
import argparse
import os
import re
import sys

ROOMS = ["core", "theory_checks"]
# A function declaration or inline definition: a name, its parameters, then ; or { or const.
FUNCTION = re.compile(r"^\s*(?!return\b|using\b|#)[\w:<>,\s*&~]+?\b(\w+)\s*\([^;{}]*\)\s*(const\s*)?(override\s*)?(noexcept\s*)?(=\s*0\s*)?[;{]",
                      re.M)
COMMENT = re.compile(r"//[^\n]*")


def declares_functions(code):
    for m in FUNCTION.finditer(code):
        name = m.group(1)
        if name in ("if", "for", "while", "switch", "sizeof", "static_assert", "defined", "alignas", "decltype"):
            continue
        return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    a = ap.parse_args()
    missing, checked = [], 0
    for room in ROOMS:
        for root, _, names in os.walk(os.path.join(a.src, room)):
            for n in sorted(names):
                if not n.endswith(".h"):
                    continue
                path = os.path.join(root, n)
                text = open(path, encoding="utf-8").read()
                comments = "\n".join(COMMENT.findall(text))
                code = COMMENT.sub("", text)
                if not declares_functions(code):
                    continue
                checked += 1
                lacks = [w for w in ("requires:", "ensures:") if w not in comments.lower()]
                if lacks:
                    missing.append(f"{os.path.relpath(path, a.src)}: no {' and no '.join(lacks)}")
    for m in missing:
        print("contracts_test: " + m)
    print(f"contracts_test: {checked} headers declare functions, {len(missing)} without their contract")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
