#!/usr/bin/python3
"""The thesis' grid search rerun (docs/RESULTS.md §7): one `apibrm sweep` per Chapter 5 set-up.

The thesis chose (Σ, C, ε) "using a grid search ... looking at the resulting performance" (line
7919) and prints one cell per set-up. Each sweep here is a grid around the printed cell: σ at ½, 1,
2 and 4 times the printed σ, C in {1, 10, 100}, ε in {0.001, 0.01, 0.1}; screening on seeds 1-3
with the final policy scored only (evaluation.every = 0), two selections (the claim's metric alone,
and under the thesis' sparsity claim), each chosen cell confirmed on seeds 11-20 with the
set-up's full evaluation. The confirmation is the result; the screening only chooses. A cell
whose screening run times out cannot be selected; --skip-failed-cells makes none of its other
screening seeds (recorded as skipped; the car on the hill's, the pendulum's and the Lagoudakis &
Parr sweeps, recorded before the flag, ran them all).

Every sweep is resumable: run the same command again and only the missing runs are made. When the
work folder has no sweep.csv but the recorded one under --results exists, the recorded table is
copied in first, so a study continues on a fresh machine from what was committed. After each
sweep (and with --record, from whatever a running sweep has written so far) its tables are
copied to RESULTS/SETUP/ (sweep.json, sweep.csv, summary.csv, selection.csv). Then the set-up's
baselines run on the confirmation seeds (apibrm compare: RESULTS/SETUP/baselines.comparison.csv),
so that the ledger compares them with the confirmed cell on the same seeds.

usage: parameter_study.py --bin build/release/apibrm [--setups pendulum,cart_pole,...] [--jobs 2] [--threads 0]
                          [--work /tmp/parameter_study] [--results docs/results/sweeps]
                          [--print] [--record] [--sequential]
"""
import argparse
import csv
import filecmp
import io
import os
import shutil
import subprocess
import tempfile
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CONFIGS = os.path.join(ROOT, "experiments", "configs")

C_VALUES = "1,10,100"
EPSILON_VALUES = "0.001,0.01,0.1"
SIGMA_FACTORS = [0.5, 1, 2, 4]
SCREEN_SEEDS = "1-3"
CONFIRM_SEEDS = "11-20"
# --sequential (docs/RESULTS.md §7): a chosen cell's confirmation continues in batches, 10 -> 20 -> 40
# seeds, while its metric's interval holds the claim's threshold (`apibrm check claims --thresholds`).
# The first look is the recorded confirmation (seeds 11-20); the later seeds, 101-130, are used
# nowhere else in the project's studies (the readings 1-10, screening 1-3, the solver studies 21-30,
# 41-43, 51-60). The correction is the betting confidence sequence over the metric's range [0, 1]
# (valid for the bimodal seeds of the pendulum, where a t interval is not: sequential_confirmation.h).
SEQUENTIAL = {"seeds": "11-20,101-130", "looks": "10,20,40", "correction": "betting", "range": "0:1"}
# The bicycle at 50 s of its 500 s (docs/RESULTS.md §3), as in the readings matrix.
SHORT_BICYCLE = ["online.steps=5000", "online.explore_end_step=2000", "evaluation.every=0"]
ABSORBING = ["svr.bias_coefficient=\"absorbing\""]

# The absorbing bias form makes about half of the samples support vectors and a run 6-12 times as
# long as under the defaults (docs/results/readings/bias_absorbing: 366 s for the pendulum, 343 s
# for the cart-pole); its grid drops the widest σ and the extremes of C and ε to fit the budget.
COARSE = {"sigma_factors": [0.5, 1, 2], "C": "1,10", "epsilon": "0.01,0.1"}
# The bicycle keeps a quarter of its samples as support vectors at 50 s (docs/results/readings:
# 70 s and 95 s a run at the printed cell), and denser cells run longer, as the car on the hill's
# did (σ 4-8 at ε = 0.001: 500-900 s, timeouts). Its grid keeps every σ, since the balancing steps
# grow with σ (screening: about 80, 110 and 135 steps at σ ×½, 1, 2), and drops C = 100 and
# ε = 0.001: over σ ×½-2, C 1 and 10, ε 0.01 and 0.1 change the steps by less than their seed
# spread (docs/results/sweeps/bicycle_balance/summary.csv).
BICYCLE = {"sigma_factors": SIGMA_FACTORS, "C": "1,10", "epsilon": "0.01,0.1"}


