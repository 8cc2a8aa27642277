"""Figs. 5.5, 5.10 and 5.16: Q̂(·, a) per action and V̂ = max_a Q̂ over the state grid of q_grid.csv
and v_grid.csv (the domain's slice), for the representative run under each reading (one row each)."""
import math

from . import panels
from .online import seeds
from . import style
from .style import new_figure


def draw(runs, figure, x, y, readings=("defaults", "bias_absorbing")):
    first = seeds(runs[readings[0]])[0].table("q_grid.csv")
    actions = [c for c in first.header if c.startswith("q_")]
    fig, axes = new_figure(figure, len(readings), len(actions) + 1)
    series = {}
    for row, reading in enumerate(readings):
        run = seeds(runs[reading])[0]
        q, v = run.table("q_grid.csv"), run.table("v_grid.csv")
        finite = [val for c in actions for val in q[c] if not math.isnan(val)]
        lo, hi = min(finite), max(finite)
        for k, c in enumerate(actions):
            ax = axes[row][k]
            im, values = panels.grid_map(ax, q, c, x, y, cmap="viridis")
            im.set_clim(lo, hi)
            ax.set_title(f"{reading}: Q̂(s, {c[2:]})", fontsize=9)
            series[f"{reading}/{c}"] = values
        ax = axes[row][len(actions)]
        im, values = panels.grid_map(ax, v, "v", x, y, cmap="viridis")
        im.set_clim(lo, hi)
        ax.set_title(f"{reading}: V̂(s) = max_a Q̂(s, a)", fontsize=9)
        style.colorbar(fig, im, axes[row], "discounted return")
        series[f"{reading}/v"] = values
    return fig, series
