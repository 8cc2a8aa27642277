#!/usr/bin/python3
"""The low-rank solver against the exact one (DEVIATIONS I7): the agreement table against m.

For each set-up one `apibrm sweep` over the landmark rule (online.rank_tolerance with m uncapped on
the pendulum, online.rank on the bicycle, whose kernel is so near full rank that the cap binds at
every tolerance) with online.check_exact = true, so that every
run also solves the exact dual on the same samples and its manifest gives the greedy agreement on
the evaluation states (exact_agreement_last: S0 and the policy slice), on the visited states
(exact_agreement_visited_last) and max |Q - Q_exact| over the samples (exact_q_gap_last). The
screening seeds choose the cell with the fewest landmarks m (rank_last) whose mean agreement reaches
0.99 (`--select rank_last:min,exact_agreement_last>=0.99`). That cell is confirmed on seeds that took no
part in choosing it, and the exact solver alone runs on the same confirmation seeds (a second
sweep, `NAME_exact`), so that the scores can be compared seed by seed.

The tables go to RESULTS/NAME/ and RESULTS/NAME_exact/ (sweep.json, sweep.csv, summary.csv,
selection.csv); --table prints README's agreement table from them.

usage: low_rank_agreement.py --bin build/release/apibrm [--setups pendulum,bicycle] [--jobs 1] [--threads 0]
                             [--work /tmp/low_rank_agreement] [--results docs/results/low_rank_agreement]
                             [--smoke] [--table]
"""
import csv
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from continuous_seeds import mean_ci  # noqa: E402  (the study scripts' Student t interval)
from study_common import continue_from, record, run_setups, study_parser, tables_block  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))
CONFIGS = os.path.join(ROOT, "experiments", "configs")
TABLES = ["sweep.json", "sweep.csv", "summary.csv", "selection.csv"]
LOW_RANK = ["online.solver=low_rank", "online.check_exact=true"]
AGREEMENT = 0.99
THREADS = 0  # --threads: each run's (0: the cores divided by --jobs)

# A small version of every set-up for the test suite (--smoke): 300 samples, two cells, seeds 1 and
# 2, and agreement 0.5, so that the confirmation and the exact sweep run too.
SMOKE = {"agreement": 0.5, "grid": "online.rank=10,40", "sets": ["online.steps=300", "online.explore_end_step=100", "evaluation.every=0"],
         "screen": "1", "confirm": "2"}

# The pendulum at its full 10 000 samples; the bicycle at 10 000 samples (100 s of its 500 s), where
# the exact solver beside it still fits in a sitting.
SETUPS = {
# The pendulum's m is set by the tolerance: a cap fills the basis with the first points to arrive
# (at online.rank_tolerance = 1e-6, m = 50 agrees on 0.47-0.74 of the states; at 1e-3 the rule
# stops at 66 landmarks spread over the data, which agree on 0.97-0.98).
    "pendulum": {"config": "inverted_pendulum_online", "grid": "online.rank_tolerance=1e-2,1e-3,1e-4,1e-5",
                 "sets": ["online.rank=5000"],
                 "screen": "1-3", "confirm": "11-20"},
    # The pendulum's chosen cell (1e-4, m = 88) screened at 0.994 and confirmed at 0.989 ± 0.003, below
    # 0.99; the next denser cell (1e-5, m = 114, screened at 0.994) is screened and confirmed on seeds
    # that took no part in either choice.
    "pendulum_1e-5": {"config": "inverted_pendulum_online", "grid": "online.rank_tolerance=1e-5",
                      "sets": ["online.rank=5000"], "screen": "21-30", "confirm": "31-40"},
    # That cell screened at 0.989 (min 0.975) on seeds 21-30: no confirmation. The low-rank solver
    # solves the smoothed primal (l_{eps,Delta}, Delta - eps = 1e-3 by default) and the exact one
    # the eps-insensitive dual, so near-ties of Q flip whatever m is; Delta - eps = 1e-4 and 1e-5 at
    # tolerance 1e-4, on seeds that took no part in any choice before.
    "pendulum_delta": {"config": "inverted_pendulum_online", "grid": "svr.delta=0.0101,0.01001",
                       "sets": ["online.rank=5000", "online.rank_tolerance=1e-4"], "screen": "41-43", "confirm": "51-60"},
    # The bicycle at the pendulum's confirmed Delta - eps = 1e-5 (svr.delta = 0.01001). Its runs take
    # 20-90 minutes with the exact solver beside them: a checkpoint every 10 minutes (not part of the
    # config hash) lets a killed study resume them.
    # m = 1600 was dropped: m = 800 already costs 13-37 ms a sample (docs/bench/online_solvers.md),
    # more than a 15-minute 500 s run allows, and agreed on 0.02.
    "bicycle": {"config": "bicycle_balance_online", "grid": "online.rank=200,800",
                "sets": ["online.steps=10000", "online.explore_end_step=4000", "evaluation.every=0", "svr.delta=0.01001",
                         "checkpoint.every_s=600"],
                "screen": "1", "confirm": "11-20"},
    # What would change it: a kernel of lower effective rank. At sigma x 1/4 (0.375, the weight
    # reading) the tolerance rule, uncapped, takes a few hundred landmarks.
    "bicycle_sigma_quarter": {"config": "bicycle_balance_online", "grid": "online.rank_tolerance=1e-3,1e-4,1e-5",
                              "sets": ["online.steps=10000", "online.explore_end_step=4000", "evaluation.every=0",
                                       "svr.delta=0.01001", "online.rank=5000", "kernel.sigma=0.375", "checkpoint.every_s=600"],
                              "screen": "1-3", "confirm": "11-20"},
}


