#!/usr/bin/python3
"""Why per-transition API-BRMe fails on chain walk (docs/RESULTS.md), computed exactly.

Compares two candidate action-value functions on the thesis' 8-state chain walk (gamma 0.9, 10%
move failure), under the uniform (s, a) distribution of the random-behaviour data:
  Q^pi*   the exact action values of the optimal policy RRRRLLLL,
  Q_flat  the constant 1/(1 - gamma) = 10 (what the per-transition SVR learns, up to O(0.1)),
and reports two losses with the thesis' eps = 0.01:
  per-transition  E_{s,a} E_{s'}[ l_eps(Q(s,a) - r - gamma V(s')) ]   (eq. 3.24, one sample per transition)
  merged (3.11)   E_{s,a} [ l_eps(Q(s,a) - r - gamma E_{s'} V(s')) ]   (eq. 3.74, averaged Bellman feature)
The per-transition loss prefers Q_flat; the merged loss prefers Q^pi* (the Jensen gap of eq. 3.26).
If run folders are given, also prints max |Q^ - Q_flat| of each run's learned Q^ (q_values.csv).
usage: per_transition_bias.py [RUN_DIR...]
"""
import csv
import sys

import numpy as np

N, GAMMA, NOISE, EPS = 8, 0.9, 0.1, 0.01
REWARD = np.array([0.0] + [1.0] * (N - 2) + [0.0])


def transitions():
    P = np.zeros((2, N, N))
    for s in range(N):
        for a in range(2):
            d = 1 if a == 1 else -1
            P[a, s, min(max(s + d, 0), N - 1)] += 1 - NOISE
            P[a, s, min(max(s - d, 0), N - 1)] += NOISE
    return P


def q_of(policy, P):
    Ppi = np.array([P[policy[s], s] for s in range(N)])
    v = np.linalg.solve(np.eye(N) - GAMMA * Ppi, REWARD)
    return np.stack([REWARD + GAMMA * P[a] @ v for a in range(2)], axis=1)


def losses(q, policy, P):
    v = q[np.arange(N), policy]
    per, merged = 0.0, 0.0
    for s in range(N):
        for a in range(2):
            res = q[s, a] - REWARD[s] - GAMMA * v  # residual for each next state s'
            per += P[a, s] @ np.maximum(0.0, np.abs(res) - EPS)
            merged += max(0.0, abs(q[s, a] - REWARD[s] - GAMMA * P[a, s] @ v) - EPS)
    return per / (2 * N), merged / (2 * N)


P = transitions()
opt = [1, 1, 1, 1, 0, 0, 0, 0]
q_star = q_of(opt, P)
q_flat = np.full((N, 2), 1.0 / (1.0 - GAMMA))
for name, q in (("Q^pi* (RRRRLLLL)", q_star), ("Q_flat = 10", q_flat)):
    per, merged = losses(q, opt, P)
    print(f"{name:18s} per-transition loss {per:.4f}   merged loss {merged:.4f}")
for run in sys.argv[1:]:
    q = np.zeros((N, 2))
    with open(f"{run}/q_values.csv") as f:
        for r in csv.DictReader(f):
            q[int(float(r["state"])) - 1, int(r["action"])] = float(r["q_learned"])
    print(f"{run}: max|Q^ - 10| = {np.abs(q - 10).max():.3f}, max|Q^ - Q^pi*| = {np.abs(q - q_star).max():.3f}")


# The exact minimiser of each expected loss over all Q (infinite data, no regulariser), for the
# policy pi = RRRRLLLL held fixed in the bootstrap term, by linear programming:
#   min_Q sum_{s,a} sum_{s'} w(s,a,s') xi,  xi >= |Q(s,a) - r - gamma Q(s', pi(s'))| - eps,  xi >= 0
# with w = P(s'|s,a) (per-transition) or one averaged residual per (s,a) (merged).
def lp_minimiser(per_transition, policy):
    from scipy.optimize import linprog
    nq = 2 * N
    rows, rhs, weights = [], [], []
    for s in range(N):
        for a in range(2):
            outcomes = [(P[a, s, s2], s2) for s2 in range(N) if P[a, s, s2] > 0]
            groups = [[o] for o in outcomes] if per_transition else [outcomes]
            for g in groups:
                coef = np.zeros(nq)
                coef[2 * s + a] += 1.0
                for p, s2 in g:
                    coef[2 * s2 + policy[s2]] -= GAMMA * p / sum(q for q, _ in g)
                weights.append(sum(p for p, _ in g))
                rows.append(coef)
                rhs.append(REWARD[s])
    m = len(rows)
    c = np.concatenate([np.zeros(nq), np.array(weights)])
    A, b = [], []
    for k in range(m):  # +-(coef.Q - r) - xi <= eps
        e = np.zeros(m)
        e[k] = -1.0
        A.append(np.concatenate([rows[k], e])); b.append(EPS + rhs[k])
        A.append(np.concatenate([-rows[k], e])); b.append(EPS - rhs[k])
    res = linprog(c, A_ub=np.array(A), b_ub=np.array(b), bounds=[(None, None)] * nq + [(0, None)] * m, method="highs")
    return res.x[:nq].reshape(N, 2), res.fun / (2 * N)


for name, per in (("per-transition", True), ("merged", False)):
    q_min, value = lp_minimiser(per, opt)
    greedy = "".join("LR"[int(np.argmax(q_min[s]))] for s in range(N))
    print(f"exact minimiser of the {name} loss for pi = RRRRLLLL: loss {value:.4f}, max|Q - Q^pi*| = "
          f"{np.abs(q_min - q_star).max():.3f}, greedy policy {greedy}")

# Policies with an L at a chain end (visited by per-transition runs): the bias grows with the spread
# of Q^pi over next states.
for pol in ("LLLLLLLL", "LRRRRRLL", "LLRRRRLL", "RRRRRRRR"):
    policy = [0 if ch == "L" else 1 for ch in pol]
    q_pi = q_of(policy, P)
    for name, per in (("per-transition", True), ("merged", False)):
        q_min, value = lp_minimiser(per, policy)
        print(f"pi = {pol}: {name:14s} minimiser max|Q - Q^pi| = {np.abs(q_min - q_pi).max():.3f}")
