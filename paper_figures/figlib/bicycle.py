"""Figs. 5.23 and 5.25: the trials of Method-3 on the bicycle (upper) and the (x_b, y_b) path of the
final Method-2 policy from (0, 0, 0, 0, π/2) (lower: the first 50 s, and the whole trajectory)."""
from . import trials as trials_panel
from . import panels
from .online import seeds
from .runs import seed1_run
from .style import new_figure

STATES = ["omega", "omega_dot", "theta", "theta_dot"]


def signed(v):
    """An integer with its sign, a typographic minus, and no sign on 0 (action labels)."""
    return f"{v:+d}".replace("-", "−") if v else "0"


ACTIONS = [f"T {signed(t)} N·m, d {signed(d)} cm" for t in (-2, 0, 2) for d in (-2, 0, 2)]  # a = 3(T/2 + 1) + (d/2 + 1)


def growth_run(config, quick):
    return seed1_run(config, quick, ("online.steps=600", "online.explore_end_step=300", "evaluation.every=300",
                                     "evaluation.runs=1", "evaluation.max_steps=500"),
                     ("online.steps=5000", "online.explore_end_step=2000", "evaluation.every=1000"),
                     " (50 s of the thesis' 500 s)")


def draw(runs, figure, goal=None):
    fig, axes = new_figure(figure, 2, 2)
    table = runs["growth"].table("trials.csv")
    until = 50.0
    series, _ = panels.trials(axes[0][0], axes[0][1], table, STATES, ACTIONS, until)
    axes[0][0].set_title("A: Method-3 (seed 1), the states of the learning trials over the first 50 s", fontsize=9)
    axes[0][0].set_xlabel("simulated time of learning (s)")
    axes[0][0].set_ylabel("state (rad, rad/s)")
    axes[0][1].set_title("A: the actions (torque T on the handlebar, displacement d of the rider)", fontsize=9)
    axes[0][1].set_xlabel("simulated time of learning (s)")
    path = seeds(runs["online"])[0].table("trajectory.csv")
    for k, (ax, until_s, name) in enumerate(((axes[1][0], 50.0, "B: the first 50 s"), (axes[1][1], None, "C: the whole trajectory"))):
        rows = [i for i in range(path.rows) if until_s is None or path["sim_time_s"][i] <= until_s]
        xs, ys = [path["x_b"][i] for i in rows], [path["y_b"][i] for i in rows]
        ax.plot(xs, ys, color="#1f4e96", lw=1)
        ax.plot(xs[:1], ys[:1], "o", color="#2a8a4a", label="start")
        ax.plot(xs[-1:], ys[-1:], "x", color="#c8443a", label=f"end, t = {path['sim_time_s'][rows[-1]]:g} s")
        if goal and until_s is None:
            ax.plot([goal[0]], [goal[1]], "*", color="#d08a1e", ms=12, label="goal (1000, 0)")
        ax.set_xlabel("x_b (m)")
        ax.set_ylabel("y_b (m)")
        ax.set_title(f"{name}: (x_b, y_b) under the final Method-2 policy (seed 1)", fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        series[f"path_{k}_x"], series[f"path_{k}_y"] = xs, ys
    return fig, series
