"""Figs. 5.8, 5.13, 5.19, 5.20, 5.23 (upper) and 5.25 (upper): the states and actions of the learning
trials (trials.csv) of a representative run, over its first seconds of simulated time."""
from . import panels
from .style import new_figure


def draw(runs, figure, run_name, state_columns, action_labels, until_s, title):
    fig, axes = new_figure(figure, 2, 1, gridspec_kw={"height_ratios": [3, 1]}, sharex=True)
    table = runs[run_name].table("trials.csv")
    series, t = panels.trials(axes[0][0], axes[1][0], table, state_columns, action_labels, until_s)
    episodes = len({table["episode"][i] for i in range(table.rows) if table["sim_time_s"][i] <= until_s})
    axes[0][0].set_title(f"{title}: the first {until_s:g} s of learning ({episodes} trials; dotted lines: a new trial)",
                         fontsize=10)
    axes[0][0].set_ylabel("state variables")
    axes[1][0].set_ylabel("action")
    axes[1][0].set_xlabel("simulated time of learning (s)")
    return fig, series
