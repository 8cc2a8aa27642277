"""Figs. 5.6, 5.11 and 5.17: the greedy policy of the representative run at the snapshot times
(policy_grid_T.csv) and at the end (v_grid.csv's greedy column), one row per reading; with a
"reference" run, the reference controller's policy on the same grid in a last column."""
from . import panels, reference
from .online import seeds
from .style import new_figure


def snapshots(run):
    """[(seconds, file)] of a run's policy snapshots (the last one is the end of the run)."""
    return sorted((float(n[len("policy_grid_"):-4]), n) for n in run.names("policy_grid_"))


def draw(runs, figure, x, y, action_labels, readings=("defaults", "bias_absorbing")):
    shots = snapshots(seeds(runs[readings[0]])[0])
    with_reference = "reference" in runs
    fig, axes = new_figure(figure, len(readings), len(shots) + with_reference)
    series = {}
    for row, reading in enumerate(readings):
        run = seeds(runs[reading])[0]
        for k, (t, name) in enumerate(snapshots(run)[: len(shots)]):
            ax = axes[row][k]
            panels.grid_map(ax, run.table(name), "greedy", x, y, discrete_actions=len(action_labels))
            ax.set_title(f"{reading}: t = {t:g} s", fontsize=9)
            series[f"{reading}/{t:g}s"] = run.table(name)["greedy"]
    if with_reference:
        table = runs["reference"].table("policy_grid.csv")
        panels.grid_map(axes[0][-1], table, "greedy", x, y, discrete_actions=len(action_labels))
        axes[0][-1].set_title(f"reference: {reference.controller_name(runs['reference'])}", fontsize=9)
        series["reference"] = table["greedy"]
        for row in range(1, len(readings)):
            axes[row][-1].axis("off")
        panels.action_legend(axes[-1][-1], action_labels, loc="center")  # in the empty panel below the reference
    else:
        panels.action_legend(axes[0][-1], action_labels)
    return fig, series
