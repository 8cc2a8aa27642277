#!/usr/bin/python3
"""Our extra-trees fitted Q iteration against scikit-learn's ExtraTreesRegressor used the same way,
on the car on the hill (Ernst, Geurts & Wehenkel 2005; thesis §5.8), seed by seed.

For each seed S:
  ours     `apibrm run experiments/configs/offline/car_on_hill_iid.toml
            --set experiment.algorithm=fqi_extra_trees --seed S`: its score from the manifest, and
            its transitions.csv (10 000 i.i.d. samples);
  sklearn  fitted Q iteration on that same transitions.csv, with ExtraTreesRegressor(M trees, every
           input a candidate, min_samples_split = n_min, no bootstrap, random_state from S and k),
           for the same N iterations. It is scored here on the same grid (17 x 17 initial states
           over [-1, 1] x [-3, 3], one run each, 300 steps, discounted return, gamma 0.95) by a
           Python copy of the domain (Euler, 100 sub-steps of 1 ms per 0.1 s control step).

The Python copy is checked first, and the script stops if either check fails:
  - its transitions against `apibrm simulate car_on_hill` on random action sequences (1e-9: simulate
    prints 12 significant digits);
  - its score of a saved LSPI model (linear_model.json, the same data, seed 1) against apibrm's own
    score of that model (1e-9).
Prints both scores per seed, their means with 95 % t intervals, and whether the intervals overlap.

usage: fqi_vs_sklearn.py --bin build/release/apibrm [--seeds 1-10] [--work /tmp/fqi_vs_sklearn]
                         [--iterations 50] [--trees 50] [--n-min 2]
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np
from sklearn.ensemble import ExtraTreesRegressor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CONFIG = os.path.join(ROOT, "experiments", "configs", "offline", "car_on_hill_iid.toml")
M, G, FORCE, DT, SUB, GAMMA, P_MAX, V_MAX = 1.0, 9.81, 4.0, 0.1, 0.001, 0.95, 1.0, 3.0
sys.path.insert(0, os.path.join(ROOT, "paper_figures"))
from figlib.stats import t975  # noqa: E402  (the one Python copy of the t quantiles)


def hill_d1(p):
    return np.where(p < 0, 2 * p + 1, 1.0 / np.power(1 + 5 * p * p, 1.5))


def hill_d2(p):
    return np.where(p < 0, 2.0, -15.0 * p / np.power(1 + 5 * p * p, 2.5))


def step(p, v, a):
    """Vectorised CarOnHill::step from non-terminal states: next p, v, reward, terminal."""
    u = np.where(a == 1, FORCE, -FORCE)
    n = int(round(DT / SUB))
    h = DT / n
    for _ in range(n):
        h1, h2 = hill_d1(p), hill_d2(p)
        den = 1 + h1 * h1
        acc = u / (M * den) - G * h1 / den - v * v * h1 * h2 / den
        p, v = p + h * v, v + h * acc
    fail = (p < -P_MAX) | (np.abs(v) > V_MAX)
    goal = (p > P_MAX) & (np.abs(v) <= V_MAX)
    return p, v, np.where(fail, -1.0, np.where(goal, 1.0, 0.0)), fail | goal


def score(q_values):
    """Mean discounted return over the 17 x 17 grid, 300 steps; q_values(P, V) -> (n, 2) array."""
    p, v = (g.ravel() for g in np.meshgrid(np.linspace(-1, 1, 17), np.linspace(-3, 3, 17), indexing="ij"))
    ret, disc = np.zeros(p.size), 1.0
    alive = ~((np.abs(p) > P_MAX) | (np.abs(v) > V_MAX))
    for _ in range(300):
        if not alive.any():
            break
        idx = np.flatnonzero(alive)
        q = q_values(p[idx], v[idx])
        a = (q[:, 1] > q[:, 0]).astype(int)  # ties to action 0, as apibrm
        np_, nv, r, term = step(p[idx], v[idx], a)
        ret[idx] += disc * r
        p[idx], v[idx] = np_, nv
        alive[idx[term]] = False
        disc *= GAMMA
    return ret.mean()


def check_simulator(binary):
    rng = np.random.default_rng(7)
    for _ in range(5):
        s = rng.uniform([-0.9, -2.5], [0.9, 2.5])
        acts = rng.integers(0, 2, 30)
        out = subprocess.run([binary, "simulate", "car_on_hill", "--state", f"{s[0]!r},{s[1]!r}",
                              "--actions", ",".join(map(str, acts))], capture_output=True, text=True, check=True).stdout
        rows = [r.split(",") for r in out.strip().split("\n")[1:]]
        p, v = np.array([s[0]]), np.array([s[1]])
        for k, row in enumerate(rows[:-1]):
            if abs(float(row[1]) - p[0]) > 1e-9 or abs(float(row[2]) - v[0]) > 1e-9:
                sys.exit(f"fqi_vs_sklearn: the Python car differs from apibrm simulate at step {k}: {row} against {p[0]}, {v[0]}")
            p, v, _, term = step(p, v, np.array([int(row[3])]))
            if term[0]:
                break


def linear_q(model):
    g = model["rbf_grid"]
    c, w = np.array(g["centres"]), np.array(g["widths"])
    weights = np.array(model["weights"]).reshape(model["num_actions"], -1)

    def q(p, v):
        x = np.stack([p, v], axis=1)
        phi = np.exp(-0.5 * (((x[:, None, :] - c[None, :, :]) / w) ** 2).sum(axis=2))
        phi = np.hstack([np.ones((x.shape[0], 1)), phi])
        return phi @ weights.T
    return q


def run_apibrm(binary, out, seed, *sets):
    cmd = [binary, "run", CONFIG, "--seed", str(seed), "--out", out, "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "manifest.json")) as f:
        return json.load(f)["results"]


def check_scorer(binary, work):
    out = os.path.join(work, "lspi-check")
    theirs = run_apibrm(binary, out, 1, "experiment.algorithm=lspi")["score"]
    with open(os.path.join(out, "linear_model.json")) as f:
        ours = score(linear_q(json.load(f)))
    if abs(ours - theirs) > 1e-9:
        sys.exit(f"fqi_vs_sklearn: the Python score of apibrm's LSPI model is {ours!r}, apibrm's is {theirs!r}")
    print(f"checks: the Python car equals apibrm simulate; it scores apibrm's LSPI model {ours:.6f} (apibrm: {theirs:.6f})")


def sklearn_fqi(transitions, seed, iterations, trees, n_min):
    data = np.genfromtxt(transitions, delimiter=",", names=True)
    X = np.stack([data["p"], data["p_dot"], data["action"]], axis=1)
    nxt = np.stack([data["next_p"], data["next_p_dot"]], axis=1)
    model = None
    for k in range(1, iterations + 1):
        y = data["reward"].copy()
        if model is not None:
            q = np.stack([model.predict(np.hstack([nxt, np.full((len(y), 1), a)])) for a in (0, 1)], axis=1)
            y += np.where(data["terminal"] > 0, 0.0, GAMMA * q.max(axis=1))
        model = ExtraTreesRegressor(n_estimators=trees, max_features=1.0, min_samples_split=n_min, bootstrap=False,
                                    random_state=seed * 1000 + k, n_jobs=2).fit(X, y)
    return lambda p, v: np.stack([model.predict(np.stack([p, v, np.full(p.size, a)], axis=1)) for a in (0, 1)], axis=1)


def interval(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, math.nan
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, t975(n - 1) * sd / math.sqrt(n)


def seeds_of(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "apibrm"))
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--work", default="/tmp/fqi_vs_sklearn")
    ap.add_argument("--iterations", type=int, default=50)
    ap.add_argument("--trees", type=int, default=50)
    ap.add_argument("--n-min", type=int, default=2)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    check_simulator(args.bin)
    check_scorer(args.bin, args.work)
    ours, theirs = [], []
    print("| seed | ours | scikit-learn |\n|---|---|---|", flush=True)
    for seed in seeds_of(args.seeds):
        out = os.path.join(args.work, f"ours-{seed}")
        r = run_apibrm(args.bin, out, seed, "experiment.algorithm=fqi_extra_trees", f"fqi.iterations={args.iterations}",
                       f"fqi.trees={args.trees}", f"fqi.n_min={args.n_min}")
        ours.append(r["score"])
        theirs.append(score(sklearn_fqi(os.path.join(out, "transitions.csv"), seed, args.iterations, args.trees, args.n_min)))
        print(f"| {seed} | {ours[-1]:.4f} | {theirs[-1]:.4f} |", flush=True)
    (mo, ho), (mt, ht) = interval(ours), interval(theirs)
    overlap = mo - ho <= mt + ht and mt - ht <= mo + ho
    print(f"\nours         {mo:.4f} ± {ho:.4f} (95 % t interval, {len(ours)} seeds)")
    print(f"scikit-learn {mt:.4f} ± {ht:.4f}")
    print(f"intervals overlap: {'undecided (one seed)' if math.isnan(ho) else 'yes' if overlap else 'NO'}")


if __name__ == "__main__":
    main()