def sweep(binary, config, sets, extra, out, jobs):
    cmd = [binary, "sweep", os.path.join(CONFIGS, config + ".toml")]
    for s in sets:
        cmd += ["--set", s]
    cmd += extra + ["--jobs", str(jobs), "--threads", str(THREADS), "--out", out]
    print(" ".join(cmd), flush=True)
    return subprocess.run(cmd).returncode


def chosen_rank(results, name):
    """The cell the screening chose, or None when no cell reached the agreement."""
    path = os.path.join(results, name, "selection.csv")
    if not os.path.exists(path):
        return None
    for row in csv.DictReader(open(path)):
        if row["role"] == "metric" and row["cell"]:
            return row["cell"]
    return None


def run_setup(args, name):
    u = SETUPS[name]
    work, results = os.path.join(args.work, name), os.path.join(args.results, name)
    continue_from(work, results)
    select = f"rank_last:min,exact_agreement_last>={u.get('agreement', AGREEMENT):g}"
    extra = ["--grid", u["grid"], "--seeds", u["screen"], "--select", select,
             "--confirm-seeds", u["confirm"]]
    for s in LOW_RANK:
        extra += ["--set", s]
    rc = sweep(args.bin, u["config"], u["sets"], extra, work, args.jobs)
    record(work, results, TABLES)
    if rc not in (0, 3):  # 3: finished, with failed runs in its tables
        sys.exit(f"low_rank_agreement.py: the sweep of {name} exited {rc}")
    if chosen_rank(args.results, name) is None:
        print(f"== {name}: no cell of {u['grid']} reached the agreement; no confirmation", flush=True)
        return
    exact = name + "_exact"
    rc = sweep(args.bin, u["config"], u["sets"], ["--seeds", u["confirm"]], os.path.join(args.work, exact), args.jobs)
    record(os.path.join(args.work, exact), os.path.join(args.results, exact), TABLES)
    if rc not in (0, 3):  # 3: finished, with failed runs in its tables
        sys.exit(f"low_rank_agreement.py: the exact sweep of {name} exited {rc}")


def rows_of(results, name, phase):
    path = os.path.join(results, name, "sweep.csv")
    if not os.path.exists(path):
        return []
    return [r for r in csv.DictReader(open(path)) if r["phase"] == phase and r["status"] == "ok"]


def fmt(v, digits=3):
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}g}"


def table(results):
    """README's table: per set-up and cell (its mean m), the screening seeds' agreement, then the confirmation."""
    out = ["| set-up | cell: m | phase (seeds) | greedy agreement, evaluation states (min) | visited states | max \\|Q̂ − Q̂_exact\\| | score | support fraction | wall s |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name, u in SETUPS.items():
        key = u["grid"].split("=", 1)[0]
        for phase in ("screen", "confirm"):
            by_cell = {}
            for r in rows_of(results, name, phase):
                if r.get(key):
                    by_cell.setdefault(float(r[key]), []).append(r)
            for v in sorted(by_cell, reverse=key.endswith("tolerance")):
                rs = by_cell[v]
                col = lambda k: [float(r[k]) for r in rs if r.get(k)]
                agree = col("exact_agreement_last")
                out.append(f"| {name} | {key.split('.')[-1]} {v:g}: {fmt(statistics.fmean(col('rank_last')))} | {phase} ({len(rs)}) | {fmt(statistics.fmean(agree))} ({fmt(min(agree))}) | "
                           f"{fmt(statistics.fmean(col('exact_agreement_visited_last')))} | {fmt(max(col('exact_q_gap_last')))} | "
                           f"{fmt(statistics.fmean(col('score')))} | {fmt(statistics.fmean(col('support_fraction_last')))} | "
                           f"{fmt(statistics.fmean(col('wall_s')))} |")
        exact = rows_of(results, name + "_exact", "screen")
        lows = {r["seed"]: float(r["score"]) for r in rows_of(results, name, "confirm")}
        if exact and lows:
            e = {r["seed"]: float(r["score"]) for r in exact}
            seeds = sorted(set(e) & set(lows), key=int)
            em, eh = mean_ci([e[s] for s in seeds])
            dm, dh = mean_ci([lows[s] - e[s] for s in seeds])
            out.append(f"| {name} | exact solver | confirm ({len(seeds)}) | | | | {fmt(em)} ± {fmt(eh, 2)} (low-rank − exact: "
                       f"{fmt(dm)} ± {fmt(dh, 2)}) | {fmt(statistics.fmean(float(r['support_fraction_last']) for r in exact))} | "
                       f"{fmt(statistics.fmean(float(r['wall_s']) for r in exact))} |")
    return "\n".join(out)


def main():
    ap = study_parser(__doc__, SETUPS, "/tmp/low_rank_agreement", "low_rank_agreement",
                      "print the agreement table from --results and run nothing")
    args = ap.parse_args()
    if tables_block(args, "low-rank-agreement", lambda: table(args.results)):
        return
    if args.table:
        print(table(args.results))
        return
    args.bin = os.path.abspath(args.bin)
    global THREADS
    THREADS = args.threads
    if args.smoke:
        for u in SETUPS.values():
            u.update(SMOKE)
    run_setups("low_rank_agreement.py", args.setups, SETUPS, lambda name: run_setup(args, name))
    print(table(args.results))


if __name__ == "__main__":
    main()
