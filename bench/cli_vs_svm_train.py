#!/usr/bin/python3
"""`apibrm svr` against LIBSVM's `svm-train` on the same LIBSVM file (RBF, eps-SVR), as whole commands.

Writes a random regression file (n samples, 5 features), runs each command `--repeat` times with the
same flags (-s 3 -t 2 -c 1 -p 0.1 -g 0.2 -e 0.001), and prints median wall times, their ratio and
both objectives. usage: cli_vs_svm_train.py --bin build/release/apibrm [--n 5000] [--repeat 3]
"""
import argparse
import math
import os
import random
import re
import statistics
import subprocess
import tempfile
import time

ap = argparse.ArgumentParser()
ap.add_argument("--bin", required=True)
ap.add_argument("--n", type=int, default=5000)
ap.add_argument("--repeat", type=int, default=3)
args = ap.parse_args()
work = tempfile.mkdtemp(prefix="cli_vs_svm_train_")
path = os.path.join(work, "data.txt")
rng = random.Random(1)
with open(path, "w") as f:
    for _ in range(args.n):
        x = [rng.gauss(0, 1) for _ in range(5)]
        y = math.sin(x[0]) + 0.5 * x[1] - 0.3 * x[2] * x[3] + 0.1 * rng.gauss(0, 1)
        f.write(f"{y:.6f} " + " ".join(f"{i + 1}:{v:.6f}" for i, v in enumerate(x)) + "\n")
flags = ["-s", "3", "-t", "2", "-c", "1", "-p", "0.1", "-g", "0.2", "-e", "0.001"]
cmds = {"apibrm svr": [args.bin, "svr", path] + flags + ["--model", os.path.join(work, "ours.model")],
        "svm-train": ["svm-train"] + flags + [path, os.path.join(work, "theirs.model")]}
times, objs = {}, {}
for name, cmd in cmds.items():
    ts = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        ts.append(time.perf_counter() - t0)
    times[name] = statistics.median(ts)
    objs[name] = float(re.search(r"obj = (-?[0-9.]+)", out).group(1))
print(f"n = {args.n}, flags {' '.join(flags)}, median of {args.repeat}")
print("| command | wall (s) | obj |\n|---|---|---|")
for name in cmds:
    print(f"| {name} | {times[name]:.3f} | {objs[name]:.6f} |")
print(f"ratio apibrm svr / svm-train = {times['apibrm svr'] / times['svm-train']:.2f}")
