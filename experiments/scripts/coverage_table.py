#!/usr/bin/python3
"""The coverage tables of README ("Coverage of the intervals") and docs/REFERENCE.md from a
coverage.csv of `apibrm check coverage`.

The summary table has one row per interval (cases grouped) and one column per n: the lowest and
the highest coverage over the group's cases and parameters, then (a, b/c): of the c (case, parameter)
rows, a have a coverage in [0.93, 0.97] and b a Wilson interval that meets [0.93, 0.97] (with 200
replications an interval of exact coverage 0.95 has a measured coverage in the band only about 82 %
of the time). --detail prints every row of the file instead.

usage: coverage_table.py coverage.csv [--detail] [--check FILE]
  --check FILE: exit 1 unless FILE (README.md, or docs/REFERENCE.md with --detail) holds the table as printed.
"""
import argparse
import sys

from study_common import read_command_table

# (label, estimator, predicate on (case, parameter)): the summary rows, in order, for the cases since
# DEVIATIONS T22 (real-valued columns: the bin sweep extrapolated to zero width, the histogram an option).
GROUPS = [
    ("β-mixing, finite chains (plug-in, chain bootstrap)", "mixing",
     lambda c, p: ("chain" in c or "ring" in c) and not any(w in c for w in ("circle", "transitions", "rate"))),
    ("β-mixing, chain walk's transitions.csv, episodes of 20 (segments)", "mixing", lambda c, p: "transitions" in c),
    ("β-mixing, AR(1), bin sweep to zero width (default)", "mixing", lambda c, p: c.startswith("AR(1)") and "histogram" not in c and "rate" not in c),
    ("β-mixing, circle position x, bin sweep (default)", "mixing", lambda c, p: c == "circle position x"),
    ("β-mixing, circle chain (x; a), bin sweep (default)", "mixing", lambda c, p: c == "circle behaviour chain (x; a)"),
    ("β-mixing, the histogram (option): AR(1), circle x, (x; a)", "mixing", lambda c, p: c.endswith("(histogram)")),
    ("--test-rate's bound holds the true rate (1 − size)", "mixing", lambda c, p: "rate" in c and p.startswith("b ")),
    ("--test-rate's bound holds 1.5 × rate (1 − power: low is good)", "mixing", lambda c, p: "rate" in c and p.startswith("1.5")),
    ("β̄₁, the descriptive fit, holds the asymptotic rate", "mixing", lambda c, p: "rate" in c and p.startswith("beta1")),
    ("‖BR‖²₂,ν and ‖BR‖₂,ν, chain walk Q̂₁ (normal)", "residual", lambda c, p: True),
    ("c(m), chain walk, m = 0, 1, 2, 5 (basic bootstrap)", "concentrability", lambda c, p: True),
    ("α from N(λ), Fourier kernels b = 2, 3 (block jackknife)", "capacity", lambda c, p: c.startswith("Fourier") and "window" not in c),
    ("α from N(λ), Gaussian kernel (the population's slope)", "capacity", lambda c, p: c.startswith("Gaussian")),
    ("α from N(λ), circle's periodic kernel on (x; a), b = 2, 3", "capacity", lambda c, p: c.startswith("circle") and "window" not in c),
    ("α, the window fit (option), Fourier and circle kernels", "capacity", lambda c, p: "window" in c),
    ("log-log slope, known exponent −1 (studentised)", "rate", lambda c, p: "circle" not in c),
    ("log-log slope, circle, a reference's range slope", "rate", lambda c, p: "circle" in c),
]

