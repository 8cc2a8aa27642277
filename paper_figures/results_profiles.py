"""Results figure: the score over seeds of each Chapter 5 set-up as a performance profile (Agarwal et
al. 2021, "Deep Reinforcement Learning at the Edge of the Statistical Precipice": the fraction of
seeds whose score exceeds τ, for every τ), API-BRMε at the thesis' printed parameters (the readings
matrix's defaults, seeds 1-10 and 201-230 where the sequential confirmation continued them) and at
the grid search's confirmed cell (seeds 11-20, and 101-130 where it continued), LSPI and
Q-learning on the same data as the printed runs (apibrm compare, seeds 1-10), and the reference
controller. A profile shows what a mean with a wide interval hides: whether the seeds split into
those that balance and those that fail.

Drawn from the recorded studies (docs/results: readings/, comparisons/, sweeps/), in the full and
the quick mode alike: it makes no run."""
import math

from figlib.recorded import Recorded
from figlib.registry import Figure
from figlib.style import READING_STYLES, new_figure

SETUPS = [("inverted pendulum", "inverted_pendulum_online", "pendulum"), ("cart-pole", "cart_pole_online", "cart_pole"),
          ("car on the hill", "car_on_hill_online", "car_on_hill"), ("bicycle, balancing (50 s)", "bicycle_balance_online", "bicycle_balance"),
          ("bicycle, riding (50 s)", "bicycle_ride_online", "bicycle_ride")]
STYLES = {"API-BRMε printed": dict(color="#1f4e96", ls="-", lw=2.2), "API-BRMε tuned": dict(color="#2a8a4a", ls="-", lw=2.2),
          "LSPI": dict(READING_STYLES["lspi"], lw=1.6), "Q-learning": dict(READING_STYLES["q_learning"], lw=1.6),
          "reference": dict(color="#555555", ls="--", lw=1.4)}
SEEDS = {"API-BRMε printed": "the printed cell, the readings' defaults", "API-BRMε tuned": "the grid search's confirmed cell",
         "LSPI": "on the printed runs' data", "Q-learning": "on the printed runs' data", "reference": "grid value iteration or LQR"}
_last = Recorded()


def scores(table, column="score", where=None):
    if table is None:
        return []
    rows = range(table.rows)
    return [table[column][i] for i in rows if (where is None or where(i)) and not math.isnan(table[column][i])]


def tuned_scores(rec, setup):
    """The score of the confirmation runs of the cell the claim's metric chose (selection.csv)."""
    sel = rec.table(f"docs/results/sweeps/{setup}/selection.csv")
    sweep = rec.table(f"docs/results/sweeps/{setup}/sweep.csv")
    if sel is None or sweep is None:
        return []
    cells = [sel["cell"][i] for i in range(sel.rows) if sel["role"][i] == "metric" and "," not in sel["selection"][i]]
    if not cells or not isinstance(cells[0], str):
        return []
    prefix = f"confirm/{cells[0]}/"
    return scores(sweep, where=lambda i: sweep["status"][i] == "ok" and str(sweep["folder"][i]).startswith(prefix))


def setup_series(rec, config, setup):
    comparison = rec.table(f"docs/results/comparisons/{config}.comparison.csv")
    return {
        "API-BRMε printed": scores(rec.table(f"docs/results/readings/defaults/{config}.seeds.csv")),
        "API-BRMε tuned": tuned_scores(rec, setup),
        "LSPI": scores(comparison, where=lambda i: comparison["algorithm"][i] == "lspi") if comparison else [],
        "Q-learning": scores(comparison, where=lambda i: comparison["algorithm"][i] == "q_learning") if comparison else [],
        "reference": scores(rec.table(f"docs/results/readings/reference/{config}.seeds.csv")),
    }


def profile(values, taus):
    return [sum(v > t for v in values) / len(values) for t in taus]


def runs(quick):
    return {}


def draw(runs_, figure):
    global _last
    _last = Recorded()
    fig, axes = new_figure(figure, 2, 3)
    series, counts = {}, {}
    for k, (title, config, setup) in enumerate(SETUPS):
        ax = axes[k // 3][k % 3]
        data = {label: v for label, v in setup_series(_last, config, setup).items() if v}
        every = sorted(x for v in data.values() for x in v)
        lo, hi = every[0], every[-1]
        pad = 0.05 * (hi - lo) if hi > lo else 0.05 * max(1.0, abs(hi))
        taus = [lo - pad + (hi - lo + 2 * pad) * j / 400 for j in range(401)]
        for label, v in data.items():
            ax.step(taus, profile(v, taus), where="post", label=label, **STYLES[label])
            series[f"{setup}: {label}"] = v
            counts.setdefault(label, set()).add(len(v))
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("score τ (the config's evaluation score)", fontsize=8)
        ax.set_ylabel("fraction of seeds with score > τ", fontsize=8)
        ax.set_ylim(-0.03, 1.03)
        ax.grid(alpha=0.3)
    key = axes[1][2]
    key.axis("off")
    for label, style in STYLES.items():
        if label in counts:
            seeds = "/".join(str(n) for n in sorted(counts[label]))
            key.plot([], [], label=f"{label}: {SEEDS[label]} ({seeds} seeds)", **style)
    key.legend(loc="center", fontsize=9, frameon=False, title="each curve: the fraction of seeds with score > τ")
    return fig, series


FIGURE = Figure(
    number="profiles", stem="results_profiles", title="the score over seeds of every Chapter 5 set-up, as performance profiles",
    caption="§5.6-5.9: online API-BRMε balances the pendulum, the cart-pole and the bicycle, drives the car to the top of the hill "
            "and rides the bicycle to the goal.",
    thesis_line=8136,
    shows="for each set-up the fraction of seeds whose evaluation score exceeds τ: API-BRMε at the printed cell (seeds 1-10, "
          "201-230 where continued sequentially) and at the grid search's confirmed cell (seeds 11-20, 101-130 where continued), LSPI and Q-learning on the printed runs' data, and the reference "
          "controller; from the recorded studies (docs/results), no run made",
    runs=runs, draw=draw, recorded=lambda: dict(_last.read))
