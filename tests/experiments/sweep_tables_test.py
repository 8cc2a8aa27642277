#!/usr/bin/env python3
"""experiments/scripts/sweep_tables.py on a copy of the recorded tables with known changes: a chosen
cell's confirmation seed that timed out is named beside its mean (which leaves it out), and a sweep
with a pending run says its CPU hours are "so far" (a complete one, "confirmation included")."""
import csv
import os
import shutil
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "experiments", "scripts"))
import sweep_tables  # noqa: E402


def rewrite(path, change):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    fields = list(rows[0].keys())
    for r in rows:
        change(r)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        results = os.path.join(tmp, "results")
        shutil.copytree(os.path.join(ROOT, "docs", "results"), results)
        text, _ = sweep_tables.section("pendulum", results)
        assert "confirmation included" in text and "so far" not in text, text
        assert "timed out or failed" not in text, text
        sweep = os.path.join(results, "sweeps", "pendulum", "sweep.csv")
        with open(sweep, newline="") as f:  # the chosen cell's confirmation seeds (10, or 40 after the sequential looks)
            chosen = {r["seed"] for r in csv.DictReader(f) if r["phase"] == "confirm" and "sigma=1+svr.C=10+svr.epsilon=0.1/" in r["folder"]}

        def lose_seed_13(r):
            if r["phase"] == "confirm" and r["seed"] == "13":
                r["status"], r["error"], r["survived_fraction"] = "timeout", "timeout: killed after 900 s", ""
        rewrite(sweep, lose_seed_13)
        text, _ = sweep_tables.section("pendulum", results)
        assert f"(1 of {len(chosen)} seeds timed out or failed: seed 13)" in text, text
        assert f"(n = {len(chosen) - 1})" in text, text

        def pend(r):
            if r["phase"] == "screen" and r["seed"] == "1":
                r["status"] = "pending"
        rewrite(sweep, pend)
        text, _ = sweep_tables.section("pendulum", results)
        assert "CPU hours so far" in text, text
    print("sweep_tables_test: ok")


if __name__ == "__main__":
    main()
