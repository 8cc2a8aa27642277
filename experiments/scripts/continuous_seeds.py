#!/usr/bin/python3
"""Seed study of an online API-BRMe run on a continuous domain (thesis §5.6-5.9 claims).

Runs `apibrm sweep CONFIG --seeds LIST` (a sweep without a grid: every seed is the run folder of
`apibrm run CONFIG --seed S`, --jobs at a time, resumable: an interrupted study made again makes
only the missing seeds), reads its sweep.csv, and prints and writes (seeds.csv, summary.md) mean ±
95 % confidence half-width
(Student t over the seeds) of: the final score, balancing steps, survived and goal fractions over
the evaluation grid, the support-vector fraction |S ∪ E| / n and margin fraction |S| / n, whether
the final trajectory reached the goal, wall time and peak memory.

With --command reference it runs `apibrm reference CONFIG --seed S` for each seed instead: the reference
controller (grid value iteration or LQR) scored with the same grid, runs, caps and streams; the
quantities a reference does not have (support vectors, samples) are left empty.

usage: continuous_seeds.py --bin build/release/apibrm --config CONFIG
                           [--seeds 1-10] [--jobs 2] [--out DIR] [--set k=v ...] [--reuse]
                           [--command run|reference]
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "paper_figures"))
from figlib.stats import t975  # noqa: E402  (the one Python copy of the t quantiles)

FIELDS = [("score", "score"), ("balancing_steps", "balancing steps"), ("survived_fraction", "survived fraction"),
          ("goal_fraction", "goal fraction"), ("support_fraction_last", "support vectors / samples"),
          ("margin_fraction_last", "margin vectors (S) / samples"), ("trajectory_goal", "trajectory reached the goal"),
          ("trajectory_steps", "trajectory steps"), ("samples_last", "samples"), ("wall_s", "wall time (s)"),
          ("peak_memory_mb", "peak memory (MB)")]


def parse_seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def mean_ci(values):
    n = len(values)
    m = statistics.fmean(values)
    if n < 2:
        return m, float("nan")
    return m, t975(n - 1) * statistics.stdev(values) / math.sqrt(n)


def sweep_rows(args):
    """Every seed as one sweep without a grid; its sweep.csv rows as seeds.csv rows."""
    cmd = [args.bin, "sweep", args.config, "--seeds", args.seeds, "--jobs", str(max(1, args.jobs)), "--out", args.out]
    for s in args.set:
        cmd += ["--set", s]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, env=dict(os.environ, APIBRM_NO_PROGRESS="1")).returncode
    if rc not in (0, 3):  # 3: finished, with failed runs (reported below)
        sys.exit(f"the sweep exited {rc}")
    with open(os.path.join(args.out, "sweep.csv")) as f:
        runs = list(csv.DictReader(f))
    bad = [r for r in runs if r["status"] != "ok"]
    if bad:
        sys.exit(f"continuous_seeds.py: {bad[0]['folder']}: {bad[0]['status']}: {bad[0]['error']}")
    rows = []
    for r in runs:
        row = {"seed": int(r["seed"])}
        for key, _ in FIELDS:
            if key == "peak_memory_mb":
                row[key] = float(r["peak_memory_kb"]) / 1024.0 if r.get("peak_memory_kb") else ""
            else:
                row[key] = float(r[key]) if r.get(key, "") != "" else ""
        rows.append(row)
    return rows


def reference_one(args, seed):
    """`apibrm reference CONFIG --seed S` (not a learning run: the sweep does not make it)."""
    run_dir = os.path.join(args.out, f"seed{seed}")
    if not (args.reuse and os.path.exists(os.path.join(run_dir, "manifest.json"))):
        cmd = [args.bin, args.command, args.config, "--seed", str(seed), "--out", run_dir, "--overwrite"]
        # The seeds are the parallelism: each run gets its share of the cores (the files do not
        # depend on the thread count).
        cmd += ["--threads", str(max(1, (os.cpu_count() or 1) // max(1, args.jobs)))]
        for s in args.set:
            cmd += ["--set", s]
        env = dict(os.environ, APIBRM_NO_PROGRESS="1")
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    with open(os.path.join(run_dir, "manifest.json")) as f:
        m = json.load(f)
    row = {"seed": seed}
    for key, _ in FIELDS:
        if key == "wall_s":
            row[key] = m["timings"]["wall_s"] if "timings" in m else m["controller"]["build_s"]
        elif key == "peak_memory_mb":
            row[key] = m["peak_memory_kb"] / 1024.0 if "peak_memory_kb" in m else ""
        elif key not in m["results"]:
            row[key] = ""
        else:
            v = m["results"][key]
            row[key] = float(v) if not isinstance(v, bool) else (1.0 if v else 0.0)
    return row


def write_seeds(path, rows):
    """seeds.csv: one row per seed, written whole (a temporary file renamed over it)."""
    with open(path + ".tmp", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".tmp", path)


def summary_text(name, seeds_text, sets, rows):
    """summary.md: mean ± 95 % t half-width, min and max of every quantity over the rows' seeds."""
    lines = [f"{name}: {len(rows)} seeds ({seeds_text}){' with ' + ' '.join(sets) if sets else ''}", "",
             "| quantity | mean ± 95% CI | min | max |", "|---|---|---|---|"]
    for key, label in FIELDS:
        vals = [float(r[key]) for r in rows if r.get(key, "") != ""]
        if not vals:
            continue
        m, h = mean_ci(vals)
        lines.append(f"| {label} | {m:.4g} ± {h:.2g} | {min(vals):.4g} | {max(vals):.4g} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--out", default=None)
    ap.add_argument("--set", action="append", default=[], help="extra --set key=value for every run")
    ap.add_argument("--reuse", action="store_true",
                    help="reference: keep the runs whose manifest.json already exists in --out (the sweep of --command run always resumes)")
    ap.add_argument("--command", choices=["run", "reference"], default="run",
                    help="reference: score the reference controller instead of learning")
    args = ap.parse_args()
    seeds = parse_seeds(args.seeds)
    args.out = args.out or tempfile.mkdtemp(prefix="continuous_seeds_")
    os.makedirs(args.out, exist_ok=True)
    if args.command == "run":
        rows = sweep_rows(args)
    else:
        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            rows = list(pool.map(lambda s: reference_one(args, s), seeds))
    write_seeds(os.path.join(args.out, "seeds.csv"), rows)
    name = os.path.basename(args.config).removesuffix(".toml")
    text = summary_text(name, args.seeds, args.set, rows)
    with open(os.path.join(args.out, "summary.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)
    print(f"runs in {args.out}")


if __name__ == "__main__":
    main()
