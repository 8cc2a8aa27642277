#!/usr/bin/python3
"""The readings matrix of the Chapter 5 seed studies (docs/RESULTS.md §5, docs/CLAIMS.md).

Every reading sets all five switches explicitly, so a run does not depend on the binary's
defaults. The study varies one switch at a time from the defaults, plus the all-thesis and the
all-deviation combinations (docs/DEVIATIONS.md K1, K8, K9, K10, I6):

  switch                  thesis side (printed)       deviation side
  svr.bias_coefficient    thesis  (1 - gamma)b        absorbing  c_t = 1 - gamma(1 - d_t)
  api.terminal            bootstrap (no special case) absorbing  (Q(terminal) = 0)
  kernel.sigma_reading    weight                      bandwidth
  api.formulation         merged_sa (§3.11)           per_transition (default auto: merged_sa on
                                                      finite domains, per_transition on continuous ones)
  api.next_state_policy   greedy (Algorithms 1, 3)    epsilon_greedy (0.1, averaged)

The defaults are the printed form where it is well-defined and `absorbing` for terminal states.
For each (reading, config) it runs continuous_seeds.py (one `apibrm sweep` of the seeds, with the
reading's switches as --set) and copies its seeds.csv and summary.md to
RESULTS/READING/CONFIG.{seeds.csv,summary.md}; the run folders stay under --work. The name
`reference` instead scores the reference controllers (apibrm reference) into RESULTS/reference/. A pair whose
seeds.csv already exists is skipped unless --redo, so an interrupted study resumes.

The reading low_rank_500s (online.solver = low_rank, online.rank = 200) runs the bicycle configs
at their full 500 s, Method-2 and Method-3; the others run the bicycle at 50 s.

usage: readings_study.py --bin build/release/apibrm [--readings defaults,bias_absorbing,...]
                         [--configs inverted_pendulum_online,...] [--seeds 1-5] [--jobs 2]
                         [--results docs/results/readings] [--work /tmp/readings]
"""
import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

DEFAULTS = {"svr.bias_coefficient": "thesis", "api.terminal": "absorbing", "kernel.sigma_reading": "weight",
            "api.formulation": "auto", "api.next_state_policy": "greedy"}
THESIS = {"svr.bias_coefficient": "thesis", "api.terminal": "bootstrap", "kernel.sigma_reading": "weight",
          "api.formulation": "merged_sa", "api.next_state_policy": "greedy"}
DEVIATION = {"svr.bias_coefficient": "absorbing", "api.terminal": "absorbing", "kernel.sigma_reading": "bandwidth",
             "api.formulation": "per_transition", "api.next_state_policy": "epsilon_greedy"}


def one_switch(key, value):
    r = dict(DEFAULTS)
    r[key] = value
    return r


READINGS = {
    "defaults": DEFAULTS,
    "bias_absorbing": one_switch("svr.bias_coefficient", "absorbing"),
    "terminal_bootstrap": one_switch("api.terminal", "bootstrap"),
    "sigma_bandwidth": one_switch("kernel.sigma_reading", "bandwidth"),
    "samples_merged": one_switch("api.formulation", "merged_sa"),
    "next_state_epsilon_greedy": one_switch("api.next_state_policy", "epsilon_greedy"),
    "all_thesis": THESIS,
    "all_deviation": DEVIATION,
    # Not a switch of the thesis but an approximation (DEVIATIONS I7): the online policy evaluation on
    # online.rank landmarks, which makes the bicycle's full 500 s runs fit. Run on the bicycle only.
    "low_rank_500s": dict(DEFAULTS, **{"online.solver": "low_rank", "online.rank": "200"}),
}

# The bicycle at 50 s of simulated time until the full runs fit (docs/RESULTS.md §3).
SHORT_BICYCLE = ["online.steps=5000", "online.explore_end_step=2000", "evaluation.every=0"]
# name -> extra sets; a name with a folder (offline/...) is a config under experiments/configs/ there.
CONFIGS = {
    "inverted_pendulum_online": [],
    "cart_pole_online": [],
    "car_on_hill_online": [],
    "car_on_hill_online_local": [],
    "car_on_hill_growth": [],
    "bicycle_balance_online": SHORT_BICYCLE,
    "bicycle_ride_online": SHORT_BICYCLE,
    "offline/inverted_pendulum_lagoudakis_parr": [],  # Method-1 on the data of Lagoudakis & Parr (§5.6)
}


