#!/usr/bin/env python3
"""`apibrm check capacity` at growing n on a shipped config: wall time and peak memory of the effective
dimension (a pivoted Cholesky factor, rows on demand) against the window fit's dense n x n eigenproblem
at the sizes the dense one still fits, in the same run, as ratios (README, "Speed and memory").
    python3 bench/capacity_scaling.py --bin build/release/apibrm
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "experiments", "configs", "checks", "inverted_pendulum_rate.toml")


# Runs the command in a fresh interpreter, which prints its only child's peak resident set (KiB).
PEAK = "import resource, subprocess, sys; subprocess.run(sys.argv[1:], check=True, capture_output=True); " \
       "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)"


def measure(binary, work, method, n, threads):
    """(seconds, peak resident MB, the base kernel's fit row) of one check."""
    out = os.path.join(work, f"{method}-{n}")
    t0 = time.perf_counter()
    peak = subprocess.run([sys.executable, "-c", PEAK, binary, "check", "capacity", CONFIG, "--method", method, "--n", str(n),
                           "--replicates", "0", "--threads", str(threads), "--out", out], check=True, capture_output=True, text=True).stdout
    seconds = time.perf_counter() - t0
    with open(os.path.join(out, "capacity_fit.csv")) as f:
        row = next(r for r in csv.DictReader(f) if r["kernel"] == "base")
    return seconds, int(peak) / 1024, row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True, help="the apibrm binary")
    ap.add_argument("--dense-n", default="1000,2000,4000", help="sizes run with both methods")
    ap.add_argument("--n", default="10000,30000,100000", help="sizes run with the effective dimension only")
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args()
    print("method               n        seconds   peak MB   alpha     verdict")
    with tempfile.TemporaryDirectory() as work:
        for n in [int(v) for v in args.dense_n.split(",")]:
            ts, ms, row_s = measure(args.bin, work, "effective-dimension", n, args.threads)
            td, md, row_d = measure(args.bin, work, "window", n, args.threads)
            print(f"effective-dimension  {n:<8d} {ts:8.2f}  {ms:8.0f}  {row_s['alpha']:.8s}  {row_s['capacity_verdict']}")
            print(f"window (dense)       {n:<8d} {td:8.2f}  {md:8.0f}  {row_d['alpha']:.8s}  (time ratio dense/effective {td / ts:.1f})")
        for n in [int(v) for v in args.n.split(",")]:
            t, m, row = measure(args.bin, work, "effective-dimension", n, args.threads)
            print(f"effective-dimension  {n:<8d} {t:8.2f}  {m:8.0f}  {row['alpha']:.8s}  {row['capacity_verdict']}  (rank {row['factor_rank']})")


if __name__ == "__main__":
    sys.exit(main())
