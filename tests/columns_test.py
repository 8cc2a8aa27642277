#!/usr/bin/env python3
"""Every output column named once (core/table.h).

The columns are those of `apibrm help --markdown-outputs`. In the code (core, config, theory_checks,
experiments, claims, app, python; not tests/), each column's name may be a string literal in one
place only, its table's definition, and no string literal may be a hand-written CSV header (two or
more known column names joined by commas).

Not counted: names of the Python API (py::arg, .def, .def_readonly, ...), option names given to
require/require_option, enumeration names (NameTable entries), values compared with == or !=.
OTHER_FACT lists the places where another fact has a column's name (a domain's state variable, the
RunStatus names). PENDING lists the places that do not take their names from a table yet; a place
that no longer does must leave the list (the list only shrinks).

Usage: columns_test.py --bin build/release/apibrm [--src SOURCE_DIR] [--print-pending]
"""
import argparse
import collections
import os
import re
import subprocess
import sys

ROOMS = ["core", "config", "theory_checks", "experiments", "claims", "app", "python"]
LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
# Literals that name something else than an output: the Python API's names, option names,
# enumeration names, values compared.
NOT_OUTPUT = re.compile(r'(py::arg\(|\.def(_readonly|_readwrite|_property_readonly|_static)?\(|require(_option)?\([^;"]*,\s*|'
                        r'\{\s*\w+(::\w+)+,\s*|[!=]=\s*|extern\s*|\{"--?[a-z][a-z0-9-]*",\s*)$')

OTHER_FACT = {
    ("state", "core/domains/chain_walk/chain_walk.h"): "the chain walk's one state variable is named state",
    ("v", "core/domains/bicycle/bicycle.cc"): "the bicycle's speed parameter domain.v",
    ("v", "config/config.cc"): "a TOML table's field v",
    ("status", "experiments/sweep_columns.cc"): "a sweep run's status (the solver's is svr::info_columns().status)",
    ("runs", "app/check_common.cc"): "the default output folder runs/",
    ("runs", "app/compare_command.cc"): "the default output folder runs/",
    ("runs", "app/evaluate_command.cc"): "the default output folder runs/",
    ("runs", "app/reference_command.cc"): "the default output folder runs/",
    ("runs", "app/run_command.cc"): "the default output folder runs/",
    ("runs", "app/sweep_command.cc"): "the default output folder runs/",
    ("runs", "experiments/comparison.cc"): "the runs/ folder of a comparison",
    ("m", "core/domains/bicycle/bicycle.cc"): "a domain parameter (a mass)",
    ("m", "core/domains/car_on_hill/car_on_hill.cc"): "a domain parameter (a mass)",
    ("m", "core/domains/cart_pole/cart_pole.cc"): "a domain parameter (a mass)",
    ("m", "core/domains/inverted_pendulum/inverted_pendulum.cc"): "a domain parameter (a mass)",
    ("mass", "core/domains/car_on_hill/car_on_hill.cc"): "a domain parameter (the car's mass)",
    ("kernel", "app/reference.cc"): "the config section kernel.*",
    ("K", "python/solvers.cc"): "the name of a Gram-matrix argument in an error",
    ("alpha", "experiments/model_file.cc"): "model.json's expansion coefficients α_u (not the capacity exponent)",
    ("points", "experiments/model_file.cc"): "model.json's expansion points z_u (iterations.csv's points counts them)",
    ("loss", "theory_checks/bound_table.cc"): "Theorem 4.3's ‖Q* − Q^{π_K}‖_{1,ρ}, not the sup loss of the runs",
}


def columns(binary):
    text = subprocess.run([binary, "help", "--markdown-outputs"], capture_output=True, text=True, check=True).stdout
    return {n for n in re.findall(r"^\| `([^`]+)` \|", text, re.M) if "<" not in n}


def literals(src):
    for room in ROOMS:
        for root, _, names in os.walk(os.path.join(src, room)):
            for n in sorted(names):
                if n.endswith((".h", ".cc")):
                    path = os.path.join(root, n)
                    text = open(path, encoding="utf-8").read()
                    text = re.sub(r"//[^\n]*", "", text)  # comments name columns freely
                    for m in LITERAL.finditer(text):
                        line_start = text.rfind("\n", 0, m.start()) + 1
                        before = text[max(0, m.start() - 200):m.start()]
                        if NOT_OUTPUT.search(before):
                            continue
                        yield os.path.relpath(path, src), text.count("\n", 0, m.start()) + 1, m.group(1)


def pending_file(src):
    return os.path.join(src, "tests", "columns_pending.txt")


def read_pending(src):
    """The PENDING list: 'column NAME PATH' and 'header PATH' lines; '#' comments."""
    out = set()
    for line in open(pending_file(src), encoding="utf-8"):
        line = line.split("#")[0].strip()
        if line:
            out.add(line)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--print-pending", action="store_true", help="print the places found, in the PENDING list's format")
    a = ap.parse_args()
    known = columns(a.bin)
    where = collections.defaultdict(set)
    found = set()
    for path, line, text in literals(a.src):
        if text in known and (text, path) not in OTHER_FACT:
            where[text].add(path)
        parts = [p for p in re.split(r"[,\n]", text) if p]
        if "," in text and sum(p in known for p in parts) >= 2:
            found.add(f"header {path}")
    for name, paths in where.items():
        if len(paths) > 1:
            found.update(f"column {name} {p}" for p in paths)
    if a.print_pending:
        print("\n".join(sorted(found)))
        return 0
    pending = read_pending(a.src)
    new, gone = sorted(found - pending), sorted(pending - found)
    for f in new:
        print(f"columns_test: {f}: a column named outside its table (take the name from the table, core/table.h)")
    for f in gone:
        print(f"columns_test: {f}: no longer found; remove it from tests/columns_pending.txt")
    print(f"columns_test: {len(known)} columns; {len(found)} places pending, {len(new)} new, {len(gone)} gone")
    return 1 if new or gone else 0


if __name__ == "__main__":
    sys.exit(main())
