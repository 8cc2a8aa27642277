#!/usr/bin/env python3
"""Every output column named once (core/table.h).

The columns are those of `apibrm help --markdown-outputs`. In the code (core, config, theory_checks,
experiments, claims, app, python; not tests/), each column's name may be a string literal in one
place only, its table's definition, and no string literal may be a hand-written CSV header (two or
more known column names joined by commas).

Not counted: names of the Python API (py::arg, .def, .def_readonly, ...), option names given to
require/require_option, enumeration names (NameTable entries), values compared with == or !=.
OTHER_FACT lists, each with its reason, the places where another fact has a column's name (a
domain's parameter, a RunStatus value, an input's key).

Usage: columns_test.py --bin build/release/apibrm [--src SOURCE_DIR]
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
                        r'\{\s*\w+(::\w+)+,\s*|[!=]=\s*|extern\s*|\{"--?[a-z][a-z0-9-]*",\s*|(vector_arg|integer_arg|MatrixArg \w+)\([^;"]*,\s*)$')
# A manifest's "options" (in the statement that sets it): the command's own flags echoed under their
# snake_case names (inputs, not outputs).
OPTIONS_LINE = re.compile(r'\["options"\]')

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
    ("lambda", "theory_checks/coverage_rate.cc"): "check rate's --c-rule lambda, an option value",
    ("m", "core/domains/car_on_hill/car_on_hill.cc"): "a domain parameter (a mass)",
    ("m", "core/domains/cart_pole/cart_pole.cc"): "a domain parameter (a mass)",
    ("m", "core/domains/inverted_pendulum/inverted_pendulum.cc"): "a domain parameter (a mass)",
    ("mass", "core/domains/car_on_hill/car_on_hill.cc"): "a domain parameter (the car's mass)",
    ("kernel", "app/reference.cc"): "the config section kernel.*",
    ("kernel", "config/config.cc"): "the config section kernel.* (the hash's conditional keys)",
    ("b", "config/config.cc"): "the config key kernel.b (the periodic kernel's decay)",
    ("K", "python/solvers.cc"): "the name of a Gram-matrix argument in an error",
    ("alpha", "experiments/model_file.cc"): "model.json's expansion coefficients α_u (not the capacity exponent)",
    ("points", "app/check_rate.cc"): "check rate's --points, echoed in the manifest's options (and compared by --resume)",
    ("points", "experiments/model_file.cc"): "model.json's expansion points z_u (iterations.csv's points counts them)",
    ("loss", "theory_checks/bound_table.cc"): "Theorem 4.3's ‖Q* − Q^{π_K}‖_{1,ρ}, not the sup loss of the runs",
    ("failed", "experiments/sweep.cc"): "a run status in a message",
    ("failed", "experiments/sweep_table.cc"): "a RunStatus value read back (the column is sweep.csv's status)",
    ("failed", "theory_checks/coverage_table.cc"): "replications without an interval (summary.csv's failed counts runs)",
    ("estimator", "theory_checks/coverage_table.cc"): "the check whose intervals are measured (mixing_fit.csv's is the mixing estimator)",
    ("coverage", "app/check_coverage.cc"): "the command's name, check coverage",
    ("claims", "app/check_claims.cc"): "the command's name, check claims",
    ("truth", "app/check_truth.cc"): "the command's name, check truth",
    ("variables", "experiments/model_file.cc"): "linear_model.json's basis variables (the raw state's components used)",
    ("iterations", "app/reference_command.cc"): "the reference controller's value-iteration sweeps or Riccati iterations",
    ("loss", "theory_checks/rate_tables.cc"): "Theorem 4.4's loss as the rate sweep measures it (with --reference-nodes against a grid Q*)",
    ("mass", "python/theory_samples.cc"): "a key of the sample dicts Python passes in (an input)",
    ("points", "python/theory.cc"): "the held-out points of bellman_residual's estimate (iterations.csv's points counts Q̂'s)",
    ("step", "experiments/continuous_tables.cc"): "a trajectory's own step counter, 0-based (trajectory.csv, simulate)",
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
                        statement = text[text.rfind(";", 0, m.start()) + 1:m.start()]
                        if NOT_OUTPUT.search(before) or OPTIONS_LINE.search(statement):
                            continue
                        yield os.path.relpath(path, src), text.count("\n", 0, m.start()) + 1, m.group(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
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
    for f in sorted(found):
        print(f"columns_test: {f}: a column named outside its table (take the name from the table, core/table.h)")
    print(f"columns_test: {len(known)} columns, {len(found)} places that name one outside its table")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