ONLINE_BASELINES = "lspi,q_learning"


def setup(config, sigma, metric, sparsity, sets=(), screen_sets=("evaluation.every=0",), timeout=900, grid=None,
          baselines=ONLINE_BASELINES, retry_failed=False):
    """A set-up: its config, printed σ, the claim's metric (with tie-breakers), the sparsity bound,
    the --set of every run and --screen-set of the screening, the per-run timeout (s) that bounds
    a dense cell, its grid (the full one unless given), and whether its sweep makes the runs that
    failed or timed out again (under the timeout given here, longer than the one they were killed at)."""
    g = {"sigma_factors": SIGMA_FACTORS, "C": C_VALUES, "epsilon": EPSILON_VALUES}
    g.update(grid or {})
    return {"config": config, "sigma": sigma, "metric": metric, "sparsity": sparsity, "sets": list(sets),
            "screen_sets": list(screen_sets), "timeout": timeout, "grid": g, "baselines": baselines,
            "retry_failed": retry_failed}


BALANCE = "survived_fraction/score"
GOAL = "trajectory_goal/goal_fraction/score"
SETUPS = {
    "pendulum": setup("inverted_pendulum_online", 0.5, BALANCE, 0.05),
    "lagoudakis_parr": setup("offline/inverted_pendulum_lagoudakis_parr", 0.5, "score", 0.05,
                             screen_sets=["evaluation.every_iteration=false"], baselines="lspi,fqi_extra_trees"),
    "car_on_hill": setup("car_on_hill_online", 2.0, GOAL, 0.10),
    "cart_pole": setup("cart_pole_online", 1.0, BALANCE, 0.10, timeout=1200),
    "bicycle_balance": setup("bicycle_balance_online", 1.5, "survived_fraction/balancing_steps", 0.05, sets=SHORT_BICYCLE,
                             screen_sets=[], timeout=1200, grid=BICYCLE),
    "bicycle_ride": setup("bicycle_ride_online", 1.5, GOAL, 0.05, sets=SHORT_BICYCLE, screen_sets=[], timeout=1200,
                          grid=BICYCLE),
    # A baseline does not depend on API-BRMε's bias form: the absorbing set-ups share the defaults'.
    "pendulum_absorbing": setup("inverted_pendulum_online", 0.5, BALANCE, 0.05, sets=ABSORBING, timeout=1800, grid=COARSE,
                                baselines=""),
    # Its σ 2, C 10, ε 0.01 cell timed out at 1800 s on screening seed 2 (seed 1: 1239 s); it is made
    # again under 3600 s, at most 2 CPU hours for seeds 2 and 3 (docs/RESULTS.md §7). The cart-pole's
    # σ × 4 cells at ε 0.001 and 0.01 are not: 18 runs past 1200 s each (RESULTS states their cost).
    "cart_pole_absorbing": setup("cart_pole_online", 1.0, BALANCE, 0.10, sets=ABSORBING, timeout=3600, grid=COARSE,
                                 baselines="", retry_failed=True),
}
TABLES = ["sweep.json", "sweep.csv", "summary.csv", "selection.csv"]


def thresholds(binary, results):
    """{config: (statistic, threshold)} of the Chapter 5 performance claims, from the ledger."""
    out = subprocess.run([binary, "check", "claims", "--thresholds", "--recorded", os.path.dirname(os.path.abspath(results))],
                         capture_output=True, text=True, check=True).stdout
    rows = [line.split("\t") for line in out.splitlines() if line]
    return {config: (statistic, float(value)) for claim, config, statistic, value, binary in rows}


def sequential_flags(name, claims):
    """The sweep's flags of --sequential for a set-up, or None when no claim has a threshold on its metric."""
    u = SETUPS[name]
    config = os.path.basename(u["config"])
    statistic = u["metric"].split("/")[0]
    if config not in claims or claims[config][0] != statistic:
        return None
    return ["--confirm-seeds", SEQUENTIAL["seeds"], "--confirm-looks", SEQUENTIAL["looks"], "--threshold", f"{claims[config][1]:.12g}",
            "--correction", SEQUENTIAL["correction"], "--metric-range", SEQUENTIAL["range"]]


