#!/usr/bin/python3
"""Seed study of offline API-BRMe on the thesis' 8-state chain walk (docs/RESULTS.md §1).

Runs `apibrm run` for every seed and both formulations (merged_sa, per_transition), then prints
and writes (seeds.csv, summary.md) how many seeds give exactly RRRRLLLL, the distribution of the
loss max_s V*(s) - V^pi(s), and of max |Q^ - Q^pi^|.

usage: chain_walk_seeds.py --bin build/release/apibrm [--seeds 1-20] [--out DIR] [--set k=v ...]
"""
import argparse
import csv
import json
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
    args = ap.parse_args()
    seeds = parse_seeds(args.seeds)
    out = args.out or tempfile.mkdtemp(prefix="chain_walk_seeds_")
    os.makedirs(out, exist_ok=True)
    rows = []
    for form in ("merged_sa", "per_transition"):
        for seed in seeds:
            run_dir = os.path.join(out, f"{form}-seed{seed}")
            cmd = [args.bin, "run", "--seed", str(seed), "--set", f"api.formulation={form}", "--out", run_dir, "--overwrite"]
            for s in args.set:
                cmd += ["--set", s]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            with open(os.path.join(run_dir, "manifest.json")) as f:
                r = json.load(f)["results"]
            rows.append({"formulation": form, "seed": seed, "policy": r["learned_policy"],
                         "optimal": r["optimal_policy"], "loss": max(0.0, r["loss"]),
                         "max_abs_q_error": r["max_abs_q_error"], "n_support": r["n_support_last"],
                         "samples": r["samples_last"]})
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
