#!/usr/bin/python3
"""experiments/scripts/parameter_study.py --print: the sweeps' commands, and with --sequential each
set-up's confirmation continued in the stated batches against its claim's threshold as the ledger
gives it (`apibrm check claims --thresholds`); a set-up whose metric has no threshold claim is said
to be skipped; the later seeds (101-130) are used by no recorded study under docs/results but the
sweeps' own confirmations (and the baselines run on those seeds to pair with them). experiments/scripts/readings_sequential.py --print: the readings' undecided
threshold cells it continues are those whose runs cost under --max-run-s, and its seeds (201-230)
appear only in the readings it continued (those with a CONFIG.sequential.json).

usage: parameter_study_test.py --bin build/release/apibrm
"""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "experiments", "scripts", "parameter_study.py")


def recorded_seeds():
    """(file, seed, phase) of every recorded run under docs/results that names its seed."""
    for folder, _, files in os.walk(os.path.join(ROOT, "docs", "results")):
        for name in files:
            if not name.endswith(".csv"):
                continue
            path = os.path.join(folder, name)
            with open(path, newline="") as f:
                for row in csv.DictReader(f):
                    seed = row.get("seed", "")
                    if seed and seed.isdigit():
                        yield os.path.relpath(path, ROOT), int(seed), row.get("phase", "")


def check_readings_sequential(a):
    script = os.path.join(ROOT, "experiments", "scripts", "readings_sequential.py")
    out = subprocess.run([sys.executable, script, "--bin", a.bin, "--print", "--max-run-s", "60"], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    for line in out:
        kind, claim, reading, config, cost = line.split("\t")
        seconds = float(cost.split()[0])
        assert (kind == "continue") == (seconds < 60), line
    later = set(range(201, 231))
    for where, seed, _ in recorded_seeds():
        if seed in later:
            stem = where.removesuffix(".seeds.csv")
            assert where.endswith(".seeds.csv") and os.path.exists(os.path.join(ROOT, stem + ".sequential.json")), \
                f"{where}: seed {seed} is one of the readings' sequential seeds 201-230"
    sys.path.insert(0, os.path.dirname(script))
    from readings_sequential import seeds_text
    assert seeds_text([{"seed": s} for s in [1, 2, 3, 201, 202, 205]]) == "1-3, 201-202, 205"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    a = ap.parse_args()
    plain = subprocess.run([sys.executable, SCRIPT, "--bin", a.bin, "--print"], capture_output=True, text=True, check=True).stdout
    assert plain.count("--confirm-seeds 11-20 ") == 8 and "--confirm-looks" not in plain, plain
    seq = subprocess.run([sys.executable, SCRIPT, "--bin", a.bin, "--print", "--sequential"], capture_output=True, text=True,
                         check=True).stdout.splitlines()
    claims = subprocess.run([a.bin, "check", "claims", "--thresholds"], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    pendulum = [float(row.split("\t")[3]) for row in claims.splitlines() if row.split("\t")[1] == "inverted_pendulum_online"][0]
    commands = [line for line in seq if "sweep" in line]
    assert len(commands) == 7 and any("lagoudakis_parr: no Chapter 5 claim" in line for line in seq), seq
    first = commands[0]
    assert "inverted_pendulum_online.toml" in first and f"--threshold {pendulum:.12g} " in first, first
    for c in commands:
        assert "--confirm-seeds 11-20,101-130 --confirm-looks 10,20,40" in c and "--correction betting --metric-range 0:1" in c, c
    later = set(range(101, 131))  # SEQUENTIAL's seeds after the first look
    for where, seed, phase in recorded_seeds():
        in_sweeps = where.startswith(os.path.join("docs", "results", "sweeps"))
        assert seed not in later or (in_sweeps and (phase == "confirm" or where.endswith("baselines.comparison.csv"))), \
            f"{where}: seed {seed} ({phase}) is one of the sequential confirmation's seeds 101-130"
    assert "--retry-failed --timeout 3600" in commands[-1] and "--retry-failed" not in " ".join(commands[:-1]), commands
    check_readings_sequential(a)
    print("parameter_study_test.py: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
