#!/usr/bin/python3
"""The Chapter 5 tables of docs/RESULTS.md from the recorded readings matrix.

Reads docs/results/readings/READING/CONFIG.seeds.csv (experiments/scripts/readings_study.py) and
prints one markdown table per config: the reference controller first, then every reading in the
study's order (readings.csv), with mean ± 95 % half-width (Student t) over the seeds. With
--update FILE it replaces the block between the markers

    <!-- readings-tables:begin -->  ...  <!-- readings-tables:end -->

in FILE; with --check FILE it exits 1 when that block is not the current output, or when
readings.csv is not readings_study.py's list of readings.

usage: readings_tables.py [--results docs/results/readings] [--update FILE | --check FILE]
"""
import argparse
import csv
import math
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from continuous_seeds import mean_ci  # noqa: E402
from readings_study import CONFIGS, READING_CONFIGS, configs_of, legend, stem  # noqa: E402
from study_common import write_block  # noqa: E402

TITLES = {
    "inverted_pendulum_online": "Pendulum, Method-2, 1000 s (cap 3000 steps, 5 × 5 grid)",
    "cart_pole_online": "Cart-pole, Method-2, 500 s (cap 3000 steps, 9 states)",
    "car_on_hill_online": "Car on the hill, Method-2, 500 s (cap 300 steps, Ernst's 289 states; trajectory from (−0.5, 0))",
    "car_on_hill_online_local": "Car on the hill, Method-2, local, 100 s",
    "car_on_hill_growth": "Car on the hill, Method-3, 100 s",
    "bicycle_balance_online": "Bicycle balancing, Method-2, 50 s of the thesis' 500 s, the full 500 s under low_rank_500s (cap 5000 steps, 8 headings)",
    "bicycle_ride_online": "Bicycle riding, Method-2, 50 s of the thesis' 500 s, the full 500 s under low_rank_500s (cap 5000 steps; trajectory ≤ 50 000 steps)",
    "bicycle_balance_growth": "Bicycle balancing, Method-3, 500 s (cap 5000 steps, 8 headings)",
    "bicycle_ride_growth": "Bicycle riding, Method-3, 500 s (cap 5000 steps; trajectory ≤ 50 000 steps)",
    "inverted_pendulum_lagoudakis_parr": "Pendulum, Method-1 (offline, K = 10) on the data of Lagoudakis & Parr (1000 trials ≤ 10 steps; 5 × 5 grid)",
}
COLUMNS = [("balancing_steps", "balancing steps"), ("survived_fraction", "survived"), ("goal_fraction", "goal (grid)"),
           ("trajectory_goal", "trajectory goal"), ("trajectory_steps", "trajectory steps"),
           ("support_fraction_last", "\\|S ∪ E\\| / n"), ("margin_fraction_last", "\\|S\\| / n"), ("wall_s", "wall (s)")]


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def cell(rows, key):
    vals = [float(r[key]) for r in rows if r.get(key, "") != ""]
    if not vals:
        return "-"
    if all(v in (0.0, 1.0) for v in vals) and key.startswith("trajectory_goal"):
        return f"{int(sum(vals))}/{len(vals)}"
    m, h = mean_ci(vals)
    text = f"{m:.0f}" if abs(m) >= 100 else f"{m:.3g}"
    if math.isnan(h) or abs(h) < 1e-12 * max(1.0, abs(m)):
        return text
    return text + " ± " + (f"{h:.0f}" if abs(h) >= 100 else f"{h:.2g}")


def readings(results):
    return [r["reading"] for r in read_rows(os.path.join(results, "readings.csv"))]


def table(results, config):
    lines = [f"**{TITLES.get(config, config)}** (`{config}`)", "",
             "| reading | seeds | " + " | ".join(label for _, label in COLUMNS) + " |",
             "|---" * (len(COLUMNS) + 2) + "|"]
    for name in ["reference"] + readings(results):
        if name != "reference" and config not in map(stem, configs_of(name)):
            continue  # a reading run on other configs only
        rows = read_rows(os.path.join(results, name, config + ".seeds.csv"))
        label = "reference controller" if name == "reference" else name
        if name in READING_CONFIGS:
            label += " (the config's full length)"
        if not rows and name == "reference" and config not in map(stem, CONFIGS):
            continue  # no reference row for a config only such a reading runs
        if not rows:
            lines.append(f"| {label} | not run |" + " |" * len(COLUMNS))
            continue
        lines.append(f"| {label} | {len(rows)} | " + " | ".join(cell(rows, key) for key, _ in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def block(results):
    """A table per config of the matrix, then one per config only a reading with its own configs
    runs (the bicycle's growth configs at 500 s), once that reading has recorded it."""
    extra = [c for r in READING_CONFIGS.values() for c in r if c not in map(stem, CONFIGS)]
    recorded = [c for c in dict.fromkeys(extra)
                if any(os.path.exists(os.path.join(results, name, c + ".seeds.csv")) for name in READING_CONFIGS)]
    return "\n".join(table(results, stem(c)) for c in list(CONFIGS) + recorded)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", "readings"))
    ap.add_argument("--update", metavar="FILE")
    ap.add_argument("--check", metavar="FILE")
    args = ap.parse_args()
    text = block(args.results)
    target = args.update or args.check
    if not target:
        sys.stdout.write(text)
        return
    if args.check:
        with open(os.path.join(args.results, "readings.csv")) as f:
            if f.read() != legend():
                sys.exit(f"readings_tables: {args.results}/readings.csv is not readings_study.py's list of readings")
    write_block(target, "readings-tables", text, check=bool(args.check))

if __name__ == "__main__":
    main()
