#!/usr/bin/python3
"""Why `check mixing`'s intervals on a real-valued path are spreads (DEVIATIONS T22): on R Gaussian
AR(1) paths X' = φX + √(1 − φ²) ξ of n steps, the default estimator (the bin sweep extrapolated to
zero width, apibrm.mixing) and its chain-bootstrap interval, per lag a = 1..4:

  sd(β̂)          the spread of the raw estimate over the paths
  boot sd         the bootstrap's spread, the interval's half-width / z (z = 1.96)
  sd(β̃)          the spread of the bias-corrected centre beta_corrected, the basic interval's centre
  bias(β̃)        mean β̃ − β(a), β(a) the exact value (binning_deficit.py's quadrature at φ^a)
  coverage        the fraction of intervals that hold β(a)

An interval of nominal coverage needs boot sd ≈ sd(β̃) and bias(β̃) small against it.

usage: mixing_interval_diagnosis.py [--module build/release/python] [--phi 0.5] [--n 10000] [--paths 100] [--seed 1]
                                   [--interval chain]
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from binning_deficit import beta_exact  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))


def ar1(phi, n, rng):
    noise = rng.standard_normal(n) * np.sqrt(1 - phi * phi)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for t in range(1, n):
        x[t] = phi * x[t - 1] + noise[t]
    return x


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--module", default=os.path.join(ROOT, "build", "release", "python"))
    ap.add_argument("--phi", type=float, default=0.5)
    ap.add_argument("--n", type=int, default=10000)
    ap.add_argument("--paths", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--interval", default="chain", help="check mixing's --interval: chain, basic or percentile")
    a = ap.parse_args()
    sys.path.insert(0, a.module)
    import apibrm  # noqa: E402  (the build's module)
    rng = np.random.default_rng(a.seed)
    lags = 4
    truth = np.array([beta_exact(a.phi ** k) for k in range(1, lags + 1)])
    raw, corrected, half, covered = [], [], [], []
    for p in range(a.paths):
        d = apibrm.mixing(ar1(a.phi, a.n, rng), max_lag=lags, seed=a.seed * 100000 + p, threads=1, interval=a.interval)
        lo, hi = np.asarray(d["ci_low"]), np.asarray(d["ci_high"])
        raw.append(d["beta_hat"])
        corrected.append(d["beta_corrected"])
        half.append((hi - lo) / 2)
        covered.append((lo <= truth) & (truth <= hi))
    raw, corrected, half, covered = map(np.asarray, (raw, corrected, half, covered))
    print(f"AR(1) phi = {a.phi}, n = {a.n}, {a.paths} paths, seed {a.seed}, --interval {a.interval}")
    print("lag  beta(a)   sd(raw)  boot sd  sd(corr)  bias(corr)  coverage")
    for k in range(lags):
        print(f"{k + 1:3d}  {truth[k]:.5f}  {raw[:, k].std(ddof=1):.5f}  {half[:, k].mean() / 1.96:.5f}  "
              f"{corrected[:, k].std(ddof=1):.5f}  {corrected[:, k].mean() - truth[k]:+.5f}    {covered[:, k].mean():.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
