#!/usr/bin/python3
"""`apibrm check coverage --replications` and experiments/scripts/replication_spread.py, small: the
replications.csv rows are reps × parameters per case and n, their covered flags give coverage.csv's
coverage, the script prints one line per (case, parameter, n) with that coverage and, on a capacity
case, the intervals' standard error and kind; without the flag no replications.csv; a file that is
not a replications.csv is refused with exit 2.

usage: replication_spread_test.py --bin build/release/apibrm --work DIR
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "scripts", "replication_spread.py")


def coverage(a, out, *extra):
    subprocess.run([a.bin, "check", "coverage", "--seed", "5", "--out", out, *extra], capture_output=True, check=True)
    with open(os.path.join(out, "coverage.csv"), newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    out = os.path.join(a.work, "residual")
    rows = coverage(a, out, "--estimator", "residual", "--n", "100,200", "--reps", "4", "--replications")
    with open(os.path.join(out, "replications.csv"), newline="") as f:
        each = list(csv.DictReader(f))
    assert len(each) == 4 * len(rows), (len(each), len(rows))
    for r in rows:
        mine = [d for d in each if d["parameter"] == r["parameter"] and d["n"] == r["n"]]
        assert sum(d["covered"] == "1" for d in mine) / 4 == float(r["coverage"]), (r, mine)
    lines = subprocess.run([sys.executable, SCRIPT, os.path.join(out, "replications.csv")], capture_output=True, text=True,
                           check=True).stdout.splitlines()
    assert len(lines) == 1 + len(rows) and lines[0].startswith("estimator\tcase"), lines
    for line, r in zip(lines[1:], rows):
        cells = line.split("\t")
        assert cells[2] == r["parameter"] and cells[3] == r["n"] and float(cells[5]) == float(r["coverage"]), (line, r)
    cap = os.path.join(a.work, "capacity")
    coverage(a, cap, "--estimator", "capacity", "--case", "Fourier kernel b = 3", "--n", "2048", "--reps", "2", "--replications")
    line = subprocess.run([sys.executable, SCRIPT, os.path.join(cap, "replications.csv")], capture_output=True, text=True,
                          check=True).stdout.splitlines()[1].split("\t")
    assert float(line[8]) > 0 and float(line[9]) > 0 and ("jackknife" in line[12] or "conservative" in line[12]), line
    plain = os.path.join(a.work, "plain")
    coverage(a, plain, "--estimator", "residual", "--n", "100", "--reps", "2")
    assert not os.path.exists(os.path.join(plain, "replications.csv")), "replications.csv without --replications"
    bad = subprocess.run([sys.executable, SCRIPT, os.path.join(plain, "coverage.csv")], capture_output=True, text=True)
    assert bad.returncode == 2 and "not a replications.csv" in bad.stderr, bad.stderr
    print("replication_spread_test.py: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