# The same for the cases before T22 (coverage_seed2.csv, coverage_seed3_reps1000.csv): a real-valued
# column was then always binned, ⌊n^{1/4}⌋ bins by default or ⌊n^{1/3}⌋ ("(bins n^1/3)").
GROUPS_BEFORE_T22 = [
    ("β-mixing, finite chains (plug-in, chain bootstrap)", "mixing", lambda c, p: ("chain" in c or "ring" in c) and "circle" not in c),
    ("β-mixing, AR(1), bins ⌊n^{1/4}⌋ (histogram, chain bootstrap)", "mixing", lambda c, p: "AR(1)" in c and "bins" not in c),
    ("β-mixing, AR(1), bins ⌊n^{1/3}⌋ (undersmoothed)", "mixing", lambda c, p: "AR(1)" in c and "bins" in c),
    ("β-mixing, circle chain (x; a), bins ⌊n^{1/4}⌋", "mixing", lambda c, p: "circle" in c and "bins" not in c),
    ("β-mixing, circle chain (x; a), bins ⌊n^{1/3}⌋", "mixing", lambda c, p: "circle" in c and "bins" in c),
    ("‖BR‖²₂,ν and ‖BR‖₂,ν, chain walk Q̂₁ (normal)", "residual", lambda c, p: True),
    ("c(m), chain walk, m = 0, 1, 2, 5 (basic bootstrap)", "concentrability", lambda c, p: True),
    ("α, Fourier kernels b = 2, 3 (half-sample)", "capacity", lambda c, p: "Fourier" in c),
    ("α, circle's periodic kernel on (x; a), b = 2, 3", "capacity", lambda c, p: "circle" in c),
    ("log-log slope, known exponent −1 (studentised)", "rate", lambda c, p: "circle" not in c),
    ("log-log slope, circle, a reference's range slope", "rate", lambda c, p: "circle" in c),
]


def groups_of(rows):
    return GROUPS_BEFORE_T22 if any(r["case"].endswith("(bins n^1/3)") for r in rows) else GROUPS


def exponent(n):
    return {1000: "10³", 10000: "10⁴", 100000: "10⁵", 1000000: "10⁶"}.get(n, str(n))


def summary(rows):
    sizes = sorted({int(r["n"]) for r in rows})
    out = ["| interval | " + " | ".join("n = " + exponent(n) for n in sizes) + " |", "|---" * (len(sizes) + 1) + "|"]
    for label, estimator, pick in groups_of(rows):
        cells = []
        for n in sizes:
            group = [r for r in rows if r["estimator"] == estimator and pick(r["case"], r["parameter"]) and int(r["n"]) == n]
            if not group:
                cells.append("n/a")
                continue
            cov = [float(r["coverage"]) for r in group]
            inside = sum(0.93 <= c <= 0.97 for c in cov)
            meets = sum(float(r["wilson_low"]) <= 0.97 and float(r["wilson_high"]) >= 0.93 for r in group)
            span = f"{min(cov):.3f}" if min(cov) == max(cov) else f"{min(cov):.3f}-{max(cov):.3f}"
            cells.append(f"{span} ({inside}, {meets}/{len(cov)})")
        if any(cell != "n/a" for cell in cells):  # a group with no case in the file: no row
            out.append(f"| {label} | " + " | ".join(cells) + " |")
    return out


def detail(rows):
    out = ["| estimator | case | parameter | n | truth | coverage [Wilson 95 %] | mean width | mean bias |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['estimator']} | {r['case']} | {r['parameter']} | {exponent(int(r['n']))} | {float(r['truth']):.4g} | "
                   f"{float(r['coverage']):.3f} [{float(r['wilson_low']):.3f}, {float(r['wilson_high']):.3f}] | "
                   f"{float(r['mean_width']):.3g} | {float(r['mean_bias']):.3g} |")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--detail", action="store_true")
    ap.add_argument("--check", metavar="FILE")
    a = ap.parse_args()
    rows = read_command_table("coverage_table.py", a.csv, "coverage", "coverage.csv of 'apibrm check coverage'")
    table = "\n".join(detail(rows) if a.detail else summary(rows))
    if a.check:
        with open(a.check) as f:
            if table not in f.read():
                print(f"coverage_table.py: {a.check} does not hold the table of {a.csv} (regenerate it with this script)", file=sys.stderr)
                return 1
        print(f"coverage_table.py: {a.check} holds the table of {a.csv}")
        return 0
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
