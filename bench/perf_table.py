#!/usr/bin/python3
"""README's performance table, regenerated: every figure is a ratio against its anchor measured in
the same run of this script, as the median of --repeat runs that alternate between the two sides.

  apibrm svr / svm-train   whole commands on the same LIBSVM file (5-D Gaussian inputs,
                           y = sin(x1) + x2/2 - 0.3 x3 x4 + noise; -s 3 -t 2 -g 0.5 -c 1 -p 0.1),
                           wall time and peak memory (the child's ru_maxrss), at --svr-n sizes
  tolerance / exact        `apibrm run bicycle_balance_online` to --online-steps samples, no scores
                           but the final one, online.solver = tolerance (at each --tolerances) against
                           exact; the two runs' data streams part after the first policy refresh
  N threads / 1 thread     `apibrm evaluate` of a pendulum model (K1 reading, --eval-steps samples),
                           --threads 0 (every core) against --threads 1; the files must be identical

usage: perf_table.py --bin build/release/apibrm [--repeat 5] [--svr-n 5000 20000]
                     [--online-steps 2000] [--tolerances 1e-3 1e-2] [--eval-steps 3000] [--json OUT]
Needs svm-train (Debian's libsvm-tools). Prints a Markdown table; --json also writes every timing.
"""
import argparse
import filecmp
import json
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time


def measure(cmd):
    """Wall seconds and peak resident memory (MiB) of one command, its output discarded."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"perf_table: `{' '.join(cmd)}` failed: {err.strip()[-300:]}")
    return wall, usage.ru_maxrss / 1024.0


def alternate(ours, anchor, repeat, setup=None):
    """Medians of time and memory over `repeat` alternating runs of two command builders."""
    runs = {"ours": [], "anchor": []}
    for k in range(repeat):
        for side, build in (("ours", ours), ("anchor", anchor)) if k % 2 == 0 else (("anchor", anchor), ("ours", ours)):
            if setup:
                setup()
            runs[side].append(measure(build(k)))
    med = {s: (statistics.median(t for t, _ in r), statistics.median(m for _, m in r)) for s, r in runs.items()}
    return med, runs


def regression_file(path, n):
    rng = random.Random(1)
    with open(path, "w") as f:
        for _ in range(n):
            x = [rng.gauss(0, 1) for _ in range(5)]
            y = math.sin(x[0]) + 0.5 * x[1] - 0.3 * x[2] * x[3] + 0.1 * rng.gauss(0, 1)
            f.write(f"{y:.6f} " + " ".join(f"{i + 1}:{v:.6f}" for i, v in enumerate(x)) + "\n")


def svr_rows(args, work):
    rows = []
    flags = ["-s", "3", "-t", "2", "-g", "0.5", "-c", "1", "-p", "0.1"]
    for n in args.svr_n:
        data = os.path.join(work, f"svr{n}.txt")
        regression_file(data, n)
        med, runs = alternate(lambda k: [args.bin, "svr", data] + flags + ["--model", os.path.join(work, f"ours{n}_{k}.model")],
                              lambda k: ["svm-train"] + flags + [data, os.path.join(work, f"theirs{n}_{k}.model")], args.repeat)
        rows.append((f"`apibrm svr`, n = {n}, time", med["ours"][0], med["anchor"][0], "svm-train", runs))
        rows.append((f"`apibrm svr`, n = {n}, peak memory (MiB)", med["ours"][1], med["anchor"][1], "svm-train", None))
    return rows


def online_rows(args, work):
    rows = []
    cfg = os.path.join(args.src, "experiments/configs/bicycle_balance_online.toml")
    base = [args.bin, "run", cfg, "--set", f"online.steps={args.online_steps}", "--set", "evaluation.every=0", "--overwrite"]
    for tol in args.tolerances:
        med, runs = alternate(
            lambda k: base + ["--set", "online.solver=tolerance", "--set", f"online.tolerance={tol}", "--out", os.path.join(work, "tol")],
            lambda k: base + ["--out", os.path.join(work, "exact")], args.repeat_online)
        rows.append((f"bicycle, {args.online_steps} samples, tolerance {tol}, time", med["ours"][0], med["anchor"][0],
                     "exact solver", runs))
    return rows


def thread_rows(args, work):
    cfg = os.path.join(args.src, "experiments/configs/inverted_pendulum_online.toml")
    run = os.path.join(work, "pendulum")
    subprocess.run([args.bin, "run", cfg, "--set", f"online.steps={args.eval_steps}", "--set", "evaluation.every=0",
                    "--set", "svr.bias_coefficient=absorbing", "--out", run, "--overwrite"], check=True, stdout=subprocess.DEVNULL)
    model = os.path.join(run, "model.json")
    outs = {"ours": os.path.join(work, "eval_n"), "anchor": os.path.join(work, "eval_1")}
    med, runs = alternate(lambda k: [args.bin, "evaluate", model, "--threads", "0", "--out", outs["ours"], "--overwrite"],
                          lambda k: [args.bin, "evaluate", model, "--threads", "1", "--out", outs["anchor"], "--overwrite"],
                          args.repeat)
    if not filecmp.cmp(os.path.join(outs["ours"], "evaluation.csv"), os.path.join(outs["anchor"], "evaluation.csv"), shallow=False):
        sys.exit("perf_table: evaluation.csv differs between --threads 0 and --threads 1")
    return [(f"`apibrm evaluate`, pendulum Q̂ of {args.eval_steps} samples (K1), every core, time", med["ours"][0],
             med["anchor"][0], "1 thread", runs)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--src", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--repeat-online", type=int, default=3)
    ap.add_argument("--svr-n", type=int, nargs="*", default=[5000, 20000])
    ap.add_argument("--online-steps", type=int, default=2000)
    ap.add_argument("--tolerances", nargs="*", default=["1e-3", "1e-2"])
    ap.add_argument("--eval-steps", type=int, default=3000)
    ap.add_argument("--json")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="perf_table_")
    rows = svr_rows(args, work) + online_rows(args, work) + thread_rows(args, work)
    print(f"medians of {args.repeat} alternating runs ({args.repeat_online} for the online runs), {os.cpu_count()} cores")
    print("| what | ours | anchor | ratio | anchor is |\n|---|---|---|---|---|")
    for what, ours, anchor, name, _ in rows:
        print(f"| {what} | {ours:.3f} | {anchor:.3f} | {ours / anchor:.2f} | {name} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump([{"what": w, "ours": o, "anchor": a, "anchor_is": n, "runs": r} for w, o, a, n, r in rows], f, indent=1)


if __name__ == "__main__":
    main()
