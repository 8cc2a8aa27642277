#!/usr/bin/python3
"""Seed study of offline API-BRMe on the thesis' 8-state chain walk (docs/RESULTS.md §1).

Runs one `apibrm sweep` of the default config over both formulations (--grid api.formulation=
merged_sa,per_transition) and every seed, then prints and writes (seeds.csv, summary.md) how many
seeds give exactly RRRRLLLL, the distribution of the loss max_s V*(s) - V^pi(s), and of
max |Q^ - Q^pi^|. The sweep resumes: an interrupted study made again makes only the missing runs.

usage: chain_walk_seeds.py --bin build/release/apibrm [--seeds 1-20] [--out DIR] [--set k=v ...] [--jobs N]
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile


def parse_seeds(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--out", default=None)
    ap.add_argument("--set", action="append", default=[], help="extra --set key=value for every run")
    ap.add_argument("--jobs", type=int, default=0, help="runs at a time (0: every core)")
    args = ap.parse_args()
    seeds = parse_seeds(args.seeds)
    out = args.out or tempfile.mkdtemp(prefix="chain_walk_seeds_")
    os.makedirs(out, exist_ok=True)
    cmd = [args.bin, "sweep", "--grid", "api.formulation=merged_sa,per_transition", "--seeds", args.seeds,
           "--jobs", str(args.jobs), "--out", out]
    for s in args.set:
        cmd += ["--set", s]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
    if rc not in (0, 3):  # 3: finished, with failed runs (reported below)
        sys.exit(f"the sweep exited {rc}")
    with open(os.path.join(out, "sweep.csv")) as f:
        runs = list(csv.DictReader(f))
    bad = [r for r in runs if r["status"] != "ok"]
    if bad:
        sys.exit(f"chain_walk_seeds.py: {bad[0]['folder']}: {bad[0]['status']}: {bad[0]['error']}")
    rows = [{"formulation": r["api.formulation"], "seed": int(r["seed"]), "policy": r["learned_policy"],
             "optimal": r["optimal_policy"], "loss": max(0.0, float(r["loss"])),
             "max_abs_q_error": float(r["max_abs_q_error"]), "n_support": int(float(r["n_support_last"])),
             "samples": int(float(r["samples_last"]))} for r in runs]
    with open(os.path.join(out, "seeds.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    lines = [f"Seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} runs per formulation); extra settings: {args.set or 'none'}", "",
             "| formulation | exactly RRRRLLLL | loss <= 0.05 | loss min / median / max | max abs(Q^ - Q^pi^) median / max |",
             "|---|---|---|---|---|"]
    for form in ("merged_sa", "per_transition"):
        rs = [r for r in rows if r["formulation"] == form]
        loss = [r["loss"] for r in rs]
        err = [r["max_abs_q_error"] for r in rs]
        exact = sum(r["policy"] == "RRRRLLLL" for r in rs)
        good = sum(l <= 0.05 for l in loss)
        lines.append(f"| {form} | {exact}/{len(rs)} | {good}/{len(rs)} | {min(loss):.4f} / {statistics.median(loss):.4f} / "
                     f"{max(loss):.4f} | {statistics.median(err):.4f} / {max(err):.4f} |")
    others = sorted({(r["formulation"], r["policy"]) for r in rows if r["policy"] != "RRRRLLLL"})
    if others:
        lines += ["", "Other policies learned: " + ", ".join(f"{p} ({f})" for f, p in others)]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)
    sys.stdout.write(f"(runs and seeds.csv in {out})\n")


if __name__ == "__main__":
    main()
