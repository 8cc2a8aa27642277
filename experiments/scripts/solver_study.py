#!/usr/bin/python3
"""Offline API-BRMe's policy-evaluation solvers against each other (docs/RESULTS.md §8).

The same runs under api.solver = batch (SMO, the dual), primal (finite Newton on l_{eps,Delta},
Delta - eps = 1e-3) and low_rank (the primal on online.rank landmarks), as one `apibrm sweep` per
set-up with the solver as its grid, so that every solver sees the same data (common seeds):

- chain_walk_8: the thesis' 8-state chain walk (Fig. 5.3 set-up), seeds 1-10, all three solvers;
  the quantity is the loss max_s V*(s) - V^pi(s) of the learned policy.
- lagoudakis_parr: the offline pendulum on the data of Lagoudakis & Parr at the grid search's
  confirmed cell (sigma 1, C 1, eps 0.01: the set-up in which the dual learns to balance,
  docs/RESULTS.md §7), on its confirmation seeds 11-20, all three solvers; the quantity is the
  score of the final policy (evaluation.every_iteration = false: the final policy scored only).

The tables go to RESULTS/SETUP/ (sweep.json, sweep.csv, summary.csv); --table prints §8's table
from them, with the seeds on which a solver's learned policy (chain walk) or score (pendulum) is
the batch solver's.

usage: solver_study.py --bin build/release/apibrm [--setups chain_walk_8,lagoudakis_parr] [--jobs 1]
                       [--threads 0] [--work /tmp/solver_study] [--results docs/results/solvers] [--table] [--smoke]
"""
import csv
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
TABLES = ["sweep.json", "sweep.csv", "summary.csv"]
# The test suite's small version (--smoke): the pendulum on 50 trials, 2 iterations, 2 seeds, the
# evaluation shortened; the chain walk as it is (30 runs of 0.02 s).
SMOKE = {"lagoudakis_parr": {"seeds": "11-12", "extra": ["sampling.episodes=50", "api.iterations=2",
                                                          "evaluation.max_steps=100"]}}

SETUPS = {
    "chain_walk_8": {"config": "chain_walk_8", "solvers": ["batch", "primal", "low_rank"], "seeds": "1-10",
                     "sets": [], "metric": "loss"},
    "lagoudakis_parr": {"config": "offline/inverted_pendulum_lagoudakis_parr", "solvers": ["batch", "low_rank", "primal"],
                        "seeds": "11-20", "metric": "score",
                        "sets": ["kernel.sigma=1", "svr.C=1", "svr.epsilon=0.01", "evaluation.every_iteration=false"]},
}


def run_setup(args, name):
    u = SETUPS[name]
    work, results = os.path.join(args.work, name), os.path.join(args.results, name)
    continue_from(work, results)
    grid = "api.solver=" + ",".join(f'"{s}"' for s in u["solvers"])
    cmd = [args.bin, "sweep", os.path.join(CONFIGS, u["config"] + ".toml"), "--grid", grid, "--seeds", u["seeds"]]
    for s in u["sets"]:
        cmd += ["--set", s]
    cmd += ["--jobs", str(args.jobs), "--threads", str(args.threads), "--out", work]
    print(" ".join(cmd), flush=True)
    rc = subprocess.run(cmd).returncode
    record(work, results, TABLES)
    if rc not in (0, 3):  # 3: finished, with failed runs in its tables
        sys.exit(f"solver_study.py: the sweep of {name} exited {rc}")


def fmt(v, digits=3):
    return f"{v:.{digits}g}"


def pm(m, h):
    """m ± h, or m alone when one seed leaves no interval."""
    return fmt(m) if h != h else f"{fmt(m)} ± {fmt(h, 2)}"


def table(results):
    out = ["| set-up | solver | seeds | quantity: mean ± 95 % | against batch, seed by seed | support fraction | wall s (mean) |",
           "|---|---|---|---|---|---|---|"]
    for name, u in SETUPS.items():
        path = os.path.join(results, name, "sweep.csv")
        if not os.path.exists(path):
            continue
        rows = [r for r in csv.DictReader(open(path)) if r["status"] == "ok"]
        by = {}
        for r in rows:
            by.setdefault(r["api.solver"].strip('"'), {})[r["seed"]] = r
        batch = by.get("batch", {})
        key = "learned_policy" if u["metric"] == "loss" else "score"
        for solver in u["solvers"]:
            rs = by.get(solver, {})
            if not rs:
                continue
            m, h = mean_ci([float(r[u["metric"]]) for r in rs.values()])
            common = [s for s in rs if s in batch]
            if solver == "batch":
                vs = "-"
            elif u["metric"] == "loss":
                vs = f"same policy on {sum(1 for s in common if rs[s][key] == batch[s][key])} of {len(common)} seeds"
            else:
                dm, dh = mean_ci([float(rs[s][key]) - float(batch[s][key]) for s in common])
                vs = f"{solver} − batch: {pm(dm, dh)} ({len(common)} seed{'s' if len(common) > 1 else ''})"
            sf = [float(r["support_fraction_last"]) for r in rs.values() if r.get("support_fraction_last")]
            sup = fmt(statistics.fmean(sf)) if sf else ""
            out.append(f"| {name} | {solver} | {len(rs)} | {u['metric']}: {pm(m, h)} | {vs} | {sup} | "
                       f"{fmt(statistics.fmean(float(r['wall_s']) for r in rs.values()))} |")
    return "\n".join(out)


def main():
    ap = study_parser(__doc__, SETUPS, "/tmp/solver_study", "solvers", "print §8's table from --results and run nothing")
    args = ap.parse_args()
    if tables_block(args, "solver-study", lambda: table(args.results)):
        return
    if args.smoke:
        for name, small in SMOKE.items():
            SETUPS[name]["seeds"] = small["seeds"]
            SETUPS[name]["sets"] = SETUPS[name]["sets"] + small["extra"]
    if not args.table:
        args.bin = os.path.abspath(args.bin)
        run_setups("solver_study.py", args.setups, SETUPS, lambda name: run_setup(args, name))
    print(table(args.results))


if __name__ == "__main__":
    main()
