"""Fig. 5.4: the inverted pendulum under offline LSPI (against the number of training episodes) and
Q-learning with experience replay (along online learning), from this project's own runs."""
from figlib import online, panels, stats
from figlib.online import seeds
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import READING_STYLES, new_figure

CONFIG = "experiments/configs/offline/inverted_pendulum_lagoudakis_parr.toml"


def episodes(quick):
    return (20, 60) if quick else (100, 250, 500, 1000)


def runs(quick):
    out = {"online": online.runs("inverted_pendulum_online", quick)["defaults"]}
    light = ("evaluation.runs=1", "evaluation.max_steps=300") if quick else ()
    for n in episodes(quick):
        seeds_ = "1-2" if quick else "1-10"
        out[f"offline_{n}"] = RunSpec(f"inverted_pendulum_lagoudakis_parr.{n}_episodes.compare", ("compare",), CONFIG,
                                      (f"sampling.episodes={n}", "evaluation.every_iteration=false") + light,
                                      flags=("--algorithms", "lspi,api_brm", "--seeds", seeds_),
                                      describe=f"apibrm compare inverted_pendulum_lagoudakis_parr.toml, {n} episodes, lspi and api_brm")
    return out


def draw(runs, figure):
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    ns = sorted(int(k.split("_")[1]) for k in runs if k.startswith("offline_"))
    for algorithm, name in (("lspi", "offline LSPI (30 functions)"), ("api_brm", "offline API-BRMε (same data)")):
        means, halves = [], []
        for n in ns:
            table = runs[f"offline_{n}"].table("comparison.csv")
            m, h = stats.mean_interval([table["balancing_steps"][i] for i in table.where(algorithm=algorithm)])
            means.append(m)
            halves.append(h)
        style = READING_STYLES["lspi" if algorithm == "lspi" else "defaults"]
        axes[0][0].errorbar(ns, means, yerr=halves, marker="o", capsize=3, label=name, **style)
        series[f"{algorithm}/balancing_steps"] = means
    axes[0][0].set_xlabel("training episodes (random actions, at most 10 steps each; Lagoudakis & Parr)")
    axes[0][0].set_ylabel("balancing steps over the grid of initial states (cap 3000 = 300 s)")
    axes[0][0].set_title("offline, mean and 95 % interval over the seeds", fontsize=10)
    for algorithm, name in (("q_learning", "Q-learning with experience replay"), ("lspi", "online LSPI"),
                            ("api_brm", "online API-BRMε, default readings")):
        xs, mean = panels.curves(axes[0][1], seeds(runs["online"], algorithm), "sim_time_s", "balancing_steps",
                                 reading={"api_brm": "defaults"}.get(algorithm, algorithm), label=name, floor=0.0)
        series[f"online/{algorithm}/balancing_steps"] = mean
    axes[0][1].set_xlabel("simulated time of online learning (s)")
    axes[0][1].set_ylabel("balancing steps (cap 3000 = 300 s)")
    axes[0][1].set_title("online, mean and 95 % band over the seeds", fontsize=10)
    for ax in axes[0]:
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    return fig, series


FIGURE = Figure(
    number="5.4", stem="fig5_4_pendulum_lspi_q_learning", title="inverted pendulum, offline LSPI and Q-learning with experience replay",
    caption="Inverted pendulum: average score for offline LSPI (left) and Q-learning with experience replay (right) from [48]",
    thesis_line=8086,
    shows="left: balancing steps of offline LSPI's policy against the number of Lagoudakis & Parr training episodes, "
          "with offline API-BRMε on the same data; right: Q-learning with experience replay (and online LSPI and API-BRMε) "
          "along online learning on the shipped online config. The thesis copies both panels from Lagoudakis & Parr; these "
          "are this project's runs (docs/RESULTS.md §6).",
    runs=runs,
    draw=draw,
)
