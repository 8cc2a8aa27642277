#!/usr/bin/env python3
"""Offline API-BRM-epsilon on the inverted pendulum from arrays you collected yourself, and a plot of Q-hat.

The pendulum's dynamics (thesis §5.6, eq. 5.1) are driven from Python with apibrm.make_domain:
episodes of uniformly random actions from the initial states, as Lagoudakis & Parr's data
(thesis Method-1, §5.4). apibrm.fit_offline learns Q-hat with the thesis' pendulum kernel and SVR
parameters (sigma 0.5, C 10, epsilon 0.01), and matplotlib draws max_a Q-hat(theta, theta_dot) and
the greedy action on a grid. Run from the build tree:
    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/pendulum_offline.py --out pendulum_q.png
"""
import argparse

import numpy as np

import apibrm

CONFIG = {
    "domain": {"name": "inverted_pendulum"},
    "kernel": {"sigma": 0.5},
    "svr": {"C": 10.0, "epsilon": 0.01},
    "api": {"iterations": 5},
}


def collect(domain, episodes, steps, seed):
    rng, draw = apibrm.Rng(seed), np.random.default_rng(seed)
    rows = {"states": [], "actions": [], "rewards": [], "next_states": [], "terminals": []}
    for _ in range(episodes):
        s = domain.reset(rng)
        for _ in range(steps):
            a = int(draw.integers(domain.num_actions))
            r = domain.step(s, a, rng)
            for key, value in zip(rows, (s, a, r.reward, r.next_state, int(r.terminal))):
                rows[key].append(value)
            if r.terminal:
                break
            s = r.next_state
    return {k: np.array(v) for k, v in rows.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=2, help="evaluation episodes per initial state")
    ap.add_argument("--out", default="pendulum_q.png", help="the figure (PNG)")
    args = ap.parse_args()

    domain = apibrm.make_domain("inverted_pendulum")
    data = collect(domain, args.episodes, args.steps, args.seed)
    q = apibrm.fit_offline(data, CONFIG, seed=args.seed)
    last = q.iterations[-1]
    print(f"{len(data['actions'])} transitions, {len(q.iterations)} policy iterations; last: "
          f"{last['n_support']} support vectors of {last['samples']} samples, status {last['status']}")
    score = q.evaluate(evaluation={"runs": args.runs})  # as `apibrm evaluate`: greedy(Q-hat) on the evaluation grid
    print(f"greedy(Q-hat) from {score['evaluation_states']} initial states x {args.runs} runs: balancing steps "
          f"{score['balancing_steps']:.1f}, survived {score['survived_fraction']:.2f}, score {score['score']:.4f}")

    theta, theta_dot = np.linspace(-1.5, 1.5, 121), np.linspace(-6, 6, 121)
    grid = np.array([[t, w] for w in theta_dot for t in theta])
    values = q.values(grid)
    v = values.max(axis=1).reshape(len(theta_dot), len(theta))
    greedy = values.argmax(axis=1).reshape(len(theta_dot), len(theta))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.4), constrained_layout=True)
    extent = [theta[0], theta[-1], theta_dot[0], theta_dot[-1]]
    im = axes[0].imshow(v, origin="lower", extent=extent, aspect="auto", cmap="viridis")
    fig.colorbar(im, ax=axes[0], label="max_a Q-hat(s, a)")
    axes[0].set_title("max_a Q-hat")
    cmap = matplotlib.colors.ListedColormap(["#d95f02", "#dddddd", "#1b9e77"])
    im = axes[1].imshow(greedy, origin="lower", extent=extent, aspect="auto", cmap=cmap, vmin=-0.5, vmax=2.5)
    bar = fig.colorbar(im, ax=axes[1], ticks=[0, 1, 2])
    bar.ax.set_yticklabels(domain.action_names)
    axes[1].set_title("greedy action")
    for ax in axes:
        ax.set_xlabel("theta (rad)")
        ax.set_ylabel("theta_dot (rad/s)")
        ax.scatter(data["states"][:, 0], data["states"][:, 1], s=1, c="k", alpha=0.3)
    fig.suptitle(f"API-BRM-epsilon, inverted pendulum: {len(data['actions'])} transitions (dots)\n"
                 "away from the data, Q-hat is the kernel expansion's extrapolation", fontsize=10)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
