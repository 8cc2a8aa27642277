"""Fig. 5.15: the car on the hill's policies under offline LSPI (on the 10 000 i.i.d. samples) and
online LSPI (Buşoniu et al. 2010), from this project's own runs."""
from figlib import online, panels
from figlib.online import seeds
from figlib.policies import snapshots
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure

LABELS = ["−a_m", "+a_m"]


def runs(quick):
    sets = ("sampling.episodes=2000", "evaluation.every_iteration=false") if quick else ("evaluation.every_iteration=false",)
    out = {"online": online.runs("car_on_hill_online", quick)["defaults"]}
    for basis in ("rbf_grid", "bilinear"):
        out[f"offline_{basis}"] = RunSpec(f"car_on_hill_iid.lspi_{basis}.seed1", ("run",),
                                          "experiments/configs/offline/car_on_hill_iid.toml",
                                          sets + ("experiment.algorithm=lspi", f"lspi.basis={basis}"), seed=1,
                                          describe=f"apibrm run car_on_hill_iid.toml, offline LSPI, {basis} basis")
    return out


def draw(runs, figure):
    lspi = seeds(runs["online"], "lspi")[0]
    shots = snapshots(lspi)
    fig, axes = new_figure(figure, 2, max(len(shots), 2))
    series = {}
    for k, (basis, name) in enumerate((("rbf_grid", "Gaussians"), ("bilinear", "bilinear"))):
        run = runs[f"offline_{basis}"]
        grid = [n for n in run.names("policy_grid_")][0]
        panels.grid_map(axes[0][k], run.table(grid), "greedy", "p", "p_dot", discrete_actions=2)
        score = run.manifest()["results"]["score"]
        axes[0][k].set_title(f"offline LSPI, 13 × 13 {name}: score {score:.3f}", fontsize=9)
        series[f"offline/{basis}"] = run.table(grid)["greedy"]
    for k in range(2, axes.shape[1]):
        axes[0][k].axis("off")
    for k, (t, name) in enumerate(shots):
        panels.grid_map(axes[1][k], lspi.table(name), "greedy", "p", "p_dot", discrete_actions=2)
        axes[1][k].set_title(f"online LSPI, t = {t:g} s", fontsize=9)
        series[f"online/{t:g}s"] = lspi.table(name)["greedy"]
    panels.action_legend(axes[0][0], LABELS)
    return fig, series


FIGURE = Figure(
    number="5.15", stem="fig5_15_car_lspi_policies", title="car on the hill, offline and online LSPI policies",
    caption="Car on the Hill: representative subsequences of policies found by offline (top) and online LSPI (bottom) "
            "from [19]. See fig. 5.14 for axis and color meanings.",
    thesis_line=8393,
    shows="top: offline LSPI's final policy on 10 000 i.i.d. samples (seed 1; --quick: 2000) with the default Gaussian "
          "basis and with Buşoniu et al.'s bilinear one (DEVIATIONS L2); bottom: online LSPI's policy at the snapshot "
          "times of experiments/configs/car_on_hill_online.toml (seed 1). The thesis copies them from Buşoniu et al.",
    runs=runs,
    draw=draw,
)
