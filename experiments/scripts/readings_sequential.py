#!/usr/bin/python3
"""The readings matrix's undecided Chapter 5 cells continued sequentially (docs/RESULTS.md §5).

A reading's verdict on a threshold claim (the pendulum, cart-pole and bicycle balancing, the car's
and the bicycle's goal: `apibrm check claims --thresholds`) is undecided when the interval over its
seeds holds the threshold; on a comparative claim (`check claims --comparisons`) when the interval
of its paired difference with the baseline holds 0. For each such (reading, config) of the recorded matrix whose runs cost
under --max-run-s on average (the recorded wall times), the seeds continue in looks of 10, 20 and
40: the recorded seeds 1-10 are the first look, then seeds 201-210 and 211-230, which no other
study of the project uses (the readings 1-10, the grid search's screening 1-3 and confirmation
11-20 and 101-130, the solver studies 21-30, 41-43, 51-60). The correction for looking three
times is the betting confidence sequence over the metric's range [0, 1]
(theory_checks/sequential_confirmation.h), valid for 0/1 and bimodal outcomes, and for a paired
difference a Bonferroni t (level 1 − α/3 at each look); the ledger judges
such a reading at its looks (RESULTS/READING/CONFIG.sequential.json holds the plan) and says at
which look it was decided, or what the cap could detect. After each look the ledger is asked
again, and the next look runs only while it is pending.

Each look is one continuous_seeds.py (an `apibrm sweep` of its seeds, resumable) under --work;
its rows are appended to RESULTS/READING/CONFIG.seeds.csv in seed order and summary.md is rewritten
from all of them (both atomically), so an interrupted study resumes from what was recorded. For a comparative cell the baseline runs on the same seeds (`apibrm
compare`, with the recorded table's --set: COMPARE_SETS) and its rows are appended to
RESULTS/comparisons/CONFIG.comparison.csv; its first call remakes one recorded seed and stops unless
that seed's score is the recorded one to the last digit (the table's conditions are reproduced).

usage: readings_sequential.py --bin build/release/apibrm [--jobs 2] [--max-run-s 300] [--configs A,B] [--print]
                              [--results docs/results] [--work /tmp/readings_sequential]
"""
import argparse
import csv
import io
import json
import os
import subprocess
import sys
import tempfile

from continuous_seeds import summary_text, write_seeds
from study_common import write_atomic
from readings_study import HERE, REFERENCE, ROOT, configs_of, reading_sets, stem

SEEDS = list(range(1, 11)) + list(range(201, 231))
PLAN = {"looks": [10, 20, 40], "error_rate": 0.05, "correction": "betting", "metric_range": [0, 1]}
# The --set of the recorded comparison tables (docs/RESULTS.md §6) beyond the config's own.
COMPARE_SETS = {"offline/inverted_pendulum_lagoudakis_parr": ["output.trajectory_start=[0,0]"]}


def claim_table(binary, rec, flag):
    """The rows of `apibrm check claims --thresholds` or `--comparisons`, split at the tabs."""
    out = subprocess.run([binary, "check", "claims", flag, "--recorded", rec], capture_output=True, text=True, check=True, cwd=ROOT).stdout
    return [line.split("\t") for line in out.splitlines() if line]


def ledger(binary, results):
    """The claims it continues {claim: (config, baseline or None)} and {(claim, reading): (verdict,
    numbers)} of the recorded ledger."""
    rec = os.path.relpath(results, ROOT)
    claims = {row[0]: (row[1], None) for row in claim_table(binary, rec, "--thresholds")}
    claims.update({row[0]: (row[1], row[3]) for row in claim_table(binary, rec, "--comparisons")})
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([binary, "check", "claims", "--recorded", rec, "--out", os.path.join(tmp, "c")], check=True,
                       stdout=subprocess.DEVNULL, cwd=ROOT)
        with open(os.path.join(tmp, "c", "claims_by_reading.csv"), newline="") as f:
            verdicts = {(r["claim"], r["reading"]): (r["verdict"], r["numbers"]) for r in csv.DictReader(f)}
    return claims, verdicts


