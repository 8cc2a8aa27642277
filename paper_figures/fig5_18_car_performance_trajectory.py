"""Fig. 5.18: the car on the hill's score along online API-BRMε (left) and a trajectory of the final
policy from (−0.5, 0) (right)."""
from figlib import online, performance
from figlib.online import seeds
from figlib.performance import PERFORMANCE_READINGS, READING_NAMES
from figlib.registry import Figure
from figlib.style import READING_STYLES, new_figure


def draw(runs, figure):
    fig, axes = new_figure(figure, 1, 2)
    series = performance.curves([axes[0][0]], runs, ["score"])
    axes[0][0].set_ylabel("score: mean discounted return over Ernst's 289 initial states")
    ax = axes[0][1]
    for reading in ("defaults",) + PERFORMANCE_READINGS:
        t = seeds(runs[reading])[0].table("trajectory.csv")
        style = READING_STYLES[reading]
        ax.plot(t["p"], t["p_dot"], lw=1, label=f"{READING_NAMES[reading]}: {t.rows - 1} steps", **style)
        ax.plot(t["p"][-1:], t["p_dot"][-1:], "x", color=style["color"])
        series[f"{reading}/trajectory_p"], series[f"{reading}/trajectory_p_dot"] = t["p"], t["p_dot"]
    ax.plot([-0.5], [0.0], "o", color="#333333", label="start (−0.5, 0)")
    ax.axvline(1.0, color="#2a8a4a", lw=0.8, label="goal: p = 1")
    ax.set_xlabel("position p (m)")
    ax.set_ylabel("speed dp/dt (m/s)")
    ax.set_title("seed 1's final policy from (−0.5, 0) (x: where it ends)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig, series


FIGURE = Figure(
    number="5.18", stem="fig5_18_car_performance_trajectory", title="car on the hill, score along learning and a trajectory",
    caption="(The caption is not in the thesis' text; line 8480:) \"of fig. 5.18 we represents a typical trajectory "
            "obtained when starting from s0 and using the found policy π̂ to control the system. In the left side of fig. "
            "5.18 we show the performance of the final policy found by online API−BRMε along the online learning process.\"",
    thesis_line=8480,
    shows="left: the score every 100 s (mean and 95 % band over the seeds, under the defaults, the other bias form and the "
          "bootstrapped terminal, with online LSPI and Q-learning); right: the path in the (p, dp/dt) plane of seed 1's "
          "final policy under each reading from (−0.5, 0), until a terminal state or the trajectory's cap.",
    runs=lambda quick: online.runs("car_on_hill_online", quick, PERFORMANCE_READINGS),
    draw=draw,
)
