#!/usr/bin/python3
"""The circle testbed's rate study (docs/RESULTS.md §4, docs/DEVIATIONS.md T14-T15).

`apibrm check rate` on experiments/configs/checks/circle.toml for each cell of
    the periodic kernel's b in {2, 3, 4}            (alpha = 1/b),
    the reward's decay q at the edge of H and inside (edge: (b + 1)/2 + 0.05, inside: (b + 1)/2 + 0.5;
                                                      ||Q^pi||_H is finite iff q > (b + 1)/2),
    the next-state term: 1 or 8 draws per transition (1: the single-sample loss; 8: its bias / 8), or
      "ex", the exact expectation (sampling.next_state = expectation, svr.epsilon = 1e-5: without
      next-state noise in the loss the tube would be the only floor),
    the solver: the exact dual (SMO; n up to ~12 800) or, suffix _lr, the low-rank primal (1000
      pivoted-Cholesky landmarks for b = 2, 400 for b = 3, 4, whose spectra fall faster;
      l_{eps,Delta} with Delta - eps = 1e-4; n up to 102 400), which gives the dual's Q-hat to 0.2 % at
      n <= 4000 (tests/theory_checks/circle_solvers_test.cc) and, on the same seeds, the dual cells' rows,
with Theorem 4.2's lambda_n rule (alpha and ||Q^pi0||_H^2 from the truth), api.iterations = 1 (Q-hat_1
of the evaluated policy pi_0), n = 100, 200, ... and 20 repetitions per n.

Each cell grows one n at a time: `check rate --n-max N --resume PREVIOUS` takes the runs already made
and adds those of n = N, and the tables (rate.csv, rate_fit.csv, manifest.json) are copied to
RESULTS/CELL/ after every step, each atomically (rate_local.csv too). So the study stops anywhere (killed, session over)
and goes on from what was recorded: run the same command again, on any machine.

usage: circle_rate_study.py [--bin build/release/apibrm] [--cells b2_q2_d1,b2_q2_d1_lr,...] [--n-max 25600]
                            [--reps 20] [--threads 0] [--work /tmp/circle_rate_study]
                            [--results docs/results/circle] [--smoke] [--list] [--table]

--table prints the recorded cells' slopes as a markdown table (docs/results/circle/README.md) and runs
nothing. A cell name with the suffix _sN (N >= 1), e.g. b2_q2_ex_s2, is that cell on `check rate
--seed-stream N`: data sets that took no part in any choice, for confirming one (by default --table
lists every recorded folder, confirmations included).
"""
import csv
import argparse
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CONFIG = os.path.join(ROOT, "experiments", "configs", "checks", "circle.toml")
TABLES = ["rate.csv", "rate_fit.csv", "rate_local.csv", "manifest.json"]
N_MIN = 100
EXACT = ["sampling.next_state=expectation", "svr.epsilon=1e-5"]


def low_rank(b, exact):
    """The low-rank primal's overrides: its rank by b (400 landmarks give b = 3, 4 what 1000 give b = 2)."""
    return ["api.solver=low_rank", f"online.rank={1000 if b == 2 else 400}", "online.rank_tolerance=1e-10",
            "svr.delta=" + ("0.00011" if exact else "0.0101")]


def cells():
    """The study's cells by name, each with the --set overrides that make it."""
    out = {}
    for b in (2, 3, 4):
        for where, q in (("edge", (b + 1) / 2 + 0.05), ("inside", (b + 1) / 2 + 0.5)):
            for draws in (1, 8, "ex"):
                term = EXACT if draws == "ex" else [f"sampling.next_state_draws={draws}"]
                for solver, extra in (("", []), ("_lr", low_rank(b, draws == "ex"))):
                    name = f"b{b}_q{q:g}_{'ex' if draws == 'ex' else f'd{draws}'}{solver}"
                    out[name] = {"b": b, "q": q, "where": where, "draws": draws,
                                 "sets": [f"kernel.b={b}", f"domain.reward_decay={q:g}"] + term + extra}
    return out


def recorded_n_max(folder):
    """The largest n that the recorded tables in folder hold (0: none)."""
    try:
        with open(os.path.join(folder, "manifest.json")) as f:
            return int(json.load(f)["options"]["n_max"])
    except (OSError, ValueError, KeyError):
        return 0


def record(src, dst):
    os.makedirs(dst, exist_ok=True)
    for t in TABLES:
        shutil.copyfile(os.path.join(src, t), os.path.join(dst, t) + ".tmp")
        os.replace(os.path.join(dst, t) + ".tmp", os.path.join(dst, t))


def split_stream(name):
    """("b2_q2_ex", 2) for "b2_q2_ex_s2" (a confirmation on check rate's --seed-stream 2), (name, 0) otherwise."""
    base, _, tail = name.rpartition("_s")
    return (base, int(tail)) if base and tail.isdigit() and int(tail) > 0 else (name, 0)