def config_key(reading, name):
    """The readings study's config (offline/... included) whose file stem is `name`."""
    for key in configs_of(reading):
        if stem(key) == name:
            return key
    return None


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def candidates(args, claims, verdicts):
    """The undecided (claim, reading, config) cells of the matrix, with the reason a cell is left out."""
    out, left = [], []
    for (claim, reading), (verdict, _) in sorted(verdicts.items()):
        if claim not in claims or verdict != "undecided" or reading == REFERENCE or reading.startswith("tuned"):
            continue
        key = config_key(reading, claims[claim][0])
        seeds_csv = os.path.join(args.results, "readings", reading, f"{claims[claim][0]}.seeds.csv")
        if key is None or not os.path.exists(seeds_csv):
            continue
        walls = [float(r["wall_s"]) for r in read_rows(seeds_csv) if r.get("wall_s")]
        cost = sum(walls) / len(walls) if walls else float("inf")
        (out if cost < args.max_run_s else left).append((claim, reading, key, cost, claims[claim][1]))
    return out, left


def run_look(args, reading, key, seeds):
    """continuous_seeds.py on `seeds` (one range) with the reading's switches; its rows."""
    work = os.path.join(args.work, reading, stem(key) + f".{seeds[0]}-{seeds[-1]}")
    cmd = [sys.executable, os.path.join(HERE, "continuous_seeds.py"), "--bin", args.bin,
           "--config", os.path.join(ROOT, "experiments", "configs", key + ".toml"),
           "--seeds", f"{seeds[0]}-{seeds[-1]}", "--jobs", str(args.jobs), "--out", work]
    for s in reading_sets(reading) + configs_of(reading)[key]:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return read_rows(os.path.join(work, "seeds.csv"))


def continue_cell(args, claim, reading, key, claims):
    """The looks of one cell until the ledger decides it or the cap is reached. Every baseline a
    comparative claim on the config pairs with runs on the new seeds too: the plan judges all the
    reading's rows of the config, so none is left pending for want of a baseline seed."""
    baselines = sorted({b for config, b in claims.values() if b and config == stem(key)})
    folder = os.path.join(args.results, "readings", reading)
    seeds_csv = os.path.join(folder, f"{stem(key)}.seeds.csv")
    plan_json = os.path.join(folder, f"{stem(key)}.sequential.json")
    rows = read_rows(seeds_csv)
    have = [int(r["seed"]) for r in rows]
    if have != SEEDS[:len(have)]:
        sys.exit(f"readings_sequential.py: {seeds_csv}: seeds {have} are not a prefix of the plan's {SEEDS[0]}-10, 201-230")
    write_atomic(plan_json, json.dumps(dict(PLAN, seeds="1-10,201-230", claim=claim), indent=2) + "\n")
    for look in PLAN["looks"]:
        if len(rows) < look:
            batch = SEEDS[len(rows):look]
            print(f"== {claim} / {reading}: seeds {batch[0]}-{batch[-1]}", flush=True)
            for baseline in baselines:
                add_baseline(args, key, baseline, batch)
            rows += run_look(args, reading, key, batch)
            write_seeds(seeds_csv, rows)
            text = summary_text(stem(key), seeds_text(rows), reading_sets(reading) + configs_of(reading)[key], rows)
            write_atomic(os.path.join(folder, f"{stem(key)}.summary.md"), text)
        verdict, numbers = ledger(args.bin, args.results)[1][(claim, reading)]
        if "pending" not in numbers:
            break
    print(f"== {claim} / {reading}: {verdict} at {len(rows)} seeds: {numbers}", flush=True)


