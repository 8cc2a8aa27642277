"""Means with 95 % Student-t intervals over seeds (as docs/RESULTS.md reports them): the one Python copy of
the t quantiles, which the figure, study and bench scripts import and tests/theory_checks/statistics_test.cc
keeps equal to theory_checks/statistics.cc's t975."""
import math
import statistics

# The 0.975 quantile of Student's t with df = 1..30 degrees of freedom; 1.96 beyond.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(df):
    """t_{0.975, df}: 1.96 outside df = 1..30."""
    return T975[df - 1] if 1 <= df <= len(T975) else 1.96


def t95(n):
    """The half-width factor of a 95 % interval of a mean over n values."""
    return t975(n - 1)


def mean_interval(values):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return math.nan, math.nan
    m = statistics.fmean(values)
    half = t95(len(values)) * statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else 0.0
    return m, half


def curves_interval(curves):
    """Column-wise mean and 95 % half-width of equal-length curves (a list of lists)."""
    means, halves = [], []
    for column in zip(*curves):
        m, h = mean_interval(list(column))
        means.append(m)
        halves.append(h)
    return means, halves
