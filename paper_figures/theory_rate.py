"""Theory figure: Theorems 4.2 / 4.4, the Bellman residual and the loss against n on a log-log
scale with the fitted slopes, their intervals and the bound's exponent (`apibrm check rate`)."""
import math

from figlib import stats
from figlib.registry import Figure
from figlib.runs import RunSpec
from figlib.style import new_figure


def runs(quick):
    flags = ("--n-min", "100", "--n-max", "800", "--reps", "3") if quick else ("--n-min", "100", "--n-max", "12800", "--reps", "10")
    return {"rate": RunSpec(f"chain_walk_rate.lambda.{flags[3]}", ("check", "rate"), "experiments/configs/chain_walk_8.toml",
                            flags=flags + ("--c-rule", "lambda", "--alpha", "0.5"),
                            describe="apibrm check rate chain_walk_8.toml --c-rule lambda --alpha 0.5 " + " ".join(flags))}


def draw(runs, figure):
    t, fits = runs["rate"].table("rate.csv"), runs["rate"].table("rate_fit.csv")
    fig, axes = new_figure(figure, 1, 2)
    series = {}
    for ax, quantity, name in ((axes[0][0], "bellman_residual_l2", "Bellman residual ‖Q̂ − T^π Q̂‖₂,ν (Theorem 4.2)"),
                               (axes[0][1], "loss", "loss ‖Q* − Q^π_K‖ (Theorem 4.4)")):
        ns = sorted(set(t["n"]))
        means, halves = zip(*[stats.mean_interval([t[quantity][i] for i in t.where(n=n)]) for n in ns])
        ax.errorbar(ns, means, yerr=halves, fmt="o", color="#1f4e96", capsize=3, label="measured: mean and 95 % interval")
        fit = fits.where(quantity=quantity)[0]
        slope, lo, hi = fits["slope"][fit], fits["ci_low"][fit], fits["ci_high"][fit]
        positive = [(n, m) for n, m in zip(ns, means) if m > 0]
        if positive:
            # lines of the fitted slope and of the bound's exponent through the means (least squares in log-log)
            def through(exponent):
                c = sum(math.log(m) - exponent * math.log(n) for n, m in positive) / len(positive)
                return [math.exp(c) * n ** exponent for n in ns]

            ax.plot(ns, through(slope), "-", color="#c8443a", label=f"fitted slope {slope:.3f} [{lo:.3f}, {hi:.3f}]")
            bound = fits["bound_exponent"][fit]
            if not math.isnan(bound):
                ax.plot(ns, through(bound), "--", color="#2a8a4a", label=f"the bound's exponent {bound:.3f}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("samples n")
        ax.set_ylabel(name)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
        series[quantity] = list(means)
    return fig, series


FIGURE = Figure(
    number="rate", stem="theory_rate", title="the n^(−1/(1+2α)) rate of Theorems 4.2 and 4.4 on the chain walk",
    caption="Theorems 4.2 and 4.4: the Bellman residual and the loss of API-BRMε decrease as n^(−1/(1+2α)) under the "
            "regularisation λ_n of the theorems.",
    thesis_line=6388,
    shows="measured residual and loss over repetitions at each n (exact residuals on the chain walk, C_n = 1/(2nλ_n), "
          "α = 0.5), the log-log slope fitted by `apibrm check rate` with its bootstrap interval, and the bound's exponent.",
    runs=runs,
    draw=draw,
    headline=True,
)
