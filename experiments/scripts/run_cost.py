#!/usr/bin/python3
"""What a run too long to finish would cost (docs/RESULTS.md §7: the cart-pole's σ × 4 cells).

Runs `apibrm run CONFIG --set ... --seed S --threads 1` for at most --budget seconds with its
progress line drawn at every update (APIBRM_PROGRESS=always), reads from it the simulated time t
reached after each elapsed wall time w, and fits a power law w = a·t^b by least squares on log w
against log t over the later half of the points (the cost per step grows with the support
vectors). The run's cost is that law at the run's full simulated time: an extrapolation, printed
with the exponent and the fit's largest relative residual so that a reader can judge it. A run that
finishes within the budget is its measured wall time.

Writes --out (TSV: elapsed_s, sim_t, samples, support; then the fit) and prints one line.

usage: run_cost.py --bin build/release/apibrm --config experiments/configs/cart_pole_online.toml
                   --set kernel.sigma=4 --set svr.C=1 --set svr.epsilon=0.01 [--seed 1] [--budget 1200]
                   [--out cost.tsv]
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

LINE = re.compile(r"t ([0-9.]+)/([0-9.]+) s\s+samples (\d+)\s+\|S\| (\d+)\s+\|E\| (\d+).*?\s(\d+) s$")


def progress_points(text):
    """(elapsed, t, total, samples, |S| + |E|) of every progress update of a run's stderr."""
    points = []
    for part in re.split(r"[\r\n]", text):
        m = LINE.search(part.replace("\033[K", "").strip())
        if m:
            t, total, samples, s, e, elapsed = m.groups()
            points.append((float(elapsed), float(t), float(total), int(samples), int(s) + int(e)))
    return points


def power_fit(points):
    """log w = log a + b log t by least squares on the later half of the points with t, w > 0:
    (a, b, the largest |relative residual| of w)."""
    pts = [(math.log(t), math.log(w)) for w, t, *_ in points if t > 0 and w > 0]
    pts = pts[len(pts) // 2:]
    if len(pts) < 3:
        raise ValueError("fewer than 3 progress points with t, w > 0 in the later half: run longer")
    n = len(pts)
    mx, my = sum(x for x, _ in pts) / n, sum(y for _, y in pts) / n
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    b = sum((x - mx) * (y - my) for x, y in pts) / sxx
    log_a = my - b * mx
    worst = max(abs(math.exp(y - (log_a + b * x)) - 1) for x, y in pts)
    return math.exp(log_a), b, worst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--budget", type=float, default=1200.0, help="wall seconds before the run is stopped")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [a.bin, "run", a.config, "--seed", str(a.seed), "--threads", "1", "--out", os.path.join(tmp, "run")]
        for s in a.set:
            cmd += ["--set", s]
        env = dict(os.environ, APIBRM_PROGRESS="always")
        try:
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env, timeout=a.budget)
            stderr, finished = done.stderr, done.returncode == 0
        except subprocess.TimeoutExpired as e:
            stderr = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
            finished = False
    points = progress_points(stderr)
    if not points:
        sys.exit("run_cost.py: the run drew no progress line (a finite domain, or it failed at once)")
    total = points[-1][2]
    rows = ["elapsed_s\tsim_t\tsamples\tsupport"] + [f"{w:g}\t{t:g}\t{n}\t{s}" for w, t, _, n, s in points]
    if finished:
        line = f"finished: {points[-1][0]:g} s wall for t = {total:g} s"
    else:
        coef, b, worst = power_fit(points)
        cost = coef * total ** b
        line = (f"stopped at {points[-1][0]:g} s wall, t = {points[-1][1]:g} of {total:g} s, |S ∪ E| = {points[-1][4]}; "
                f"w = {coef:.3g}·t^{b:.2f} (later half of {len(points)} points, residuals within {100 * worst:.0f} %) "
                f"gives about {cost:.0f} s ({cost / 3600:.1f} h) for the whole run")
        rows.append(f"# fit\ta={coef:.6g}\tb={b:.6g}\tworst_relative_residual={worst:.3g}\textrapolated_s={cost:.6g}")
    rows.append(f"# {line}")
    if a.out:
        with open(a.out + ".tmp", "w") as f:
            f.write("\n".join(rows) + "\n")
        os.replace(a.out + ".tmp", a.out)
    print(f"run_cost.py: {line}")


if __name__ == "__main__":
    main()