def run_cell(args, name, cell):
    """Grows the cell's recorded sweep one n at a time up to --n-max."""
    dst = os.path.join(args.results, name)
    stream = split_stream(name)[1]
    n_min = 40 if args.smoke else N_MIN
    n = max(recorded_n_max(dst), n_min)
    sets = cell["sets"] + ["api.iterations=1"] + (["domain.reward_terms=50", "kernel.terms=100"] if args.smoke else [])
    while n * 2 <= args.n_max:
        n *= 2
        out = os.path.join(args.work, name, f"n{n}")
        cmd = [args.bin, "check", "rate", CONFIG, "--c-rule", "lambda", "--n-min", str(n_min), "--n-max", str(n),
               "--reps", str(args.reps), "--bootstrap", str(args.bootstrap), "--threads", str(args.threads),
               "--out", out, "--overwrite", "--seed-stream", str(stream)]
        for s in sets:
            cmd += ["--set", s]
        if recorded_n_max(dst):
            cmd += ["--resume", dst]
        print(f"{name}: n <= {n}", flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        record(out, dst)


def fit_rows(folder):
    """rate_fit.csv's rows by (quantity, power)."""
    with open(os.path.join(folder, "rate_fit.csv")) as f:
        return {(r["quantity"], int(r.get("power") or 1)): r for r in csv.DictReader(f)}


def table(args, names):
    """The recorded cells: n range, the residual's and q_error's slopes with their intervals, the
    power-law test, and the exponents they stand beside."""
    def slope(r):
        return f"{float(r['slope']):.3f} [{float(r['ci_low']):.3f}, {float(r['ci_high']):.3f}]"

    def test(r):
        p, start = r.get("lack_of_fit_p", ""), r.get("power_law_from", "")
        return f"{float(p):.2g}, from {start or 'none'}" if p else "n/a"

    lines = ["| cell | α | Q^π in H | draws | solver | n | residual slope | power law (p, from n) | residual² slope "
             "| q_error slope | printed | squared reading | minimax |", "|" + "---|" * 13]
    recorded = sorted(os.listdir(args.results)) if os.path.isdir(args.results) else []
    shown = []
    for name in names:
        shown += [name] + [f for f in recorded if f.startswith(name + "_s") and split_stream(f)[0] == name and split_stream(f)[1] > 0]
    for name in shown:
        folder = os.path.join(args.results, name)
        if not os.path.exists(os.path.join(folder, "rate_fit.csv")):
            continue
        cell, fits = cells()[split_stream(name)[0]], fit_rows(folder)
        res, sq, qe = fits[("bellman_residual_l2", 1)], fits.get(("bellman_residual_l2", 2)), fits[("q_error", 1)]
        b = cell["b"]
        lines.append(f"| {name} | 1/{b} | {cell['where']} (q = {cell['q']:g}) | {cell['draws']} | "
                     f"{'low rank' if name.endswith('_lr') else 'dual'} | {N_MIN}..{recorded_n_max(folder)} | {slope(res)} | "
                     f"{test(res)} | {slope(sq) if sq else 'n/a'} | {slope(qe)} | {-1 / (1 + 2 / b):.3f} | "
                     f"{-1 / (2 * (1 + 2 / b)):.3f} | {-1 / (2 * (1 + 1 / b)):.3f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--cells", default=",".join(cells()), help="comma-separated cell names (--list shows them)")
    ap.add_argument("--n-max", type=int, default=25600)
    ap.add_argument("--reps", type=int, default=20)
    ap.add_argument("--bootstrap", type=int, default=1000)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--work", default="/tmp/circle_rate_study")
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", "circle"))
    ap.add_argument("--smoke", action="store_true", help="the test suite's small version (n = 40..N, 50 reward terms)")
    ap.add_argument("--list", action="store_true", help="print the cells and their overrides, run nothing")
    ap.add_argument("--table", action="store_true", help="print the recorded cells' slopes (markdown), run nothing")
    args = ap.parse_args()
    known = cells()
    names = args.cells.split(",")
    for name in names:
        if split_stream(name)[0] not in known:
            raise SystemExit(f"circle_rate_study.py: --cells {name}: not a cell (--list shows them; a suffix _sN: on --seed-stream N)")
    if args.list:
        for name in names:
            print(name, " ".join(known[split_stream(name)[0]]["sets"]))
        return
    if args.table:
        print(table(args, names))
        return
    if args.smoke:
        args.bootstrap = min(args.bootstrap, 20)
    for name in names:
        run_cell(args, name, known[split_stream(name)[0]])


if __name__ == "__main__":
    sys.exit(main())