def sweep_command(binary, name, jobs, work, threads=0, sequential=None):
    u = SETUPS[name]
    g = u["grid"]
    sigmas = ",".join(f"{f * u['sigma']:g}" for f in g["sigma_factors"])
    cmd = [binary, "sweep", os.path.join(CONFIGS, u["config"] + ".toml")]
    for s in u["sets"]:
        cmd += ["--set", s]
    cmd += ["--grid", f"kernel.sigma={sigmas}", "--grid", f"svr.C={g['C']}", "--grid", f"svr.epsilon={g['epsilon']}",
            "--seeds", SCREEN_SEEDS]
    for s in u["screen_sets"]:
        cmd += ["--screen-set", s]
    metric = u["metric"]
    # The sparse selection needs a support vector: a cell with none is degenerate (Q̂ its bias alone), not sparse.
    cmd += ["--select", metric, "--select", f"{metric},support_fraction_last<{u['sparsity']:g},n_support_last>=1"]
    cmd += sequential if sequential else ["--confirm-seeds", CONFIRM_SEEDS]
    cmd += ["--retry-failed"] if u["retry_failed"] else []
    cmd += ["--timeout", str(u["timeout"]), "--skip-failed-cells", "--jobs", str(jobs), "--threads", str(threads), "--out", os.path.join(work, name)]
    return cmd


def confirmed_seeds(work, name):
    """The seeds of the set-up's confirmation runs that finished (its working sweep.csv), in order:
    CONFIRM_SEEDS, and the later looks' seeds where --sequential ran them."""
    path = os.path.join(work, name, "sweep.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        seeds = {int(r["seed"]) for r in csv.DictReader(f) if r["phase"] == "confirm" and r["status"] == "ok"}
    return sorted(seeds)


def baselines(binary, name, jobs, work, results):
    """The set-up's baselines on the confirmation seeds (apibrm compare, the same data and scoring),
    so that the ledger pairs them by seed with the confirmed cell: RESULTS/SETUP/baselines.comparison.csv.
    A sequential confirmation's later seeds, its own and its absorbing twin's, are added to the
    recorded table (its rows are kept): run the twin first for its seeds to be among them."""
    u = SETUPS[name]
    dst = os.path.join(results, name, "baselines.comparison.csv")
    if not u["baselines"]:
        return
    have, header, rows = set(), None, []
    if os.path.exists(dst):
        with open(dst, newline="") as f:
            lines = f.read().splitlines()
        header, rows = lines[0], lines[1:]
        have = {int(r["seed"]) for r in csv.DictReader(io.StringIO("\n".join(lines)))}
    # The absorbing set-up shares these baselines (claims/tuned.h): its confirmation seeds count too.
    wanted = sorted(set(parse_seed_list(CONFIRM_SEEDS)) | set(confirmed_seeds(work, name)) | set(confirmed_seeds(work, name + "_absorbing")))
    missing = [x for x in wanted if x not in have]
    if not missing:
        return
    out = os.path.join(work, name + ".baselines")
    seeds = ",".join(str(x) for x in missing)
    cmd = [binary, "compare", os.path.join(CONFIGS, u["config"] + ".toml"), "--algorithms", u["baselines"], "--seeds", seeds,
           "--out", out, "--overwrite", "--threads", str(jobs)]
    for s in u["sets"]:
        cmd += ["--set", s]
    print(f"== {name}: baselines {u['baselines']} on seeds {seeds}", flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=dict(os.environ, APIBRM_NO_PROGRESS="1"))
    with open(os.path.join(out, "comparison.csv")) as f:
        made = f.read().splitlines()
    if header is not None and made[0] != header:
        sys.exit(f"parameter_study.py: {dst}: its columns differ from apibrm compare's; move it aside to remake it")
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    with open(dst + ".tmp", "w") as f:
        f.write("\n".join([made[0]] + rows + made[1:]) + "\n")
    os.replace(dst + ".tmp", dst)


def parse_seed_list(text):
    """'11-20,101-130' as the list of its seeds."""
    out = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        out += range(int(lo), int(hi or lo) + 1)
    return out


def record(name, work, results):
    """Copies the set-up's tables when its sweep.csv or selection.csv has changed: a resumed sweep
    that made no run and chose as before leaves the recorded tables as they are (its summary, rebuilt
    from the 12-digit CSV, can differ in the last digit, and its sweep.json names this sitting's
    --jobs); one that chose or judged anew (--sequential's looks, a changed selection) records all."""
    src, dst = os.path.join(work, name), os.path.join(results, name)
    if all(filecmp_same(os.path.join(src, t), os.path.join(dst, t)) for t in ("sweep.csv", "selection.csv")):
        return
    os.makedirs(dst, exist_ok=True)
    for t in TABLES:
        if os.path.exists(os.path.join(src, t)):
            shutil.copyfile(os.path.join(src, t), os.path.join(dst, t))


def filecmp_same(a, b):
    return os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)


