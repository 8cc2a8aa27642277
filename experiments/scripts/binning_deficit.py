#!/usr/bin/python3
"""The binning deficit of DEVIATIONS T22: how far below the path's own β(1) the β of its binned path
lies, at population quantiles, on the Gaussian AR(1) X' = φX + √(1 − φ²) ξ (stationary law N(0, 1)).

  β(1)   = E_x TV(N(φx, 1 − φ²), N(0, 1)), a one-dimensional quadrature (the two normal densities
           cross where a quadratic vanishes, so each TV is a difference of normal CDFs);
  β_k(1) = ½ Σ_ij |P(X ∈ B_i, X' ∈ B_j) − 1/k²| over the k equal-probability bins B_i, each cell
           a Gauss-Legendre quadrature over B_i of the conditional law's mass in B_j.

It prints k, β_k(1), the deficit β(1) − β_k(1) and the ratio of successive deficits (2^r where the
deficit falls as k^{−r}: T22's order of the extrapolation step).

usage: binning_deficit.py [--phi 0.8] [--bins 8,16,32,64]
"""
import argparse
import math
from statistics import NormalDist

import numpy as np

STD = NormalDist()
cdf = np.vectorize(STD.cdf)  # the standard library's normal law: no SciPy needed


def normal_cdf(x, m, s):
    return STD.cdf((x - m) / s)


def tv_normals(m1, s1, m2, s2):
    """Total variation between N(m1, s1²) and N(m2, s2²): ∫ (f1 − f2)⁺ over the set where f1 > f2."""
    a = 1 / (2 * s2 * s2) - 1 / (2 * s1 * s1)
    b = m1 / (s1 * s1) - m2 / (s2 * s2)
    c = m2 * m2 / (2 * s2 * s2) - m1 * m1 / (2 * s1 * s1) + math.log(s2 / s1)
    # log f1 − log f2 = a x² + b x + c; with s1 < s2 (a < 0) it is positive between the roots.
    disc = b * b - 4 * a * c
    if disc <= 0:
        return 0.0
    r = sorted([(-b - math.sqrt(disc)) / (2 * a), (-b + math.sqrt(disc)) / (2 * a)])
    p1 = normal_cdf(r[1], m1, s1) - normal_cdf(r[0], m1, s1)
    p2 = normal_cdf(r[1], m2, s2) - normal_cdf(r[0], m2, s2)
    return p1 - p2


def beta_exact(phi, panels=96, nodes=32):
    """E_x TV(...) over x ∈ [−12, 12] (the rest has mass < 1e-32), composite Gauss-Legendre."""
    s = math.sqrt(1 - phi * phi)
    t, w = np.polynomial.legendre.leggauss(nodes)
    edges = np.linspace(-12.0, 12.0, panels + 1)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        for ti, wi in zip(t, w):
            x = 0.5 * (hi - lo) * ti + 0.5 * (hi + lo)
            total += 0.5 * (hi - lo) * wi * tv_normals(phi * x, s, 0.0, 1.0) * STD.pdf(x)
    return total


def beta_binned(phi, k, nodes=200):
    """The cells P(X ∈ B_i, X' ∈ B_j) = ∫_{B_i} φ(x) [Φ((e_{j+1} − φx)/s) − Φ((e_j − φx)/s)] dx by
    Gauss-Legendre on each bin (the outer bins cut at ±12, beyond which the law has mass < 1e-32)."""
    s = math.sqrt(1 - phi * phi)
    edges = np.array([-12.0] + [STD.inv_cdf(q) for q in np.linspace(0, 1, k + 1)[1:-1]] + [12.0])
    t, w = np.polynomial.legendre.leggauss(nodes)
    cells = np.empty((k, k))
    for i in range(k):
        lo, hi = edges[i], edges[i + 1]
        x = 0.5 * (hi - lo) * t + 0.5 * (hi + lo)
        weight = 0.5 * (hi - lo) * w * np.exp(-0.5 * x * x) / math.sqrt(2 * math.pi)
        mass = cdf((edges[None, :] - phi * x[:, None]) / s)  # nodes × (k + 1)
        cells[i] = weight @ np.diff(mass, axis=1)
    return 0.5 * np.abs(cells - 1.0 / (k * k)).sum()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--phi", type=float, default=0.8)
    ap.add_argument("--bins", default="8,16,32,64")
    a = ap.parse_args()
    if not 0 < a.phi < 1:
        raise SystemExit("binning_deficit.py: --phi must be in (0, 1)")
    exact = beta_exact(a.phi)
    print(f"AR(1) phi = {a.phi}: beta(1) = {exact:.6f}")
    print("bins  beta_k(1)  deficit  ratio")
    last = None
    for k in (int(s) for s in a.bins.split(",")):
        deficit = exact - beta_binned(a.phi, k)
        ratio = f"{last / deficit:.2f}" if last else ""
        print(f"{k:4d}  {exact - deficit:.6f}  {deficit:.5f}  {ratio}")
        last = deficit
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
