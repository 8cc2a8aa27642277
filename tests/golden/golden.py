#!/usr/bin/env python3
"""Behaviour lock: runs a fixed list of apibrm commands and compares what they write with a recorded
set (tests/golden/expected.txt). It was recorded before the architecture refactoring with the binary
of 96b0acb; it is re-recorded only for an intended change of outputs, named in the commit.

Every command runs in its own folder under --work. Each output file is normalised before hashing:
CSV files lose their `wall_s` column (a timing); manifest.json loses `timings` and `peak_memory_kb`
(the source path, wherever it appears in any file, becomes "$SRC"). Nothing else is exempt. A command that
writes no file (check mixing-calibration) has its stdout compared.

  golden.py --bin APIBRM --src SOURCE_DIR --work DIR --record tests/golden/expected.txt
  golden.py --bin APIBRM --src SOURCE_DIR --work DIR --compare tests/golden/expected.txt
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys

# Smoke overrides of the continuous configs (the same as tests/experiments/smoke_run.sh).
SMOKE = ["--set", "online.steps=200", "--set", "online.explore_end_step=100", "--set", "online.growth_period=50",
         "--set", "evaluation.runs=2", "--set", "evaluation.max_steps=50", "--set", "evaluation.every=100",
         "--set", "output.trajectory_steps=100", "--set", "output.snapshot_times=[1,5]"]
CHAIN_WALK = ["chain_walk_8", "chain_walk_8_growth", "chain_walk_8_online"]
CONTINUOUS = ["inverted_pendulum_online", "inverted_pendulum_growth", "cart_pole_online", "cart_pole_growth",
              "car_on_hill_online", "car_on_hill_online_local", "car_on_hill_growth", "bicycle_balance_online",
              "bicycle_balance_growth", "bicycle_ride_online", "bicycle_ride_growth"]
STDOUT_COMPARED = {"check_mixing_calibration"}
SVR_DATA = "1.5 1:0.1 2:0.2\n0.5 1:0.4 2:0.1\n-0.3 1:0.9 2:0.7\n2.0 1:0.3 2:0.8\n"


def commands(src):
    cfg = lambda name: os.path.join(src, "experiments", "configs", name + ".toml")
    pend = os.path.join(src, "experiments", "configs", "checks", "inverted_pendulum_rate.toml")
    mix = os.path.join(src, "tests", "golden", "ar1.csv")
    out = [("run_default", ["run", "--out", "o"])]
    out += [("run_" + n, ["run", cfg(n), "--out", "o"]) for n in CHAIN_WALK]
    out += [("run_incremental", ["run", "--set", "api.solver=incremental", "--out", "o"])]
    out += [("smoke_" + n, ["run", cfg(n)] + SMOKE + ["--out", "o"]) for n in CONTINUOUS]
    out += [
        ("check_mixing", ["check", "mixing", "--input", mix, "--columns", "x", "--max-lag", "4", "--bootstrap", "20",
                          "--out", "o"]),
        ("check_bound", ["check", "bound", "--max-k", "3", "--out", "o"]),
        ("check_rate", ["check", "rate", "--n-min", "40", "--n-max", "160", "--reps", "3", "--bootstrap", "50",
                        "--out", "o"]),
        ("check_rate_pendulum", ["check", "rate", pend, "--set", "api.iterations=2", "--reference-box",
                                 "-1.5708:1.5708,-12.57:12.57", "--reference-nodes", "11", "--loss-states", "5",
                                 "--loss-rollouts", "2", "--n-min", "40", "--n-max", "80", "--reps", "2",
                                 "--points", "50", "--bootstrap", "20", "--out", "o"]),
        ("check_capacity", ["check", "capacity", "--n", "200", "--out", "o"]),
        ("check_capacity_window", ["check", "capacity", "--method", "window", "--n", "200", "--replicates", "5", "--out", "o"]),
        ("check_truth", ["check", "truth", os.path.join(src, "experiments", "configs", "checks", "circle.toml"), "--max-lag", "8",
                         "--grid", "50", "--out", "o"]),
        ("check_concentrability", ["check", "concentrability", pend, "--policy", "greedy", "--m-max", "3",
                                   "--trajectories", "500", "--nu-samples", "2000", "--bins", "1,4", "--out", "o"]),
        # Without recorded studies: the readings matrix grows as studies arrive; the exact rows are compared.
        ("check_claims", ["check", "claims", "--recorded", os.path.join(src, "tests", "golden", "no_recorded_studies"), "--out", "o"]),
        ("svr", ["svr", "train.txt", "-s", "3", "-t", "2", "-c", "10", "-p", "0.01", "-g", "0.5", "--model",
                 "o/train.model"]),
        ("svr_readme", ["svr", "train.txt", "-s", "3", "-t", "2", "-c", "10", "-p", "0.01", "--model", "o/data.model"]),
        # writes no file: its stdout (a Markdown table) is compared
        ("check_mixing_calibration", ["check", "mixing-calibration", "--max-n", "10000"]),
    ]
    return out


def normalise(path, src):
    with open(path, "rb") as f:
        data = f.read().replace(src.encode(), b"$SRC")
    name = os.path.basename(path)
    if name.endswith(".json"):
        m = json.loads(data)
        m.pop("timings", None)
        m.pop("peak_memory_kb", None)
        return json.dumps(m, sort_keys=True).encode()
    if name.endswith(".csv"):
        lines = data.decode().split("\n")
        header = lines[0].split(",")
        if "wall_s" in header:
            k = header.index("wall_s")
            lines = [",".join(c for i, c in enumerate(l.split(",")) if i != k) if l else l for l in lines]
        return "\n".join(lines).encode()
    return data


def run_all(binary, src, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    digests = {}
    for name, args in commands(src):
        folder = os.path.join(work, name)
        os.makedirs(folder)
        if name.startswith("svr"):
            os.makedirs(os.path.join(folder, "o"))
            with open(os.path.join(folder, "train.txt"), "w") as f:
                f.write(SVR_DATA)
        r = subprocess.run([binary] + args, cwd=folder, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"golden: {name}: exit {r.returncode}: {r.stderr.strip()}")
        with open(os.path.join(folder, "stdout.txt"), "w") as f:  # kept for reading, not compared
            f.write(r.stdout)
        outdir = os.path.join(folder, "o")
        if name in STDOUT_COMPARED:
            digests[name + "/stdout"] = hashlib.sha256(r.stdout.encode()).hexdigest()
        for root, _, files in os.walk(outdir):
            for f in sorted(files):
                p = os.path.join(root, f)
                key = name + "/" + os.path.relpath(p, outdir)
                digests[key] = hashlib.sha256(normalise(p, src)).hexdigest()
    return digests


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--work", required=True)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--record")
    g.add_argument("--compare")
    a = ap.parse_args()
    src = os.path.abspath(a.src)
    digests = run_all(os.path.abspath(a.bin), src, os.path.abspath(a.work))
    if a.record:
        with open(a.record, "w") as f:
            for k in sorted(digests):
                f.write(f"{digests[k]}  {k}\n")
        print(f"golden: recorded {len(digests)} files in {a.record}")
        return
    expected = {}
    with open(a.compare) as f:
        for line in f:
            h, k = line.split()
            expected[k] = h
    bad = sorted(k for k in set(expected) | set(digests) if expected.get(k) != digests.get(k))
    for k in bad:
        what = "missing" if k not in digests else "new" if k not in expected else "differs"
        print(f"golden: {k}: {what}")
    if bad:
        sys.exit(f"golden: {len(bad)} of {len(expected)} files changed")
    print(f"golden: all {len(expected)} files identical")


if __name__ == "__main__":
    main()
