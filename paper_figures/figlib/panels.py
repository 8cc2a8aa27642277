"""Panels several figures share: the chain walk's Q and policy stripes, maps of a grid over two
state variables, learning curves with 95 % bands over seeds, and the states and actions of trials."""
import math

import matplotlib.colors as mcolors
import numpy as np

from . import stats
from .style import ACTION_COLOURS, READING_STYLES


def chain_walk(ax_q, ax_stripes, table, method):
    """Q̂ per action (solid, o for L and x for R) against the exact Q of the learned policy (dashed),
    and the policy stripes (learned on top, exact optimal below). Returns the plotted series."""
    states = sorted({int(s) for s in table["state"]})
    series = {}
    for action, (name, marker) in enumerate([("L", "o"), ("R", "x")]):
        rows = table.where(action=float(action))
        learned = [table["q_learned"][i] for i in rows]
        exact = [table["q_exact_learned_policy"][i] for i in rows]
        colour = ACTION_COLOURS[0] if action == 0 else ACTION_COLOURS[2]
        ax_q.plot(states, learned, "-", marker=marker, color=colour, label=f"{method}: Q̂(s, {name})")
        ax_q.plot(states, exact, "--", marker=marker, color=colour, alpha=0.6, label=f"exact Q^π̂(s, {name})")
        series[f"q_learned_{name}"] = learned
        series[f"q_exact_{name}"] = exact
    ax_q.set_xlabel("state s")
    ax_q.set_ylabel("Q(s, a) (discounted return, γ = 0.9)")
    ax_q.set_xticks(states)
    ax_q.legend(fontsize=8, ncol=2)
    ax_q.grid(alpha=0.3)
    learned = [table["greedy_learned"][i] for i in table.where(action=0.0)]
    optimal = [table["greedy_optimal"][i] for i in table.where(action=0.0)]
    cmap = mcolors.ListedColormap([ACTION_COLOURS[0], ACTION_COLOURS[2]])
    ax_stripes.imshow([learned, optimal], cmap=cmap, vmin=0, vmax=1, aspect="auto",
                      extent=(states[0] - 0.5, states[-1] + 0.5, 1.5, -0.5))
    ax_stripes.set_yticks([0, 1])
    ax_stripes.set_yticklabels([f"{method}", "exact (optimal)"])
    ax_stripes.set_xticks(states)
    ax_stripes.set_xlabel("state s (blue: L, red: R)")
    series["policy_learned"] = learned
    series["policy_optimal"] = optimal
    return series


# Axis labels with units for the state variables of the domains (the CSV column names).
UNITS = {"theta": "θ (rad)", "theta_dot": "dθ/dt (rad/s)", "p": "position p (m)", "p_dot": "speed dp/dt (m/s)",
         "x": "x (m)", "x_dot": "dx/dt (m/s)", "omega": "ω (rad)", "omega_dot": "dω/dt (rad/s)", "psi": "ψ (rad)",
         "x_b": "x_b (m)", "y_b": "y_b (m)"}


def label(column):
    return UNITS.get(column, column)


def grid_map(ax, table, value, xname, yname, cmap="viridis", discrete_actions=0):
    """A map of table[value] over the grid of two state columns (imshow, x across, y up)."""
    xs, ys = sorted(set(table[xname])), sorted(set(table[yname]))
    grid = np.full((len(ys), len(xs)), math.nan)
    xi, yi = {x: i for i, x in enumerate(xs)}, {y: i for i, y in enumerate(ys)}
    for x, y, v in zip(table[xname], table[yname], table[value]):
        grid[yi[y], xi[x]] = v
    extent = (xs[0], xs[-1], ys[0], ys[-1])
    if discrete_actions:
        colours = ACTION_COLOURS if discrete_actions == 3 else [ACTION_COLOURS[0], ACTION_COLOURS[2]]
        if discrete_actions > 3:
            colours = None
        cm = mcolors.ListedColormap(colours) if colours else "tab10"
        im = ax.imshow(grid, origin="lower", extent=extent, aspect="auto", cmap=cm, vmin=-0.5, vmax=discrete_actions - 0.5,
                       interpolation="nearest")
    else:
        im = ax.imshow(grid, origin="lower", extent=extent, aspect="auto", cmap=cmap, interpolation="nearest")
    ax.set_xlabel(label(xname))
    ax.set_ylabel(label(yname))
    return im, grid.flatten().tolist()


def curves(ax, folders, x_column, y_column, file="learning_curve.csv", reading="defaults", label=None, scale=1.0, floor=None):
    """The mean of y over the seeds' runs (rows where y is a number) with its 95 % band, the band cut
    at floor when y cannot go below it (a count of steps)."""
    per_seed, xs = [], None
    for folder in folders:
        t = folder.table(file)
        rows = [i for i in range(t.rows) if not math.isnan(t[y_column][i])]
        x = [t[x_column][i] for i in rows]
        if xs is None or len(x) < len(xs):
            xs = x
        per_seed.append([t[y_column][i] * scale for i in rows])
    per_seed = [c[: len(xs)] for c in per_seed]
    mean, half = stats.curves_interval(per_seed)
    style = READING_STYLES.get(reading, {})
    ax.plot(xs, mean, label=f"{label or reading} (mean of {len(per_seed)} seeds)", **style)
    low = [m - h if floor is None else max(floor, m - h) for m, h in zip(mean, half)]
    ax.fill_between(xs, low, [m + h for m, h in zip(mean, half)], alpha=0.18,
                    color=style.get("color"))
    ax.grid(alpha=0.3)
    return xs, mean


def trials(ax_states, ax_actions, table, state_columns, action_labels, until_s=None):
    """The states (one line per variable) and actions of the learning trials along simulated time."""
    rows = [i for i in range(table.rows) if until_s is None or table["sim_time_s"][i] <= until_s]
    t = [table["sim_time_s"][i] for i in rows]
    series = {}
    for c in state_columns:
        ys = [table[c][i] for i in rows]
        ax_states.plot(t, ys, lw=0.8, label=label(c))
        series[c] = ys
    starts = [t[k] for k in range(1, len(rows)) if table["episode"][rows[k]] != table["episode"][rows[k - 1]]]
    for s in starts:
        ax_states.axvline(s, color="#999999", lw=0.5, ls=":")
    acts = [table["action"][i] for i in rows]
    if len(rows) > 1000:  # a step line over thousands of switches is a solid block: one dot per step
        ax_actions.plot(t, acts, ".", ms=1.5, color="#444444")
    else:
        ax_actions.step(t, acts, where="post", lw=0.7, color="#444444")
    ax_actions.set_yticks(range(len(action_labels)))
    ax_actions.set_yticklabels(action_labels, fontsize=7)
    ax_states.legend(fontsize=7, loc="upper right", ncol=len(state_columns))
    ax_states.grid(alpha=0.3)
    series["action"] = acts
    return series, t


def action_legend(ax, action_labels, loc="upper right"):
    """A legend of the action colours of grid_map(discrete_actions=...), in the axes ax."""
    import matplotlib.patches as mpatches

    colours = ACTION_COLOURS if len(action_labels) == 3 else [ACTION_COLOURS[0], ACTION_COLOURS[2]]
    handles = [mpatches.Patch(color=c, label=l) for c, l in zip(colours, action_labels)]
    ax.legend(handles=handles, loc=loc, title="greedy action", fontsize=7, title_fontsize=7, framealpha=0.85)
