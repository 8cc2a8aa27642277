"""Figs. 5.7, 5.12, 5.18 (left), 5.22 and 5.24: the score and the balancing time of the greedy policy
along online learning (learning_curve.csv's scored rows), mean and 95 % band over the seeds, for
API-BRMε under each reading of the figure's runs and for the online baselines of the same comparison."""
from . import panels
from .online import seeds
from .style import new_figure

BASELINE_NAMES = {"lspi": "online LSPI", "q_learning": "Q-learning with experience replay"}
READING_NAMES = {"defaults": "API-BRMε, default readings", "bias_absorbing": "API-BRMε, bias absorbing",
                 "terminal_bootstrap": "API-BRMε, terminal bootstrapped"}
# The runs of a performance figure: the defaults with the baselines, and both other readings.
PERFORMANCE_READINGS = ("bias_absorbing", "terminal_bootstrap")


def api_brm_groups(runs):
    """(reading, "api_brm", legend name) for each reading among the runs, the defaults first."""
    return [(r, "api_brm", READING_NAMES[r]) for r in READING_NAMES if r in runs]


def curves(axes, runs, columns, baselines=("lspi", "q_learning")):
    """One panel per column: API-BRMε under each reading among the runs and the baselines of the
    defaults' comparison, mean and 95 % band over the seeds (a step count's band cut at 0)."""
    series = {}
    for reading, algorithm, name in api_brm_groups(runs) + [("defaults", b, BASELINE_NAMES[b]) for b in baselines]:
        folders = seeds(runs[reading], algorithm)
        if not folders:
            continue
        style_key = reading if algorithm == "api_brm" else algorithm
        for ax, column in zip(axes, columns):
            xs, mean = panels.curves(ax, folders, "sim_time_s", column, reading=style_key,
                                     floor=0.0 if column != "score" else None, label=name)
            series[f"{style_key}/{column}"] = mean
            series[f"{style_key}/{column}/time"] = xs
    for ax in axes:
        ax.set_xlabel("simulated time of online learning (s)")
        ax.legend(fontsize=8)
    return series


def draw(runs, figure, second="balancing_steps", second_label="balancing steps (of the evaluation cap)",
         baselines=("lspi", "q_learning")):
    fig, axes = new_figure(figure, 1, 2)
    series = curves(axes[0], runs, ["score", second], baselines)
    axes[0][0].set_ylabel("score: mean discounted return over the grid of initial states")
    axes[0][1].set_ylabel(second_label)
    return fig, series