def add_baseline(args, key, baseline, seeds):
    """The baseline's rows of `seeds` appended to the recorded comparison table (seeds it has are
    not made again); the first call also remakes its first recorded seed and checks its score."""
    table = os.path.join(args.results, "comparisons", f"{stem(key)}.comparison.csv")
    with open(table, newline="") as f:
        text = f.read()
    recorded = [r for r in csv.DictReader(io.StringIO(text)) if r["algorithm"] == baseline]
    have = {int(r["seed"]) for r in recorded}
    missing = [x for x in seeds if x not in have]
    if not missing:
        return
    probe = [] if (key, baseline) in args.probed else [int(recorded[0]["seed"])]
    out = os.path.join(args.work, "compare", stem(key) + f".{missing[0]}-{missing[-1]}")
    cmd = [args.bin, "compare", os.path.join(ROOT, "experiments", "configs", key + ".toml"), "--algorithms", baseline,
           "--seeds", ",".join(str(x) for x in probe + missing), "--out", out, "--overwrite"]
    for s in COMPARE_SETS.get(key, []):
        cmd += ["--set", s]
    print(f"== {baseline} on {stem(key)}: seeds {missing[0]}-{missing[-1]}", flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=dict(os.environ, APIBRM_NO_PROGRESS="1"))
    with open(os.path.join(out, "comparison.csv")) as f:
        made = f.read().splitlines()
    rows = list(csv.DictReader(io.StringIO("\n".join(made))))
    if made[0] != text.splitlines()[0]:
        sys.exit(f"readings_sequential.py: {table}: its columns differ from apibrm compare's")
    for r in rows:
        if probe and int(r["seed"]) == probe[0] and r["score"] != recorded[0]["score"]:
            sys.exit(f"readings_sequential.py: {baseline} seed {probe[0]} scores {r['score']}, the recorded table "
                     f"{recorded[0]['score']}: the table's conditions are not reproduced (COMPARE_SETS)")
    args.probed.add((key, baseline))
    lines = [line for line, r in zip(made[1:], rows) if int(r["seed"]) in missing]
    write_atomic(table, text.rstrip("\n") + "\n" + "\n".join(lines) + "\n")


def seeds_text(rows):
    """'1-10, 201-220' for the rows' seeds."""
    seeds = [int(r["seed"]) for r in rows]
    parts, start = [], seeds[0]
    for a, b in zip(seeds, seeds[1:] + [None]):
        if b != a + 1:
            parts.append(f"{start}-{a}" if a != start else f"{a}")
            start = b
    return ", ".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--max-run-s", type=float, default=300.0, help="continue only the cells whose runs cost less on average")
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results"))
    ap.add_argument("--work", default="/tmp/readings_sequential")
    ap.add_argument("--configs", default="", help="continue only the cells of these configs (file stems, comma-separated)")
    ap.add_argument("--print", action="store_true", help="list the cells it would continue, and those it leaves out, and run nothing")
    args = ap.parse_args()
    args.bin = os.path.abspath(args.bin)
    args.results = os.path.abspath(args.results)
    args.probed = set()  # (config, baseline) whose recorded table add_baseline has reproduced
    claims, verdicts = ledger(args.bin, args.results)
    todo, left = candidates(args, claims, verdicts)
    if args.configs:
        keep = set(args.configs.split(","))
        todo, left = [c for c in todo if stem(c[2]) in keep], [c for c in left if stem(c[2]) in keep]
    for claim, reading, key, cost, _ in todo:
        print(f"continue\t{claim}\t{reading}\t{key}\t{cost:.0f} s a run")
    for claim, reading, key, cost, _ in left:
        print(f"left out\t{claim}\t{reading}\t{key}\t{cost:.0f} s a run (at least --max-run-s {args.max_run_s:g})")
    if args.print:
        return
    for claim, reading, key, _, _ in todo:
        continue_cell(args, claim, reading, key, claims)


if __name__ == "__main__":
    main()
