#!/usr/bin/python3
"""Plot of bench_incremental_vs_retrain's ratio table: time of one exact incremental add against a
full retrain (ours and LIBSVM), for both tubes, on log-log axes.
usage: plot_incremental.py BENCH_OUTPUT.txt OUT.png   (BENCH_OUTPUT.txt: the program's stdout)"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = []
for line in open(sys.argv[1], encoding="utf-8", errors="replace"):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 10 and cells[0].replace(".", "", 1).isdigit():
        rows.append({"eps": float(cells[0]), "n": int(cells[1]), "S": float(cells[3]), "add": float(cells[4]),
                     "ours": float(cells[5]), "libsvm": float(cells[6])})
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for eps, style in ((0.1, "-"), (0.3, "--")):
    rs = sorted((r for r in rows if r["eps"] == eps), key=lambda r: r["n"])
    if not rs:
        continue
    ns = [r["n"] for r in rs]
    ax.plot(ns, [r["add"] for r in rs], "o" + style, color="C0", label=f"one exact add (ε = {eps})")
    ax.plot(ns, [r["ours"] for r in rs], "s" + style, color="C1", label=f"retrain, our SMO (ε = {eps})")
    ax.plot(ns, [r["libsvm"] for r in rs], "^" + style, color="C2", label=f"retrain, LIBSVM (ε = {eps})")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("samples n")
ax.set_ylabel("time (ms)")
ax.set_title("Exact incremental SVR: one add vs a full retrain")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print(f"wrote {sys.argv[2]} ({len(rows)} rows)")
