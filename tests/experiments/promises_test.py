#!/usr/bin/env python3
"""docs/REFERENCE.md's promises about bad input, walked mechanically ("Errors, limits and fuzzing"):
every row of the Limits table and every item of "Other inputs refused" is crossed by a command that
must exit 2 with one line on stderr naming what it refuses, and leave no output behind. A row or
item the test does not know fails it, so a promise added to REFERENCE needs its check here.

  promises_test.py --bin build/release/apibrm [--src SOURCE_DIR]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

PENDULUM = "experiments/configs/inverted_pendulum_online.toml"
GRID = ["--set", "evaluation.grid_low=[-1,-1]", "--set", "evaluation.grid_high=[1,1]"]

# A fragment of the row or item → [(arguments, text stderr must hold)]. {src}: the source tree.
LIMITS = {
    "any integer config key or integer flag": [(["run", "--set", "sampling.episodes=2000000000", "--out", "o"], "sampling.episodes")],
    "samples of a data set": [(["run", "--set", "sampling.episodes=100000", "--set", "sampling.steps=10000", "--out", "o"], "1e8")],
    "a LIBSVM feature index": [(["svr", "big.svm", "--model", "o"], "feature index")],
    "grid nodes": [(["run", "{src}/" + PENDULUM, *GRID, "--set", "evaluation.grid_counts=[10000,10000]", "--out", "o"], "evaluation.grid_counts")],
    "evaluation episodes of one score": [(["run", "{src}/" + PENDULUM, *GRID, "--set", "evaluation.grid_counts=[1000,1000]",
                                           "--set", "evaluation.runs=100", "--out", "o"], "evaluation.runs")],
    "a seed (`--seeds`": [(["sweep", "--grid", "svr.C=1,2", "--seeds", s, "--out", "o"], "--seeds") for s in ("1x", "1.9", "1e3", "-1")],
    "a folder name (`--out`": [(["run", "--out", "a" * 300], "NAME_MAX"), (["run", "--set", 'experiment.name=".x"', "--out", "o"], "experiment.name")],
    "a dense matrix built from a file": [(["svr", "-t", "0", "dense.svm", "--model", "o"], "1e9 dense entries")],
}
REFUSED = {
    "without `grid_low`": [(["run", "{src}/" + PENDULUM, "--set", "evaluation.grid_counts=[3,3]", "--out", "o"], "grid_low"),
                           (["run", "{src}/" + PENDULUM, "--set", "output.slice_counts=[3,3]", "--out", "o"], "slice_low")],
    "a `--grid` whose values parse to the same": [(["sweep", "--grid", "svr.C=1,1.0,1e0", "--seeds", "1", "--out", "o"], "same config")],
    "a folder or another non-regular file": [(["run", "folder", "--out", "o"], "a folder, not a file"),
                                             (["evaluate", "folder", "--out", "o"], "a folder, not a file")],
    "`--out` that is empty": [(["run", "--out", name], "--out") for name in ("", ".", "..", "/")],
    "`--overwrite` or": [(["run", "--out", "afile", "--overwrite"], "not an apibrm output folder"),
                         (["run", "--out", "nonrun", "--overwrite"], "not an apibrm output folder"),
                         (["run", "--resume", "nonrun"], "nonrun"), (["run", "--resume", "afile"], "afile")],
}


def section(reference):
    return reference[reference.index("## Errors, limits and fuzzing"):reference.index("### Durability")]


def limit_rows(text):
    table = text[text.index("**Limits**"):text.index("**Other inputs refused**")]
    return [row.split("|")[1].strip() for row in table.split("\n") if row.startswith("| ") and not row.startswith("| size")]


def refused_items(text):
    para = text[text.index("**Other inputs refused**"):]
    para = para[para.index(":") + 1:para.index("\n\n")]
    return [item.strip() for item in para.replace("\n", " ").split(";") if item.strip()]


def fixtures(work):
    with open(os.path.join(work, "big.svm"), "w") as f:
        f.write("1 2000000:1\n2 1:1\n")
    with open(os.path.join(work, "dense.svm"), "w") as f:
        f.write("1 1000000:1\n" * 1100)
    os.makedirs(os.path.join(work, "folder"))
    open(os.path.join(work, "afile"), "w").close()
    os.makedirs(os.path.join(work, "nonrun"))
    open(os.path.join(work, "nonrun", "x"), "w").close()


def check(binary, src, work, args, needle):
    args = [a.replace("{src}", src) for a in args]
    before = sorted(os.listdir(work))
    r = subprocess.run([binary, *args], cwd=work, capture_output=True, text=True, timeout=120)
    lines = r.stderr.strip().split("\n")
    problems = []
    if r.returncode != 2:
        problems.append(f"exit {r.returncode}, not 2")
    if len(lines) != 1 or needle not in lines[0]:
        problems.append(f"stderr {r.stderr.strip()[:160]!r} is not one line naming {needle!r}")
    if sorted(os.listdir(work)) != before:
        problems.append(f"left {sorted(set(os.listdir(work)) - set(before))}")
    return problems


def walk(kind, items, table, binary, src, work):
    failures, checked = [], 0
    for item in items:
        keys = [k for k in table if k in item]
        if len(keys) != 1:
            failures.append(f"{kind} {item[:70]!r}: {'no check' if not keys else 'two checks'} in promises_test.py")
            continue
        for args, needle in table[keys[0]]:
            checked += 1
            for p in check(binary, src, work, args, needle):
                failures.append(f"{kind} {item[:50]!r}: apibrm {' '.join(args)[:80]}: {p}")
    return failures, checked


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
    a = ap.parse_args()
    text = section(open(os.path.join(a.src, "docs", "REFERENCE.md"), encoding="utf-8").read())
    with tempfile.TemporaryDirectory() as work:
        fixtures(work)
        f1, n1 = walk("limit", limit_rows(text), LIMITS, os.path.abspath(a.bin), os.path.abspath(a.src), work)
        f2, n2 = walk("refused", refused_items(text), REFUSED, os.path.abspath(a.bin), os.path.abspath(a.src), work)
    for f in f1 + f2:
        print("promises_test: " + f)
    print(f"promises_test: {len(limit_rows(text))} limits and {len(refused_items(text))} refused inputs of REFERENCE, "
          f"{n1 + n2} commands, {len(f1 + f2)} broken promises")
    return 1 if f1 + f2 else 0


if __name__ == "__main__":
    sys.exit(main())
