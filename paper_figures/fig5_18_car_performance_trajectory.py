"""Fig. 5.18: the car on the hill's score along online API-BRMε (left) and a trajectory of the final
policy from (−0.5, 0) (right)."""
from figlib import online, panels
from figlib.online import seeds
from figlib.registry import Figure
from figlib.style import READING_STYLES, new_figure
from figlib.performance import BASELINE_NAMES


def draw(runs, figure):
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    ax = axes[0][0]
    for reading, algorithm, name in (("defaults", "api_brm", "API-BRMε, default readings"),
                                     ("bias_absorbing", "api_brm", "API-BRMε, bias absorbing"),
                                     ("defaults", "lspi", BASELINE_NAMES["lspi"]),
                                     ("defaults", "q_learning", BASELINE_NAMES["q_learning"])):
        key = reading if algorithm == "api_brm" else algorithm
        xs, mean = panels.curves(ax, seeds(runs[reading], algorithm), "sim_time_s", "score", reading=key, label=name)
        series[f"{key}/score"] = mean
    ax.set_xlabel("simulated time of online learning (s)")
    ax.set_ylabel("score: mean discounted return over Ernst's 289 initial states")
    ax.legend(fontsize=8)
    ax = axes[0][1]
    for reading in ("defaults", "bias_absorbing"):
        t = seeds(runs[reading])[0].table("trajectory.csv")
        style = READING_STYLES[reading]
        ax.plot(t["sim_time_s"], t["p"], label=f"{reading}: p (m)", **style)
        ax.plot(t["sim_time_s"], t["p_dot"], label=f"{reading}: dp/dt (m/s)", alpha=0.6, color=style["color"], ls=":")
        series[f"{reading}/trajectory_p"] = t["p"]
    ax.axhline(1.0, color="#2a8a4a", lw=0.8, label="goal: p = 1")
    ax.set_xlabel("time from (−0.5, 0) (s)")
    ax.set_ylabel("state of the car")
    ax.set_title("the final greedy policy (seed 1) from (−0.5, 0)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, series


FIGURE = Figure(
    number="5.18", stem="fig5_18_car_performance_trajectory", title="car on the hill, score along learning and a trajectory",
    caption="(The caption is not in the thesis' text; line 8480:) \"of fig. 5.18 we represents a typical trajectory "
            "obtained when starting from s0 and using the found policy π̂ to control the system. In the left side of fig. "
            "5.18 we show the performance of the final policy found by online API−BRMε along the online learning process.\"",
    thesis_line=8480,
    shows="left: the score every 100 s (mean and 95 % band over the seeds, both readings, with online LSPI and Q-learning); "
          "right: the position and speed of the car under seed 1's final policy from (−0.5, 0).",
    runs=lambda quick: online.runs("car_on_hill_online", quick),
    draw=draw,
)