# A reading run on some configs only, with its own extra sets in place of CONFIGS': the low-rank
# reading runs the bicycle at its full 500 s (Method-2 and Method-3).
READING_CONFIGS = {
    "low_rank_500s": {"bicycle_balance_online": [], "bicycle_ride_online": [], "bicycle_balance_growth": [],
                      "bicycle_ride_growth": []},
}


def configs_of(reading):
    return READING_CONFIGS.get(reading, CONFIGS)


def stem(config):
    return os.path.basename(config)


# Not a reading: the reference controllers (apibrm reference), scored on the same grids and seeds.
REFERENCE = "reference"


def reading_sets(name):
    return [] if name == REFERENCE else [f"{k}={v}" for k, v in READINGS[name].items()]


def run_pair(args, reading, config):
    dest = os.path.join(args.results, reading)
    seeds_csv = os.path.join(dest, f"{stem(config)}.seeds.csv")
    if os.path.exists(seeds_csv) and not args.redo:
        print(f"skip {reading}/{config}: {seeds_csv} exists", flush=True)
        return
    work = os.path.join(args.work, reading, stem(config))
    cmd = [sys.executable, os.path.join(HERE, "continuous_seeds.py"), "--bin", args.bin,
           "--config", os.path.join(ROOT, "experiments", "configs", config + ".toml"),
           "--seeds", args.seeds, "--jobs", str(args.jobs), "--out", work, "--reuse"]
    if reading == REFERENCE:
        cmd += ["--command", "reference"]
    for s in reading_sets(reading) + configs_of(reading)[config]:
        cmd += ["--set", s]
    print(f"run {reading}/{config}: seeds {args.seeds}", flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    os.makedirs(dest, exist_ok=True)
    for src, dst in (("seeds.csv", seeds_csv), ("summary.md", os.path.join(dest, f"{stem(config)}.summary.md"))):
        shutil.copyfile(os.path.join(work, src), dst + ".tmp")
        os.replace(dst + ".tmp", dst)
    print(f"done {reading}/{config}", flush=True)


def legend():
    """readings.csv: every reading in the study's order with its switches and, for a reading run on
    some configs only, those configs (the ledger's legend; the exact rows skip such a reading)."""
    return "reading,switches,configs\n" + "".join(
        f"{name},{' '.join(reading_sets(name))},{' '.join(READING_CONFIGS.get(name, {}))}\n" for name in READINGS)


def write_legend(results):
    os.makedirs(results, exist_ok=True)
    path = os.path.join(results, "readings.csv")
    with open(path + ".tmp", "w") as f:
        f.write(legend())
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--readings", default=",".join(READINGS))
    ap.add_argument("--configs", default="", help="default: every config of each reading")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--results", default=os.path.join(ROOT, "docs", "results", "readings"))
    ap.add_argument("--work", default="/tmp/readings")
    ap.add_argument("--redo", action="store_true", help="re-run pairs whose seeds.csv exists")
    ap.add_argument("--list", action="store_true", help="print every reading's switches and exit")
    args = ap.parse_args()
    if args.list:
        write_legend(args.results)
        for name in READINGS:
            print(name + ": " + " ".join(reading_sets(name)))
        return
    for name in args.readings.split(","):
        if name not in READINGS and name != REFERENCE:
            sys.exit(f"--readings: unknown reading {name!r} (known: {', '.join(READINGS)})")
    known = set(CONFIGS).union(*READING_CONFIGS.values())
    for name in filter(None, args.configs.split(",")):
        if name not in known:
            sys.exit(f"--configs: unknown config {name!r} (known: {', '.join(sorted(known))})")
    write_legend(args.results)
    args.bin = os.path.abspath(args.bin)
    for reading in args.readings.split(","):
        configs = configs_of(reading)
        for config in filter(None, args.configs.split(",")) or configs:
            if config in configs:
                run_pair(args, reading, config)


if __name__ == "__main__":
    main()
