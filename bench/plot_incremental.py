#!/usr/bin/python3
"""Plot of bench_incremental_vs_retrain's ratio table, on log-log axes: left, the time of one exact
incremental add against a full retrain (ours and LIBSVM) over n, for both tubes; right, the add's
time over the margin set |S| it works with (one path segment reads about n·|S| entries).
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
fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.5, 4.2))
for eps, style in ((0.1, "-"), (0.3, "--")):
    rs = sorted((r for r in rows if r["eps"] == eps), key=lambda r: r["n"])
    if not rs:
        continue
    ns = [r["n"] for r in rs]
    ax.plot(ns, [r["add"] for r in rs], "o" + style, color="C0", label=f"one exact add (ε = {eps})")
    ax.plot(ns, [r["ours"] for r in rs], "s" + style, color="C1", label=f"retrain, our SMO (ε = {eps})")
    ax.plot(ns, [r["libsvm"] for r in rs], "^" + style, color="C2", label=f"retrain, LIBSVM (ε = {eps})")
    ax2.plot([r["S"] for r in rs], [r["add"] for r in rs], "o" + style, color="C0", label=f"one exact add (ε = {eps})")
    for r in rs:
        ax2.annotate(f"n={r['n']}", (r["S"], r["add"]), fontsize=6, xytext=(3, -8), textcoords="offset points")
for a, xlabel in ((ax, "samples n"), (ax2, "margin support vectors |S|")):
    a.set_xscale("log")
    a.set_yscale("log")
    a.set_xlabel(xlabel)
    a.set_ylabel("time (ms)")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=7)
ax.set_title("One exact add vs a full retrain")
ax2.set_title("One exact add against |S|")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print(f"wrote {sys.argv[2]} ({len(rows)} rows)")