def regenerate(binary, results):
    """RESULTS §7 (tables and plots, with Debian's Python and its matplotlib) and docs/CLAIMS.md from
    the recorded tables, so that the documents and the records cannot drift apart."""
    docs = os.path.join(ROOT, "docs")
    subprocess.run(["/usr/bin/python3", os.path.join(HERE, "sweep_tables.py"), "--results", os.path.dirname(results),
                    "--update", os.path.join(docs, "RESULTS.md")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        # From the source folder with a relative --recorded, as docs/CLAIMS.md names it (cli_test compares).
        subprocess.run([binary, "check", "claims", "--recorded", os.path.relpath(os.path.dirname(results), ROOT), "--out",
                        os.path.join(tmp, "claims")], check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
        shutil.copyfile(os.path.join(tmp, "claims", "claims.md"), os.path.join(docs, "CLAIMS.md"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--setups", default=",".join(SETUPS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--threads", type=int, default=0,
                    help="threads of each run (0: the cores divided by --jobs); 1 with --jobs 1 leaves a core free")
    ap.add_argument("--work", default="/tmp/parameter_study")
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", "sweeps"))
    ap.add_argument("--print", action="store_true", help="print each sweep's command and run nothing")
    ap.add_argument("--record", action="store_true",
                    help="copy the tables written so far to --results, regenerate RESULTS §7 and docs/CLAIMS.md, and run nothing")
    ap.add_argument("--baselines-only", action="store_true", help="run only the baselines on the confirmation seeds")
    ap.add_argument("--sequential", action="store_true",
                    help="continue each chosen cell's confirmation in batches (SEQUENTIAL) until its claim's threshold is decided")
    args = ap.parse_args()
    names = args.setups.split(",")
    for n in names:
        if n not in SETUPS:
            sys.exit(f"parameter_study.py: --setups {n}: must be one of {', '.join(SETUPS)}")
    claims = thresholds(os.path.abspath(args.bin), args.results) if args.sequential else {}
    for n in names:
        flags = sequential_flags(n, claims) if args.sequential else None
        if args.sequential and flags is None:
            print(f"== {n}: no Chapter 5 claim has a threshold on its metric; not continued sequentially", flush=True)
            continue
        cmd = sweep_command(os.path.abspath(args.bin), n, args.jobs, args.work, args.threads, flags)
        if args.print:
            print(" ".join(f"'{c}'" if any(ch in c for ch in "<>\"/ ") else c for c in cmd))
            continue
        if args.record:
            record(n, args.work, args.results)
            continue
        if args.baselines_only:
            baselines(os.path.abspath(args.bin), n, args.jobs, args.work, args.results)
            continue
        os.makedirs(os.path.join(args.work, n), exist_ok=True)
        recorded = os.path.join(args.results, n, "sweep.csv")
        if not os.path.exists(os.path.join(args.work, n, "sweep.csv")) and os.path.exists(recorded):
            shutil.copyfile(recorded, os.path.join(args.work, n, "sweep.csv"))
        print(f"== {n}", flush=True)
        rc = subprocess.run(cmd).returncode
        record(n, args.work, args.results)
        if rc not in (0, 3):  # 3: finished, with failed runs in its tables
            sys.exit(f"parameter_study.py: the sweep of {n} exited {rc}")
        baselines(os.path.abspath(args.bin), n, args.jobs, args.work, args.results)
    if args.record or not args.print:
        regenerate(os.path.abspath(args.bin), args.results)


if __name__ == "__main__":
    main()
