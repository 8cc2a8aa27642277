#!/usr/bin/python3
"""Whether an interval's width is its estimator's spread, from the replications.csv that
`apibrm check coverage --replications` writes: per (estimator, case, parameter, n), the sd of the
replications' estimates against the intervals' own standard errors, and how much of each interval
is statistical (t·se) and how much a widening bound (DEVIATIONS T21 on the capacity intervals).

Columns printed: reps, coverage, bias (mean estimate − truth), sd (of the estimates), mean se and
se/sd (when the interval has a standard error), half (the mean half-width), widened (the mean of
widened_by), the share of each interval_type.

usage: replication_spread.py replications.csv
"""
import math
import statistics
import sys
from collections import Counter, OrderedDict

from study_common import read_command_table


def groups(rows):
    out = OrderedDict()
    for r in rows:
        out.setdefault((r["estimator"], r["case"], r["parameter"], r["n"]), []).append(r)
    return out


def number(text):
    return float(text) if text not in ("", "nan") else math.nan


def line(key, rows):
    ok = [r for r in rows if not math.isnan(number(r["ci_low"])) and not math.isnan(number(r["ci_high"]))]
    est = [number(r["estimate"]) for r in ok]
    truth = number(rows[0]["truth"])
    se = [number(r["standard_error"]) for r in ok if not math.isnan(number(r["standard_error"]))]
    sd = statistics.stdev(est) if len(est) > 1 else math.nan
    mean_se = statistics.fmean(se) if se else math.nan
    half = statistics.fmean([(number(r["ci_high"]) - number(r["ci_low"])) / 2 for r in ok]) if ok else math.nan
    widened = statistics.fmean([number(r["widened_by"]) for r in ok]) if ok else math.nan
    kinds = Counter(r["interval_type"] or "-" for r in rows)
    share = ", ".join(f"{k} {v / len(rows):.2f}" for k, v in sorted(kinds.items()))
    coverage = sum(r["covered"] == "1" for r in rows) / len(rows)
    bias = statistics.fmean(est) - truth if est else math.nan
    ratio = mean_se / sd if se and sd > 0 else math.nan
    e, c, p, n = key
    return (f"{e}\t{c}\t{p}\t{n}\t{len(rows)}\t{coverage:.3f}\t{bias:.3g}\t{sd:.3g}\t{mean_se:.3g}\t{ratio:.3f}\t{half:.3g}\t"
            f"{widened:.3g}\t{share}")


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    rows = read_command_table("replication_spread.py", sys.argv[1], "standard_error",
                              "replications.csv of 'apibrm check coverage --replications'")
    print("estimator\tcase\tparameter\tn\treps\tcoverage\tbias\tsd\tmean_se\tse/sd\thalf\twidened\tinterval_type")
    for key, group in groups(rows).items():
        print(line(key, group))
    return 0


if __name__ == "__main__":
    sys.exit(main())
