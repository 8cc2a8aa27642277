#!/usr/bin/env python3
"""beta-mixing coefficients of your own sample path, against the exact values (thesis Assumption 4.2).

A stationary Gaussian AR(1) path X_t = phi X_{t-1} + sqrt(1 - phi^2) e_t is simulated with NumPy,
apibrm.mixing estimates beta(1..L) with its bootstrap intervals (the histogram estimator: a
real-valued path), and apibrm.beta_ar1 gives the exact beta(a). The histogram estimator measures the
beta of the binned path, which lies below the path's own (docs/DEVIATIONS.md T9): the table shows
how far. Run from the build tree:
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/ar1_mixing.py
"""
import argparse

import numpy as np

import apibrm


def ar1_path(n, phi, seed):
    rng = np.random.default_rng(seed)
    e = rng.standard_normal(n) * np.sqrt(1.0 - phi * phi)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for t in range(1, n):
        x[t] = phi * x[t - 1] + e[t]
    return x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100000, help="steps of the path")
    ap.add_argument("--phi", type=float, default=0.8, help="the AR(1) coefficient, in (-1, 1)")
    ap.add_argument("--max-lag", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    path = ar1_path(args.n, args.phi, args.seed)
    est = apibrm.mixing(path, max_lag=args.max_lag, seed=args.seed)
    exact = apibrm.beta_ar1(args.phi, args.max_lag)
    print(f"AR(1), phi = {args.phi}, n = {args.n}: {est['estimator']} estimator, {est['bins']} bins, "
          f"{est['interval']} bootstrap interval")
    print("  lag   exact    beta_hat  95% interval         covers")
    for a, b, lo, hi, ex in zip(est["lag"], est["beta_hat"], est["ci_low"], est["ci_high"], exact):
        print(f"  {a:3d}  {ex:.4f}   {b:.4f}    [{lo:.4f}, {hi:.4f}]     {'yes' if lo <= ex <= hi else 'no'}")
    if est["lags_used"]:
        print(f"  fitted rate: beta(a) <= {est['beta0']:.3g} exp(-{est['beta1']:.3g} a); "
              f"for large a the AR(1)'s beta decays like |phi|^a = exp(-{-np.log(abs(args.phi)):.3g} a)")


if __name__ == "__main__":
    main()
